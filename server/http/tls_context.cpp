#include "server/http/tls_context.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <openssl/err.h>
#include <openssl/ssl.h>
#include <openssl/x509.h>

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

}  // namespace insoled::server::http
