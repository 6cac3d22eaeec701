#pragma once
// One private PostgreSQL server for the whole test program (started on first use, stopped at
// exit by the gtest environment) and a fresh database per test.

#include <atomic>
#include <cctype>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/postgres_server.hpp"

namespace insoled::test {

inline postgres_server& shared_postgres() {
  static std::unique_ptr<postgres_server> server;
  if (!server) {
    server = std::make_unique<postgres_server>();
    struct stopper : ::testing::Environment {
      std::unique_ptr<postgres_server>* s;
      explicit stopper(std::unique_ptr<postgres_server>* p) : s(p) {}
      void TearDown() override { s->reset(); }
    };
    ::testing::AddGlobalTestEnvironment(new stopper(&server));
  }
  return *server;
}

// A new empty database on the shared server; its URL.
inline std::string fresh_database() {
  static std::atomic<int> n{0};
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = "t" + std::to_string(++n) + "_";
  for (char c : std::string(info ? info->name() : "x"))
    if (std::isalnum(static_cast<unsigned char>(c)) && name.size() < 60) name += static_cast<char>(std::tolower(c));
  shared_postgres().create_database(name);
  return shared_postgres().url(name);
}

}  // namespace insoled::test
