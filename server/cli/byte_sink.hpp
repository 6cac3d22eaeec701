#pragma once
// Where `insoled simulate stream` sends its bytes: a file, a serial device or pseudo-terminal
// (opened O_NOCTTY, put in raw mode), a TCP peer (tcp://HOST:PORT) or stdout ("-"). The
// descriptor is non-blocking (stdout's flags are put back when the sink closes), so a peer that
// stops reading holds the writer in stop_signals::wait, where SIGINT or SIGTERM still stop it.
// Linux only.

#include <string>
#include <string_view>

#include "server/cli/stop_signals.hpp"

namespace insoled::server::cli {

class byte_sink {
 public:
  // Opens `target`. Throws std::runtime_error with one clear line when it cannot.
  explicit byte_sink(const std::string& target);
  ~byte_sink();
  byte_sink(const byte_sink&) = delete;
  byte_sink& operator=(const byte_sink&) = delete;

  enum class result { ok, closed, interrupted };
  // Writes all of `bytes`, waiting in `stops` while the peer is full. `closed`: the peer went
  // away (EPIPE, connection reset); `interrupted`: a stop arrived first (part of `bytes` may have
  // been written). Throws on any other I/O error.
  result write_all(std::string_view bytes, stop_signals& stops);

  // "file", "tty", "device" (another character device), "tcp" or "stdout".
  std::string_view kind() const { return kind_; }

 private:
  int fd_ = -1;
  bool owned_ = true;
  int stdout_flags_ = -1;  // stdout's file status flags before the sink made it non-blocking
  std::string kind_;
};

}  // namespace insoled::server::cli
