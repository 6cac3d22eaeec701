#pragma once
// Certificates the tests make themselves with the openssl command: P-256 keys, a subjectAltName,
// a validity of some days from now (a negative count: already expired), self-signed or signed by
// a test CA. For the server's HTTPS and WSS (tests/server/http/tls_test.cpp) and the home's
// HTTPS uplink to a hub (tests/server/hub/uplink_tls_test.cpp).
//
// Errors: a failed openssl run is a test failure (EXPECT) with its stderr.

#include <string>

#include "tests/support/temp_dir.hpp"

namespace insoled::test {

struct pem_pair {
  std::string cert, key;  // paths of PEM files
};

// A key and a certificate "CN=<stem>" for `san` ("IP:127.0.0.1", "DNS:hub.test") valid for `days`
// from now (negative: expired), in `dir` as <stem>.pem and <stem>.key: self-signed (a CA) when
// `issuer` is null, otherwise signed by it.
pem_pair make_certificate(const temp_dir& dir, const std::string& stem, const std::string& san, int days,
                          const pem_pair* issuer = nullptr);

// A P-256 key that belongs to no certificate, as <stem>.key.
std::string make_key(const temp_dir& dir, const std::string& stem);

// A self-signed certificate for 127.0.0.1 and its key, and a key of nobody's certificate.
struct test_certificate {
  temp_dir dir;
  std::string cert, key, other_key;
  test_certificate();
};

}  // namespace insoled::test
