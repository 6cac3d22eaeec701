// Argon2id hashes and the random secrets: round trips, formats, and what a wrong or malformed
// input gives.
#include "server/auth/password_hash.hpp"

#include <set>

#include <gtest/gtest.h>

#include "server/auth/secret.hpp"

using namespace insoled::server::auth;

TEST(password_hash, an_interactive_argon2id_hash_verifies_its_password_only) {
  const auto h = hash_password("correct horse", password_cost::interactive);
  EXPECT_TRUE(h.starts_with("$argon2id$v=19$m=65536,t=2,")) << h;
  EXPECT_TRUE(verify_password(h, "correct horse"));
  EXPECT_FALSE(verify_password(h, "correct horsE"));
  EXPECT_FALSE(verify_password(h, ""));
}

TEST(password_hash, two_hashes_of_one_password_differ_by_their_salt) {
  const auto a = hash_password("same", password_cost::minimal);
  const auto b = hash_password("same", password_cost::minimal);
  EXPECT_NE(a, b);
  EXPECT_TRUE(verify_password(a, "same"));
  EXPECT_TRUE(verify_password(b, "same"));
}

TEST(password_hash, a_malformed_hash_verifies_nothing) {
  EXPECT_FALSE(verify_password("", "x"));
  EXPECT_FALSE(verify_password("$argon2id$garbage", "x"));
  EXPECT_FALSE(verify_password(std::string(1000, 'a'), "x"));
}

TEST(secret, random_secrets_are_256_bits_of_base64url) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const auto s = random_secret();
    EXPECT_EQ(s.size(), 43u);
    EXPECT_EQ(s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_"),
              std::string::npos)
        << s;
    EXPECT_TRUE(is_secret_text(s)) << s;
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(secret, only_the_form_of_a_random_secret_is_secret_text) {
  const auto s = random_secret();
  EXPECT_FALSE(is_secret_text(""));
  EXPECT_FALSE(is_secret_text(s.substr(1)));
  EXPECT_FALSE(is_secret_text(s + "A"));
  EXPECT_FALSE(is_secret_text(std::string(100000, 'a')));
  for (const char bad : {'=', '+', '/', ' ', ';', '\0', '\xff'}) {
    std::string t = s;
    t[20] = bad;
    EXPECT_FALSE(is_secret_text(t)) << static_cast<int>(bad);
  }
  EXPECT_TRUE(is_secret_text(std::string(43, '-')));
}

TEST(secret, hashes_are_blake2b_256_of_the_text) {
  EXPECT_EQ(hash_secret("abc"), hash_secret("abc"));
  EXPECT_NE(hash_secret("abc"), hash_secret("abd"));
  // Unkeyed BLAKE2b with a 32-byte digest of "abc" (Python's hashlib.blake2b(digest_size=32)).
  std::string hex;
  for (const auto b : hash_secret("abc")) {
    constexpr const char* digits = "0123456789abcdef";
    hex += digits[static_cast<unsigned>(b) >> 4];
    hex += digits[static_cast<unsigned>(b) & 15];
  }
  EXPECT_EQ(hex, "bddd813c634239723171ef3fee98579b94964e3bb1cb3e427262c8c068d52319");
}

TEST(secret, constant_time_equality_compares_contents_and_lengths) {
  EXPECT_TRUE(equal_constant_time("abc", "abc"));
  EXPECT_TRUE(equal_constant_time("", ""));
  EXPECT_FALSE(equal_constant_time("abc", "abd"));
  EXPECT_FALSE(equal_constant_time("abc", "abcd"));
}
