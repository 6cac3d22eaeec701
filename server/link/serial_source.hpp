#pragma once
// A tty (Bluetooth SPP /dev/rfcomm0, USB /dev/ttyUSB0, or a pseudo-terminal in tests) in raw mode
// at a given baud rate, read asynchronously. A hang-up or a vanished device ends the read with an
// error; the supervisor then closes and later reopens the same path.

#include <cstdint>
#include <string>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>

#include "server/link/byte_source.hpp"

namespace insoled::server {

class serial_source final : public byte_source {
 public:
  // `executor`: the link's strand. REQUIRES: baud is one of the rates config accepts.
  serial_source(boost::asio::any_io_executor executor, std::string path, std::uint32_t baud);

  void async_open(open_handler h) override;
  void async_read_some(std::span<std::uint8_t> buffer, read_handler h) override;
  void close() override;
  std::string description() const override;

 private:
  // Opens `path_` non-blocking, sets raw mode and the baud rate; -1 with `ec` set on failure.
  int open_raw(boost::system::error_code& ec) const;

  boost::asio::posix::stream_descriptor descriptor_;
  std::string path_;
  std::uint32_t baud_;
};

}  // namespace insoled::server
