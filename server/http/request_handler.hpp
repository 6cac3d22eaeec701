#pragma once
// One HTTP request in, one response out: the API's routing, authentication (Bearer token or
// session cookie through access_gate), Origin and CSRF checks on state-changing requests, the
// per-token rate limit, the session routes, the dashboard's static files, and errors as JSON
// {"error","detail"} (docs/api.md). No I/O of its own besides the store and the files, so the
// session classes, the tests and the fuzzer call it the same way.
//
// Threading: handle() and authorize_stream() from any I/O thread at once. Lifetime: the
// wearers, the gate and the config must outlive the handler.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "config/daemon_config.hpp"
#include "server/http/access_gate.hpp"
#include "server/http/api_error.hpp"
#include "server/http/http_types.hpp"
#include "server/http/ingest_route.hpp"
#include "server/http/rate_limiter.hpp"
#include "server/http/static_files.hpp"
#include "server/http/wearer_routes.hpp"
#include "server/http/wearer_store.hpp"
#include "server/http/wearer_view.hpp"

namespace insoled::server::http {

inline constexpr std::string_view session_cookie = "insoled_session";

// A login's body (POST /api/v1/session {"user","password"}), parsed once: where the session routes
// the login (request_handler::plan reads the user for the lockout check) and then by the login
// itself (handle()). `error`: the 400 the login answers, after its Origin, availability and
// Content-Type checks; user and password are then empty.
struct login_body {
  std::string user;
  std::string password;
  std::optional<api_error> error;
};
login_body parse_login_body(std::string_view body);

// What the session does with a request before handle() (request_handler::plan).
struct request_plan {
  // Whether it hashes a password (Argon2id, ~0.2 s of CPU): a login, an admin adding a user or
  // setting a password; the session runs those on the slow_worker, off its I/O thread. Not a login
  // the gate already knows to be locked out (access_gate::login_locked_for_s), nor one handle()
  // refuses for its body: handle() answers those at once, with no hashing, on the caller's thread.
  bool needs_worker = false;
  // A login's body, parsed here for handle() to take (POST /api/v1/session with a gate).
  std::optional<login_body> login;
};

struct stream_grant {
  caller who;
  const wearer_view* wearer = nullptr;
};

// What the clinic hub (server/hub) puts in place of the home's parts: its wearer_store over
// PostgreSQL (instead of the wearers' SQLite files) and POST /ingest. Both must outlive the server.
struct hub_parts {
  wearer_store* store = nullptr;
  ingest_route* ingest = nullptr;
};

class request_handler {
 public:
  // `gate` null: no authentication available, every route but /health answers 401.
  // `now_s`: the host clock (host_now_s), replaceable in tests. `hub`: empty at home, where the
  // routes read `wearers`' stores.
  request_handler(const config::http_config& cfg, const wearer_list& wearers, access_gate* gate, std::string version,
                  std::function<double()> now_s, hub_parts hub = {});

  // `login`: plan(req, ...).login when the session planned the request (its body is then not
  // parsed again), else null (parsed here when it is a login).
  response handle(const request& req, std::string_view remote_address, const login_body* login = nullptr);

  // The WebSocket handshake of /api/v1/wearers/{id}/stream: the caller and the wearer, or the
  // error response to send instead. Checks Origin unless a Bearer token is sent (browsers send
  // cookies cross-site, never an Authorization header).
  std::variant<response, stream_grant> authorize_stream(const request& req, std::string_view remote_address);

  // Whether `target` is a stream path (/api/v1/wearers/{id}/stream).
  static bool is_stream_target(std::string_view target);
  // Where the session runs `req` (request_plan), a login's body parsed on the way.
  request_plan plan(const request& req, std::string_view remote_address) const;

 private:
  response dispatch(const request& req, std::string_view remote_address, double now_s, const login_body* login);
  response session_route(const request& req, std::string_view remote_address, double now_s, const login_body* login);
  response static_route(const request& req, std::string_view path);
  // The caller of an API request, or throws api_error 401 / 429; 403 for a device token unless
  // `device_ok` (POST /ingest).
  caller authenticate(const request& req, std::string_view remote_address, double now_s, bool device_ok = false);
  // 403 unless Origin is this server (state-changing requests and stream handshakes).
  void check_origin(const request& req) const;

  const config::http_config& cfg_;
  const wearer_list& wearers_;
  access_gate* gate_;
  std::string version_;
  std::function<double()> now_s_;
  std::unique_ptr<wearer_store> home_store_;  // at home: over `wearers`
  wearer_store* store_;
  ingest_route* ingest_;
  std::unique_ptr<wearer_routes> routes_;
  static_files files_;
  rate_limiter per_token_;
  rate_limiter failed_auth_;  // per address: guessing tokens or session ids
};

}  // namespace insoled::server::http
