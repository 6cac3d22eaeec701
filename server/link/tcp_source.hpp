#pragma once
// A TCP client for Bluetooth bridges that expose the insole stream at host:port. The connect is
// bounded by the supervisor's open timeout (it calls close()).

#include <cstdint>
#include <string>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "server/link/byte_source.hpp"

namespace insoled::server {

class tcp_source final : public byte_source {
 public:
  // `executor`: the link's strand.
  tcp_source(boost::asio::any_io_executor executor, std::string host, std::uint16_t port);

  void async_open(open_handler h) override;
  void async_read_some(std::span<std::uint8_t> buffer, read_handler h) override;
  void close() override;
  std::string description() const override;

 private:
  boost::asio::ip::tcp::resolver resolver_;
  boost::asio::ip::tcp::socket socket_;
  std::string host_;
  std::uint16_t port_;
  bool closed_ = true;  // close() came while resolving: do not connect
};

}  // namespace insoled::server
