#pragma once
// The home's HTTP/1.1 client to the hub: POSTs of a JSON body over one kept-alive connection,
// plain (http://) or TLS (https://: TLS 1.2+, the hub's certificate verified against
// uplink.ca_file or the system's store, and its name checked against the url's host; made by
// server/http/tls_context.hpp). One connection is reused while the hub keeps it open, so a status
// a second costs one request, not a TCP and TLS handshake; a reused connection that turns out
// closed (the hub's idle timeout, a restart) is replaced once within the same post (ingest is
// idempotent, a repeated batch stores nothing twice).
//
// Bounds: each post (the host name's lookup, connect, handshake, send and answer) within
// timeout_s (the lookup by host_lookup.hpp: the system resolver's own timeouts can be longer); an
// answer of at most 1 MiB.
//
// Threading: one thread (the sender's); blocking. Errors: the constructor throws
// http::tls_error for a CA file that cannot be loaded; post() throws std::runtime_error with one
// line (cannot resolve, the lookup timed out, cannot connect, the TLS handshake and why the
// certificate was refused, timed out, reset, an answer too large or not HTTP) and closes the
// connection.

#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>

#include "server/uplink/host_lookup.hpp"
#include "server/uplink/hub_url.hpp"

namespace insoled::server::uplink {

struct post_result {
  unsigned status = 0;
  std::string body;
};

class hub_client {
 public:
  hub_client(hub_url url, const std::string& ca_file, double timeout_s);
  ~hub_client();
  hub_client(const hub_client&) = delete;
  hub_client& operator=(const hub_client&) = delete;

  post_result post_json(const std::string& path, const std::string& bearer_token, const std::string& body);
  void close();

 private:
  using clock = std::chrono::steady_clock;
  void connect(clock::time_point deadline);
  template <class Stream>
  post_result exchange(Stream& s, const std::string& path, const std::string& bearer_token, const std::string& body,
                       clock::time_point deadline, bool& keep_open);
  boost::beast::tcp_stream& tcp();

  hub_url url_;
  std::string where_;  // host:port, for the errors
  double timeout_s_;
  clock::duration timeout_;
  host_lookup lookup_;  // of url_.host
  boost::asio::io_context io_;
  std::shared_ptr<boost::asio::ssl::context> tls_;  // https only
  std::optional<boost::beast::tcp_stream> plain_;
  std::optional<boost::beast::ssl_stream<boost::beast::tcp_stream>> secure_;
  boost::beast::flat_buffer buffer_;
};

}  // namespace insoled::server::uplink
