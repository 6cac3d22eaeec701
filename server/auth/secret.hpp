#pragma once
// Random secrets (session ids, CSRF and API tokens) and the hashes they are stored as, from
// libsodium. Thread-safe.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace insoled::server::auth {

// The BLAKE2b-256 hash (crypto_generichash) of a secret's text: what the database keeps.
using secret_hash = std::array<std::byte, 32>;

// Initialises libsodium once (further calls are cheap). Throws std::runtime_error when it cannot.
void init_sodium();

// What every API token begins with, before its secret, at home and at the hub.
inline constexpr std::string_view api_token_prefix = "insoled_";

// `bytes` random bytes from libsodium's CSPRNG, encoded base64url without padding
// (32 bytes: 256 bits, 43 characters).
std::string random_secret(std::size_t bytes = 32);

// True when `text` has the form random_secret() gives for 32 bytes: exactly 43 characters of the
// base64url alphabet. Session ids, CSRF tokens and the part of an API or device token after its
// prefix have this form; a presented credential of any other form is refused before any hashing
// or store lookup (it looks only at the presented text, never at a stored secret).
bool is_secret_text(std::string_view text);

secret_hash hash_secret(std::string_view secret);

// Equal contents, in time that depends on the lengths only (sodium_memcmp).
bool equal_constant_time(std::string_view a, std::string_view b);

}  // namespace insoled::server::auth
