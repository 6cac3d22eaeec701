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
    wearers.push_back(
        {"w-fuzz_1", "Fuzz Wearer", "patient", core::time_zone::utc(), 0.69, 2.79, "fuzz", board.get(), readers.get()});
    handler = std::make_unique<server::http::request_handler>(cfg, wearers, gate.get(), "fuzz", [] { return now_s; });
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
    const auto j = nlohmann::json::parse(res.body(), nullptr, false);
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
