#pragma once
// JSON written straight as text, for the answers that are served often (the daily summaries):
// no DOM, one pass, appended to a string the caller owns. Numbers through append_number, the one
// formatter of the exports (the shortest text that reads back as the double, std::to_chars; a
// value that is not finite is written as null, as nlohmann-json does). Strings are escaped per
// RFC 8259; invalid UTF-8 becomes U+FFFD, never an exception.
//
// The writer does not check the nesting: the caller writes a key before every value inside an
// object and closes what it opened (the tests parse everything back).

#include <string>
#include <string_view>
#include <vector>

namespace insoled::server::records {

// The shortest text that reads back as v (whole numbers below 1e15 without exponent or point);
// "" when v is not finite.
void append_number(std::string& out, double v);
void append_integer(std::string& out, long long v);
// `s` as a quoted JSON string.
void append_json_string(std::string& out, std::string_view s);

class json_writer {
 public:
  explicit json_writer(std::string& out) : out_(out) {}

  json_writer& begin_object() { return open('{'); }
  json_writer& end_object() { return close('}'); }
  json_writer& begin_array() { return open('['); }
  json_writer& end_array() { return close(']'); }
  // `k` is written as given: the writer's own ASCII names, never a peer's text (no escaping).
  json_writer& key(std::string_view k);

  json_writer& value(std::string_view s);
  json_writer& value(const char* s) { return value(std::string_view(s)); }
  json_writer& value(double v);
  json_writer& value(long v) { return integer(v); }
  json_writer& value(long long v) { return integer(v); }
  json_writer& value(int v) { return integer(v); }
  json_writer& value(bool v);
  json_writer& null();

 private:
  json_writer& open(char c);
  json_writer& close(char c);
  json_writer& integer(long long v);
  void separate();  // the comma before a value in an array (after a key: none)

  std::string& out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace insoled::server::records
