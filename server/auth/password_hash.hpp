#pragma once
// Password hashes: Argon2id through libsodium's crypto_pwhash_str, whose text carries its
// algorithm, cost and salt.
//
// Cost: interactive (crypto_pwhash_OPSLIMIT_INTERACTIVE = 2 passes, MEMLIMIT_INTERACTIVE =
// 64 MiB): libsodium's level for logins a person waits for; about 0.2 s of CPU on this (shared)
// machine. The moderate level (256 MiB, ~0.7 s) would let a few concurrent logins take most of a
// home computer's memory. `minimal` (1 pass, 8 KiB) exists for tests only.
//
// Threading: thread-safe; at most one hash or check runs at a time in the process (each takes the
// cost's memory), the others wait.

#include <optional>
#include <string>
#include <string_view>

namespace insoled::server::auth {

enum class password_cost { interactive, minimal /* tests only */ };

// Throws std::runtime_error when libsodium fails (out of memory).
std::string hash_password(std::string_view password, password_cost cost);

// True when `password` matches `hash` (a crypto_pwhash_str text). A malformed hash gives false.
bool verify_password(std::string_view hash, std::string_view password);

}  // namespace insoled::server::auth
