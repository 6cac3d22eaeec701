#pragma once
// The query string of a request target, percent-decoded ('+' is a space). Pure.

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace insoled::server::http {

// Decodes %XX escapes (and '+' as a space when plus_is_space); nothing when an escape is malformed.
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space = false);

class query_params {
 public:
  // Parses "a=1&b=x%20y". Throws api_error 400 (parameter "query") for a malformed escape or a
  // name given twice.
  explicit query_params(std::string_view query);

  // Throws api_error 400 naming the first parameter not in `names`.
  void allow_only(std::initializer_list<std::string_view> names) const;
  std::optional<std::string> get(std::string_view name) const;

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

}  // namespace insoled::server::http
