#include "server/uplink/http_post.hpp"

#include <chrono>
#include <stdexcept>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http.hpp>

namespace insoled::server::uplink {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;

post_result post_json(const hub_url& url, const std::string& path, const std::string& bearer_token,
                      const std::string& body, double timeout_s) {
  if (url.tls) throw std::runtime_error("https is not supported by this build's uplink");
  asio::io_context io;
  beast::tcp_stream stream(io);
  const auto deadline =
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
  beast::error_code ec;
  asio::ip::tcp::resolver resolver(io);
  const auto endpoints = resolver.resolve(url.host, std::to_string(url.port), ec);
  if (ec) throw std::runtime_error("cannot resolve " + url.host + ": " + ec.message());
  stream.expires_after(deadline);
  stream.connect(endpoints, ec);
  if (ec)
    throw std::runtime_error("cannot connect to " + url.host + ":" + std::to_string(url.port) + ": " + ec.message());
  bhttp::request<bhttp::string_body> req(bhttp::verb::post, url.prefix + path, 11);
  req.set(bhttp::field::host, url.host + ":" + std::to_string(url.port));
  req.set(bhttp::field::authorization, "Bearer " + bearer_token);
  req.set(bhttp::field::content_type, "application/json");
  req.set(bhttp::field::user_agent, "insoled-uplink");
  req.keep_alive(false);
  req.body() = body;
  req.prepare_payload();
  bhttp::write(stream, req, ec);
  if (ec) throw std::runtime_error("cannot send to the hub: " + ec.message());
  beast::flat_buffer buffer;
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(1024 * 1024);
  bhttp::read(stream, buffer, parser, ec);
  if (ec) throw std::runtime_error("no answer from the hub: " + ec.message());
  stream.socket().shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  return {parser.get().result_int(), parser.get().body()};
}

}  // namespace insoled::server::uplink
