#include "server/http/tls_context.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <boost/asio/ip/address.hpp>
#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

namespace insoled::server::http {

namespace ssl = boost::asio::ssl;

namespace {

// OpenSSL's last error as text (and the queue emptied), or `fallback`.
std::string openssl_reason(const char* fallback) {
  const unsigned long e = ERR_peek_last_error();
  ERR_clear_error();
  if (e == 0) return fallback;
  const char* r = ERR_reason_error_string(e);
  return r ? r : fallback;
}

void check_readable(const char* key, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw tls_error(std::string(key) + " " + path + ": cannot read: " + std::strerror(errno));
}

}  // namespace

std::shared_ptr<ssl::context> make_server_tls_context(const std::string& cert_path, const std::string& key_path) {
  check_readable("http.tls.cert", cert_path);
  check_readable("http.tls.key", key_path);
  auto ctx = std::make_shared<ssl::context>(ssl::context::tls_server);
  SSL_CTX* native = ctx->native_handle();
  SSL_CTX_set_min_proto_version(native, TLS1_2_VERSION);
  SSL_CTX_set_options(
      native, SSL_OP_CIPHER_SERVER_PREFERENCE | SSL_OP_NO_RENEGOTIATION | SSL_OP_NO_COMPRESSION | SSL_OP_NO_TICKET);
  // An encrypted key fails here instead of asking for a passphrase on the terminal.
  SSL_CTX_set_default_passwd_cb(native, [](char*, int, int, void*) { return 0; });
  ERR_clear_error();
  if (SSL_CTX_use_certificate_chain_file(native, cert_path.c_str()) != 1)
    throw tls_error("http.tls.cert " + cert_path + ": not a PEM certificate: " + openssl_reason("unreadable"));
  if (SSL_CTX_use_PrivateKey_file(native, key_path.c_str(), SSL_FILETYPE_PEM) != 1) {
    const unsigned long e = ERR_peek_last_error();
    if (ERR_GET_LIB(e) == ERR_LIB_X509 && ERR_GET_REASON(e) == X509_R_KEY_VALUES_MISMATCH) {
      ERR_clear_error();
      throw tls_error("http.tls.key " + key_path + " does not belong to the certificate " + cert_path);
    }
    throw tls_error("http.tls.key " + key_path +
                    ": not a PEM private key (or encrypted): " + openssl_reason("unreadable"));
  }
  if (SSL_CTX_check_private_key(native) != 1)
    throw tls_error("http.tls.key " + key_path + " does not belong to the certificate " + cert_path + ": " +
                    openssl_reason("mismatch"));
  return ctx;
}

std::shared_ptr<ssl::context> make_client_tls_context(const std::string& ca_file, const char* ca_key) {
  auto ctx = std::make_shared<ssl::context>(ssl::context::tls_client);
  SSL_CTX* native = ctx->native_handle();
  SSL_CTX_set_min_proto_version(native, TLS1_2_VERSION);
  SSL_CTX_set_options(native, SSL_OP_NO_RENEGOTIATION | SSL_OP_NO_COMPRESSION);
  SSL_CTX_set_verify(native, SSL_VERIFY_PEER, nullptr);
  ERR_clear_error();
  if (!ca_file.empty()) {
    check_readable(ca_key, ca_file);
    if (SSL_CTX_load_verify_locations(native, ca_file.c_str(), nullptr) != 1)
      throw tls_error(std::string(ca_key) + " " + ca_file + ": not a PEM certificate: " + openssl_reason("unreadable"));
  } else if (SSL_CTX_set_default_verify_paths(native) != 1) {
    throw tls_error(std::string("the system's CA store cannot be read (set ") + ca_key +
                    "): " + openssl_reason("unreadable"));
  }
  return ctx;
}

void verify_peer_name(SSL* ssl, const std::string& host) {
  boost::system::error_code ec;
  (void)boost::asio::ip::make_address(host, ec);  // ec: not an IP address
  X509_VERIFY_PARAM* param = SSL_get0_param(ssl);
  X509_VERIFY_PARAM_set_hostflags(param, X509_CHECK_FLAG_NO_PARTIAL_WILDCARDS);
  const bool ok = !ec ? X509_VERIFY_PARAM_set1_ip_asc(param, host.c_str()) == 1
                      : SSL_set1_host(ssl, host.c_str()) == 1 && SSL_set_tlsext_host_name(ssl, host.c_str()) == 1;
  if (!ok) throw tls_error("the host name " + host + " cannot be checked: " + openssl_reason("refused"));
}

std::string handshake_failure(SSL* ssl, const std::string& fallback) {
  ERR_clear_error();
  const long v = SSL_get_verify_result(ssl);
  if (v == X509_V_OK) return fallback;
  return std::string("the hub's certificate is refused: ") + X509_verify_cert_error_string(v);
}

}  // namespace insoled::server::http
