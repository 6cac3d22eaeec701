#pragma once
// TLS in one place for the project: the server side of every server (the clinicians' server,
// the clinic hub's HTTPS endpoint) and the client side of the home's uplink. The server's is an OpenSSL context through
// asio::ssl made from a PEM certificate chain and its private key, TLS 1.2 and newer only, server cipher order, no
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
#include <openssl/ssl.h>

namespace insoled::server::http {

struct tls_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::shared_ptr<boost::asio::ssl::context> make_server_tls_context(const std::string& cert_path,
                                                                   const std::string& key_path);

// The client side (the home's uplink to the hub): TLS 1.2 and newer, the peer's certificate
// verified against the PEM file `ca_file` (its CAs only) or, when it is empty, the system's
// store (/etc/ssl/certs); no compression, no renegotiation. The host name is checked per
// connection (verify_peer_name). Errors: tls_error, one line naming `ca_key` and the file.
std::shared_ptr<boost::asio::ssl::context> make_client_tls_context(const std::string& ca_file,
                                                                   const char* ca_key = "uplink.ca_file");

// Before the handshake of a client connection `ssl` to `host` (a DNS name or an IP address):
// the certificate must name it (subjectAltName; a DNS name also goes out as SNI). Throws
// tls_error when OpenSSL refuses the name.
void verify_peer_name(SSL* ssl, const std::string& host);

// Why a client handshake failed, for one log line: the certificate check's verdict ("certificate
// has expired", "hostname mismatch", "unable to get local issuer certificate", ...) when the
// peer's certificate was refused, otherwise `fallback` (the transport's error).
std::string handshake_failure(SSL* ssl, const std::string& fallback);

}  // namespace insoled::server::http
