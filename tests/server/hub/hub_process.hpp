#pragma once
// A real `insoled hub` as a process, and a wearer registered at it through the admin commands:
// for the tests that run the clinic as its users do (homes uplinking to a hub).

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/child_process.hpp"
#include "tests/support/process.hpp"

namespace insoled::test {

// `insoled hub` over `db_url` on 127.0.0.1:`port`, once it says it listens (a failure, with its log,
// otherwise). `sets`: more configuration, "KEY=VALUE" each.
inline std::unique_ptr<child_process> start_hub(const std::string& db_url, std::uint16_t port,
                                                const std::vector<std::string>& sets = {}) {
  std::vector<std::string> args = {"hub", "--set", "hub.database_url=" + db_url, "--set",
                                   "http.port=" + std::to_string(port)};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  auto hub = std::make_unique<child_process>(insoled_argv(args));
  EXPECT_TRUE(hub->wait_for_stderr("dashboard and ingest at", std::chrono::seconds(30))) << hub->err();
  return hub;
}

// Registers wearer `id` (healthy, 1.7 m, zone `tz`) at the hub's database `db_url` with
// `insoled hub wearer add`: the device token `insoled hub device-token` prints for its home ("" and
// a failure when either command fails).
inline std::string add_hub_wearer(const std::string& db_url, const std::string& id, const std::string& name,
                                  const std::string& tz = "UTC") {
  using namespace std::chrono_literals;
  auto r = run_insoled({"hub", "wearer", "add", id, "--name", name, "--group", "healthy", "--tz", tz, "--height", "1.7",
                        "--set", "hub.database_url=" + db_url});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  r = run_insoled({"hub", "device-token", id, "--set", "hub.database_url=" + db_url});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto token = last_line(r.out);
  EXPECT_TRUE(token.starts_with("insoled_dev_")) << r.out;
  return r.exit_code == 0 ? token : std::string();
}

}  // namespace insoled::test
