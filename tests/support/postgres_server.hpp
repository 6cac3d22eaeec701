#pragma once
// A private PostgreSQL server for one test program: `initdb` into a temporary folder, `postgres`
// on a free loopback port with its socket in that folder, run as the unprivileged `postgres`
// user (setpriv) when the test runs as root (CI does), stopped with a time bound.
//
// Lifetime: the constructor returns once the server accepts connections (a libpq ping loop with
// a deadline) or throws std::runtime_error with the server's log. The destructor stops it (a
// fast shutdown, SIGKILL after 10 s) and removes the folder. If the test program dies, the
// server gets SIGKILL too (setpriv --pdeathsig), so no test leaves one behind.
// Threading: one thread.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <sys/types.h>

namespace insoled::test {

class postgres_server {
 public:
  postgres_server();
  ~postgres_server();
  postgres_server(const postgres_server&) = delete;
  postgres_server& operator=(const postgres_server&) = delete;

  // "postgresql://insoled@127.0.0.1:PORT/DBNAME" (trust authentication on loopback).
  std::string url(const std::string& dbname = "postgres") const;
  // CREATE DATABASE name (a fresh one per test keeps tests apart). Throws on failure.
  void create_database(const std::string& name) const;
  std::uint16_t port() const { return port_; }

  // Fast shutdown (SIGINT), SIGKILL after `timeout`; true when it stopped by itself.
  bool stop(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  // SIGKILL, as a crash would (the next start recovers from the WAL).
  void kill_hard();
  // Starts it again on the same port and data; returns once it accepts connections.
  void start();
  bool running() const { return pid_ > 0; }

 private:
  void wait_ready(std::chrono::milliseconds timeout);
  std::string log_tail() const;

  std::filesystem::path dir_;
  std::uint16_t port_ = 0;
  pid_t pid_ = -1;
  bool as_postgres_ = false;
};

}  // namespace insoled::test
