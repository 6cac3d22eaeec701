#pragma once
// Where `insoled simulate stream` sends its bytes: a file, a serial device or pseudo-terminal
// (opened O_NOCTTY, put in raw mode), a TCP peer (tcp://HOST:PORT) or stdout ("-"). Blocking
// writes; POSIX only.

#include <string>
#include <string_view>

namespace insoled::server::cli {

class byte_sink {
 public:
  // Opens `target`. Throws std::runtime_error with one clear line when it cannot.
  explicit byte_sink(const std::string& target);
  ~byte_sink();
  byte_sink(const byte_sink&) = delete;
  byte_sink& operator=(const byte_sink&) = delete;

  enum class result { ok, closed, interrupted };
  // Writes all of `bytes`. `closed`: the peer went away (EPIPE, connection reset);
  // `interrupted`: a signal arrived and stop() says so. Throws on any other I/O error.
  result write_all(std::string_view bytes, bool (*stop)());

  std::string_view kind() const { return kind_; }  // "file", "tty", "tcp", "stdout"

 private:
  int fd_ = -1;
  bool owned_ = true;
  std::string kind_;
};

}  // namespace insoled::server::cli
