#include "tests/support/test_certificate.hpp"

#include <chrono>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"

namespace insoled::test {

namespace {

constexpr const char* openssl = "/usr/bin/openssl";

void run_openssl(const std::vector<std::string>& argv) {
  const auto r = run_process(argv, {}, std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 0) << argv[1] << ": " << r.err;
}

}  // namespace

pem_pair make_certificate(const temp_dir& dir, const std::string& stem, const std::string& san, int days,
                          const pem_pair* issuer) {
  pem_pair p{dir.file(stem + ".pem"), dir.file(stem + ".key")};
  if (!issuer) {
    run_openssl({openssl, "req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes",
                 "-keyout", p.key, "-out", p.cert, "-days", std::to_string(days), "-subj", "/CN=" + stem, "-addext",
                 "subjectAltName=" + san});
    return p;
  }
  const auto csr = dir.file(stem + ".csr");
  const auto ext = dir.write(stem + ".ext", "subjectAltName=" + san + "\nbasicConstraints=CA:FALSE\n");
  run_openssl({openssl, "req", "-new", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes", "-keyout",
               p.key, "-out", csr, "-subj", "/CN=" + stem});
  run_openssl({openssl, "x509", "-req", "-in", csr, "-CA", issuer->cert, "-CAkey", issuer->key, "-days",
               std::to_string(days), "-extfile", ext, "-out", p.cert});
  return p;
}

std::string make_key(const temp_dir& dir, const std::string& stem) {
  const auto key = dir.file(stem + ".key");
  run_openssl({openssl, "genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out", key});
  return key;
}

test_certificate::test_certificate() {
  const auto p = make_certificate(dir, "cert", "IP:127.0.0.1", 2);
  cert = p.cert;
  key = p.key;
  other_key = make_key(dir, "other");
}

}  // namespace insoled::test
