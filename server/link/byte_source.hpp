#pragma once
// Where the insole's bytes come from, as the link supervisor sees it: open, read some, close.
// Serial, TCP, replay and simulator sources implement it; tests can fake it. No Asio types here,
// so that this header stays light.
//
// Threading: every call and every handler runs on the executor (strand) the source was made
// with. Lifetime: the source must outlive its pending operations; close() makes them complete
// with operation_aborted.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include <boost/system/error_code.hpp>

namespace insoled::server {

class byte_source {
 public:
  using open_handler = std::function<void(const boost::system::error_code&)>;
  using read_handler = std::function<void(const boost::system::error_code&, std::size_t)>;

  virtual ~byte_source() = default;

  // Opens the source; `h` is called once, never from inside this call. REQUIRES: closed.
  virtual void async_open(open_handler h) = 0;

  // Reads at least one byte into `buffer` (which must stay valid until `h` runs), or fails:
  // boost::asio::error::eof at the end of the stream. REQUIRES: open, no other read pending.
  virtual void async_read_some(std::span<std::uint8_t> buffer, read_handler h) = 0;

  // Cancels what is pending (handlers get operation_aborted) and closes. Idempotent.
  virtual void close() = 0;

  // For logs and the status: "serial /dev/rfcomm0 at 115200 baud".
  virtual std::string description() const = 0;

  // A replay's own timeline (chunk_feed::timeline_start_s): the wall-clock time of the first
  // frame after an open, s since the Unix epoch; nullopt for a live source (stamped on arrival).
  virtual std::optional<double> timeline_start_s() const { return std::nullopt; }
  // After a failed open or a read that ended with eof: why the source has no more data, for
  // good (chunk_feed::finished); nullopt when reopening may bring more (a live link).
  virtual std::optional<std::string> finished() const { return std::nullopt; }
};

}  // namespace insoled::server
