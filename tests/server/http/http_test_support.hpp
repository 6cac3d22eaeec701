#pragma once
// A real server on an ephemeral 127.0.0.1 port over a real SQLite file, and a Beast client.
// The access gate is a small fake (users, passwords, tokens in memory): authentication itself is
// server/auth's and tested there; this tests what the routes do with its answers.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "config/daemon_config.hpp"
#include "db/episode_store.hpp"
#include "db/reader_pool.hpp"
#include "server/auth/auth_service.hpp"
#include "server/http/access_gate.hpp"
#include "server/http/http_server.hpp"
#include "server/link/status_board.hpp"
#include "tests/support/temp_dir.hpp"

namespace insoled::test {

class fake_gate : public server::http::access_gate {
 public:
  server::http::login_answer login(std::string_view user, std::string_view password, std::string_view remote_address,
                                   double now_s) override;
  // A user of locked_users: 30 s (login() answers rate_limited for them too); others: 0.
  std::optional<double> login_locked_for_s(std::string_view user, std::string_view remote_address,
                                           double now_s) override;
  std::optional<server::http::caller> session(std::string_view session_id, double now_s) override;
  void logout(std::string_view session_id) override;
  std::optional<server::http::caller> bearer(std::string_view token, double now_s) override;
  void record_access(const server::http::caller& who, std::string_view action, std::string_view wearer_id,
                     std::string_view remote_address, double now_s) override;

  std::vector<std::string> accesses() const;  // "user action wearer"
  int failed_logins = 0;
  std::set<std::string, std::less<>> locked_users;  // set before the requests
  // Called at the start of every login that checks a password (not one of locked_users), on the
  // thread that runs it (set before the requests).
  std::function<void()> on_login;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, server::http::caller> sessions_;
  std::vector<std::string> accesses_;
  int next_session_ = 0;
};

inline const std::string clinician_token = "clinician-token-0123456789";
inline const std::string admin_token = "admin-token-0123456789";
inline const std::string wearer_id = "w-test_1";

struct http_reply {
  unsigned status = 0;
  std::string body;
  std::map<std::string, std::string> headers;  // lowercase names
  std::string header(const std::string& name) const {
    const auto it = headers.find(name);
    return it == headers.end() ? std::string() : it->second;
  }
};

// One request on a fresh connection (or on `stream` when given, keep-alive).
http_reply fetch(std::uint16_t port, boost::beast::http::verb method, const std::string& target,
                 const std::map<std::string, std::string>& headers = {}, const std::string& body = {});
http_reply get(std::uint16_t port, const std::string& target, const std::string& token = clinician_token);
// Raw bytes out, everything the server answers until it closes (bounded by 5 s).
std::string raw_exchange(std::uint16_t port, const std::string& bytes);

// Fixed time base of the stored data: days before today in UTC.
struct stored_data {
  double today_start_t_s;  // 00:00 UTC today
  int episodes = 0;        // closed episodes stored
};

class http_fixture {
 public:
  // Stores 30 days of summaries, `episodes` walking/standing episodes across the last hours, two
  // gaps and an in-progress checkpoint; then starts the server with `cfg` tweaks applied.
  // `real_auth`: server/auth's auth_service on the same file (users root/root-password, admin, and
  // ann/ann-password, clinician, each with a token: real_token(...)) instead of the fake gate.
  explicit http_fixture(config::http_config cfg = default_config(), int episodes = 250, bool with_store = true,
                        bool real_auth = false);
  ~http_fixture();
  static config::http_config default_config();

  std::uint16_t port() const { return server_->port(); }
  server::status_board& status() { return status_; }
  fake_gate& gate() { return gate_; }
  const stored_data& data() const { return data_; }
  const std::string& db_path() const { return db_path_; }
  temp_dir& dir() { return dir_; }
  // With real_auth: the API token of "root" (admin) or "ann" (clinician).
  const std::string& real_token(bool admin) const { return admin ? root_token_ : ann_token_; }
  server::http::http_server& server() { return *server_; }

 private:
  temp_dir dir_;
  std::string db_path_;
  stored_data data_;
  config::http_config cfg_;
  fake_gate gate_;
  std::unique_ptr<server::auth::auth_service> auth_;
  std::unique_ptr<server::http::access_gate> auth_gate_;
  std::string root_token_, ann_token_;
  server::status_board status_;
  std::unique_ptr<db::reader_pool> readers_;
  std::unique_ptr<server::http::http_server> server_;
};

}  // namespace insoled::test
