#include "server/auth/secret.hpp"

#include <stdexcept>
#include <vector>

#include <sodium.h>

namespace insoled::server::auth {

void init_sodium() {
  // sodium_init is thread-safe and returns 1 once it has already succeeded.
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

std::string random_secret(std::size_t bytes) {
  init_sodium();
  std::vector<unsigned char> raw(bytes);
  randombytes_buf(raw.data(), raw.size());
  constexpr int variant = sodium_base64_VARIANT_URLSAFE_NO_PADDING;
  std::string text(sodium_base64_ENCODED_LEN(bytes, variant), '\0');
  sodium_bin2base64(text.data(), text.size(), raw.data(), raw.size(), variant);
  sodium_memzero(raw.data(), raw.size());
  text.resize(text.find('\0'));  // the encoded length counts the terminating NUL
  return text;
}

bool is_secret_text(std::string_view text) {
  constexpr std::size_t secret_chars = 43;  // 256 bits in base64url without padding
  if (text.size() != secret_chars) return false;
  for (const char c : text)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_'))
      return false;
  return true;
}

secret_hash hash_secret(std::string_view secret) {
  init_sodium();
  secret_hash out;
  crypto_generichash(reinterpret_cast<unsigned char*>(out.data()), out.size(),
                     reinterpret_cast<const unsigned char*>(secret.data()), secret.size(), nullptr, 0);
  return out;
}

bool equal_constant_time(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  return a.empty() || sodium_memcmp(a.data(), b.data(), a.size()) == 0;
}

}  // namespace insoled::server::auth
