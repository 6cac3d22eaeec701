#pragma once
// Options whose help a person reads without decoding CLI11: the range as "lo..hi" and the
// default as the variable holds it when the option is added ("(0..0.9, default 0.2857)"), in
// place of CLI11's "FLOAT:FLOAT in [0 - 0.9]" type text and hand-written copies of defaults that
// drift from the code. Values outside the range are usage errors, as with CLI::Range.

#include <string>

#include <CLI/CLI.hpp>

#include "core/base/text_buffer.hpp"

namespace insoled::server::cli {

// A number as help shows it: at most four decimals, no trailing zeros.
inline std::string help_number(double v) { return core::rounded_decimal(v, 4); }

// `value` must outlive parsing (it is written by it). REQUIRES: lo <= hi.
template <class T>
CLI::Option* add_ranged(CLI::App* app, const std::string& name, T& value, const std::string& what, double lo,
                        double hi) {
  auto* o = app->add_option(name, value,
                            what + " (" + help_number(lo) + ".." + help_number(hi) + ", default " +
                                help_number(static_cast<double>(value)) + ")");
  o->check(CLI::Range(lo, hi).description(""));
  return o;
}

}  // namespace insoled::server::cli
