#pragma once
// The TLS side of a server, in one place for every server of the project (the clinicians'
// server here, the clinic hub's HTTPS endpoint): an OpenSSL context through asio::ssl made from
// a PEM certificate chain and its private key, TLS 1.2 and newer only, server cipher order, no
// renegotiation, no compression, no session tickets.
//
//   auto ctx = make_server_tls_context(cfg.tls_cert, cfg.tls_key);  // throws tls_error
//   boost::beast::ssl_stream<boost::beast::tcp_stream> s(std::move(socket), *ctx);
//
// Errors: tls_error, one line that names the file and says what is wrong: missing or unreadable,
// not a PEM certificate (or key), or a key that does not belong to the certificate. Threading:
// the context is shared by every connection and used read-only after it is made (OpenSSL
// contexts are thread-safe for that); it must outlive them.

#include <memory>
#include <stdexcept>
#include <string>

#include <boost/asio/ssl/context.hpp>

namespace insoled::server::http {

struct tls_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::shared_ptr<boost::asio::ssl::context> make_server_tls_context(const std::string& cert_path,
                                                                   const std::string& key_path);

}  // namespace insoled::server::http
