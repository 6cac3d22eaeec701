// libFuzzer target `http` (tests/fuzz/README.md): one raw HTTP request, parsed by Beast with the
// server's limits (as http_session does) and answered by the server's request_handler over a
// real SQLite file (30 days of summaries, real auth_service with fast hashes). Fixed credentials
// let the seeds reach the authenticated routes: "Bearer fuzz-admin-token",
// "Bearer fuzz-clinician-token", the cookie insoled_session=fuzz-session with X-CSRF-Token
// fuzz-csrf (an admin), the users ann / ann-password and root / root-password.
//
// Checked on every input: no crash, no sanitizer report, no exception out of the handler, and an
// answer that serialises as HTTP with a status from 100 to 599 whose JSON error body parses.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <unistd.h>

#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <nlohmann/json.hpp>

#include "db/episode_store.hpp"
#include "db/reader_pool.hpp"
#include "server/auth/auth_service.hpp"
#include "server/http/auth_gate.hpp"
#include "server/http/request_handler.hpp"
#include "server/link/status_board.hpp"
#include "tests/fuzz/fuzz_require.hpp"
#include "tests/support/summary_days.hpp"

using namespace insoled;
namespace bhttp = boost::beast::http;

namespace {

constexpr double now_s = 1797459991.0;  // fixed: the same input takes the same path

// The real gate, with three fixed credentials in front of it.
class fuzz_gate final : public server::http::access_gate {
 public:
  explicit fuzz_gate(server::auth::auth_service& s) : real_(s) {}
  server::http::login_answer login(std::string_view u, std::string_view p, std::string_view a, double t) override {
    return real_.login(u, p, a, t);
  }
  std::optional<server::http::caller> session(std::string_view id, double t) override {
    if (id == "fuzz-session")
      return server::http::caller{1, "root", server::http::caller_role::admin, std::nullopt, "fuzz-csrf", ""};
    return real_.session(id, t);
  }
  void logout(std::string_view id) override { real_.logout(id); }
  std::optional<server::http::caller> bearer(std::string_view token, double t) override {
    if (token == "fuzz-admin-token")
      return server::http::caller{1, "root", server::http::caller_role::admin, 7, "", ""};
    if (token == "fuzz-clinician-token")
      return server::http::caller{2, "ann", server::http::caller_role::clinician, 8, "", ""};
    return real_.bearer(token, t);
  }
  void record_access(const server::http::caller& w, std::string_view a, std::string_view id, std::string_view r,
                     double t) override {
    real_.record_access(w, a, id, r, t);
  }
  server::auth::auth_service* admin_service() override { return real_.admin_service(); }

 private:
  server::http::auth_gate real_;
};

struct world {
  std::string dir;
  config::http_config cfg;
  std::unique_ptr<server::auth::auth_service> auth;
  std::unique_ptr<fuzz_gate> gate;
  std::unique_ptr<db::reader_pool> readers;
  std::unique_ptr<server::status_board> board;
  server::http::wearer_list wearers;
  std::unique_ptr<server::http::request_handler> handler;

  world() {
    dir = (std::filesystem::temp_directory_path() / ("insoled-fuzz-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    const std::string db_path = dir + "/fuzz.db";
    {
      db::episode_store store(db_path);
      test::store_thirty_summary_days(store.db(), now_s);
    }
    auth = std::make_unique<server::auth::auth_service>(db_path, config::auth_limits{},
                                                        server::auth::password_cost::minimal);
    auth->add_user("root", server::auth::role::admin, "root-password", now_s);
    auth->add_user("ann", server::auth::role::clinician, "ann-password", now_s);
    gate = std::make_unique<fuzz_gate>(*auth);
    readers = std::make_unique<db::reader_pool>(db_path);
    board = std::make_unique<server::status_board>(now_s - 100, "fuzz", "ann");
    cfg.web_root = std::string(INSOLED_SOURCE_DIR) + "/web";
    cfg.requests_per_s_per_token = 1e9;  // the limiter would answer 429 to most inputs
    cfg.summaries_cache_s = 0;           // every input reaches the store and the writer
    wearers.push_back({.id = "w-fuzz_1",
                       .name = "Fuzz Wearer",
                       .group = "patient",
                       .tz = core::time_zone::utc(),
                       .lag_s = 0.69,
                       .max_lag_s = 2.79,
                       .status = board.get(),
                       .store = readers.get()});
    handler = std::make_unique<server::http::request_handler>(cfg, wearers, gate.get(), "fuzz", [] { return now_s; });
    check_the_wearer();
  }
  // The wearer as the server reports it, each field where it was put (a value placed in the wrong
  // member would leave every input running against another wearer than the one seeded).
  void check_the_wearer() {
    const auto get = [&](const std::string& target) {
      server::http::request req(bhttp::verb::get, target, 11);
      req.set(bhttp::field::authorization, "Bearer fuzz-admin-token");
      const auto res = handler->handle(req, "127.0.0.1");
      fuzz::require(res.result_int() == 200, "the fuzz wearer's routes answer 200");
      return nlohmann::json::parse(res.body().text());
    };
    const auto listed = get("/api/v1/wearers")["wearers"];
    fuzz::require(listed.size() == 1 && listed[0]["id"] == "w-fuzz_1" && listed[0]["name"] == "Fuzz Wearer" &&
                      listed[0]["group"] == "patient" && listed[0]["tz"] == "UTC",
                  "the fuzz wearer is listed with its id, name, group and zone");
    const auto status = get("/api/v1/wearers/w-fuzz_1/status");
    fuzz::require(status["lag_s"] == 0.69 && status["max_lag_s"] == 2.79 && status["link"]["source"] == "fuzz",
                  "the fuzz wearer's status shows its lags and its board");
    fuzz::require(get("/api/v1/wearers/w-fuzz_1/summaries/daily")["days"].size() == 30,
                  "the fuzz wearer's summaries come from its store");
  }
  ~world() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

world& the_world() {
  static world w;
  return w;
}

void check(const server::http::response& res) {
  const unsigned status = res.result_int();
  if (status < 100 || status > 599) std::abort();
  std::ostringstream out;
  out << res;
  if (out.str().rfind("HTTP/1.", 0) != 0) std::abort();
  if (status >= 400 && res[bhttp::field::content_type] == "application/json") {
    const auto j = nlohmann::json::parse(res.body().text(), nullptr, false);
    if (j.is_discarded() || !j.contains("error")) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  the_world();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& w = the_world();
  bhttp::request_parser<bhttp::string_body> parser;
  parser.header_limit(w.cfg.max_header_bytes);
  parser.body_limit(w.cfg.max_body_bytes);
  parser.eager(true);
  boost::beast::error_code ec;
  std::size_t used = 0;
  while (used < size && !parser.is_done()) {
    const auto n = parser.put(boost::asio::buffer(data + used, size - used), ec);
    if (ec == bhttp::error::need_more) break;
    if (ec) return 0;  // the session answers 400/413/431 and closes (tested in http_tests)
    if (n == 0) break;
    used += n;
  }
  if (!parser.is_done()) {
    parser.put_eof(ec);
    if (ec || !parser.is_done()) return 0;
  }
  const auto& req = parser.get();
  if (boost::beast::websocket::is_upgrade(req) && server::http::request_handler::is_stream_target(req.target())) {
    auto grant = w.handler->authorize_stream(req, "127.0.0.1");
    if (auto* refused = std::get_if<server::http::response>(&grant)) check(*refused);
    return 0;
  }
  check(w.handler->handle(req, "127.0.0.1"));
  return 0;
}
