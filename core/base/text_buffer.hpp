#pragma once
// Buffered text for an ostream, with numbers in the shortest form that reads back to the same
// double (std::to_chars): what every CSV writer of the project uses.

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace insoled::core {

// The shortest decimal form of v that reads back to the same double ("0.01", "50", "1e-05").
std::string shortest_decimal(double v);
// v rounded to at most `decimals` places, in the shortest form ("3.21" for 3.2100000000000364 and
// 2 places, "30" for 30.0): numbers a person reads, in log lines and messages. decimals in 0..9.
std::string rounded_decimal(double v, int decimals);

class text_buffer {
 public:
  // `out` must outlive the buffer. Failures show in the stream's state, as with any ostream.
  explicit text_buffer(std::ostream& out, std::size_t capacity_bytes = std::size_t{1} << 16);
  ~text_buffer();  // flushes; never throws
  text_buffer(const text_buffer&) = delete;
  text_buffer& operator=(const text_buffer&) = delete;

  void put(std::string_view text);
  void put(char c) {
    if (used_ == buf_.size()) drain();
    buf_[used_++] = c;
  }
  // Shortest round-trip decimal form ("0.01", "1e-05", "-2.5").
  void put_number(double v);
  void put_number(long long v);

  // Hands the buffered bytes to the stream and flushes the stream.
  void flush();

 private:
  void drain();  // buffered bytes to the stream, without flushing it

  std::ostream& out_;
  std::vector<char> buf_;
  std::size_t used_ = 0;
};

}  // namespace insoled::core
