#pragma once
// The three methods of the paper (METHOD.md section 3), by value. Names appear only at the edges
// (configuration, command line, model file reports, the API): parse them with parse_method and
// print them with method_name.

#include <array>
#include <optional>
#include <string_view>

namespace insoled::core {

enum class classifier_method { tam, cop_w, ann };

inline constexpr std::array<classifier_method, 3> all_methods = {classifier_method::tam, classifier_method::cop_w,
                                                                 classifier_method::ann};

// "tam", "cop_w" or "ann".
constexpr std::string_view method_name(classifier_method m) {
  switch (m) {
    case classifier_method::tam: return "tam";
    case classifier_method::cop_w: return "cop_w";
    case classifier_method::ann: return "ann";
  }
  return "ann";
}

// The method named `name` exactly; nullopt for anything else.
constexpr std::optional<classifier_method> parse_method(std::string_view name) {
  for (classifier_method m : all_methods)
    if (method_name(m) == name) return m;
  return std::nullopt;
}

}  // namespace insoled::core
