#include "server/link/tcp_source.hpp"

#include <boost/asio/buffer.hpp>
#include <boost/asio/connect.hpp>

namespace insoled::server {

tcp_source::tcp_source(boost::asio::any_io_executor executor, std::string host, std::uint16_t port)
    : resolver_(executor), socket_(executor), host_(std::move(host)), port_(port) {}

void tcp_source::async_open(open_handler h) {
  closed_ = false;
  resolver_.async_resolve(host_, std::to_string(port_),
                          [this, h = std::move(h)](const boost::system::error_code& ec,
                                                   const boost::asio::ip::tcp::resolver::results_type& endpoints) {
                            if (ec) return h(ec);
                            if (closed_) return h(boost::asio::error::operation_aborted);
                            boost::asio::async_connect(socket_, endpoints,
                                                       [h](const boost::system::error_code& connect_ec,
                                                           const boost::asio::ip::tcp::endpoint&) { h(connect_ec); });
                          });
}

void tcp_source::async_read_some(std::span<std::uint8_t> buffer, read_handler h) {
  socket_.async_read_some(boost::asio::buffer(buffer.data(), buffer.size()), std::move(h));
}

void tcp_source::close() {
  closed_ = true;
  resolver_.cancel();
  boost::system::error_code ignored;
  socket_.close(ignored);
}

std::string tcp_source::description() const { return "tcp " + host_ + ":" + std::to_string(port_); }

}  // namespace insoled::server
