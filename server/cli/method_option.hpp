#pragma once
// The `--method` option of the commands that run one classifier: the names of core::method_name,
// parsed once, here, into a core::classifier_method.

#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "core/classify/method.hpp"

namespace insoled::server {

inline CLI::Option* add_method_option(CLI::App& sub, core::classifier_method& target, const std::string& help) {
  std::map<std::string, core::classifier_method> names;
  for (core::classifier_method m : core::all_methods) names.emplace(core::method_name(m), m);
  return sub.add_option("--method", target, help)
      ->transform(CLI::CheckedTransformer(names))
      ->option_text("tam|cop_w|ann");
}

}  // namespace insoled::server
