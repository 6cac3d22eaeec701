#include "server/auth/password_hash.hpp"

#include <mutex>
#include <stdexcept>

#include <sodium.h>

#include "server/auth/secret.hpp"

namespace insoled::server::auth {

namespace {

std::mutex& hashing_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string hash_password(std::string_view password, password_cost cost) {
  init_sodium();
  const bool fast = cost == password_cost::minimal;
  const unsigned long long ops = fast ? crypto_pwhash_OPSLIMIT_MIN : crypto_pwhash_OPSLIMIT_INTERACTIVE;
  const std::size_t mem = fast ? crypto_pwhash_MEMLIMIT_MIN : crypto_pwhash_MEMLIMIT_INTERACTIVE;
  char out[crypto_pwhash_STRBYTES];
  std::lock_guard lock(hashing_mutex());
  if (crypto_pwhash_str_alg(out, password.data(), password.size(), ops, mem, crypto_pwhash_ALG_ARGON2ID13) != 0)
    throw std::runtime_error("password hashing failed (out of memory)");
  return out;
}

bool verify_password(std::string_view hash, std::string_view password) {
  init_sodium();
  // crypto_pwhash_str_verify wants a NUL-terminated string of at most STRBYTES - 1 characters.
  if (hash.size() >= crypto_pwhash_STRBYTES) return false;
  char text[crypto_pwhash_STRBYTES] = {};
  hash.copy(text, hash.size());
  std::lock_guard lock(hashing_mutex());
  return crypto_pwhash_str_verify(text, password.data(), password.size()) == 0;
}

}  // namespace insoled::server::auth
