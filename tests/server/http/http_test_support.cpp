#include "tests/server/http/http_test_support.hpp"

#include <cmath>

#include <boost/asio/connect.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>

#include "core/daily/time_zone.hpp"
#include "server/base/host_clock.hpp"
#include "server/http/auth_gate.hpp"
#include "tests/support/summary_days.hpp"

namespace insoled::test {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using server::http::caller;
using server::http::caller_role;
using server::http::login_answer;

login_answer fake_gate::login(std::string_view user, std::string_view password, std::string_view, double) {
  login_answer a;
  if (locked_users.contains(user)) {  // as auth_service: refused before any password check
    a.result = login_answer::outcome::rate_limited;
    a.retry_after_s = 30;
    return a;
  }
  if (on_login) on_login();
  std::lock_guard lock(mutex_);
  if (failed_logins >= 5) {
    a.result = login_answer::outcome::rate_limited;
    a.retry_after_s = 30;
    return a;
  }
  const bool clinician = user == "ann" && password == "ann-password";
  const bool admin = user == "root" && password == "root-password";
  if (!clinician && !admin) {
    ++failed_logins;
    return a;
  }
  a.result = login_answer::outcome::ok;
  a.session_id = "session-" + std::to_string(++next_session_);
  a.csrf_token = "csrf-" + std::to_string(next_session_);
  a.who = {admin ? 2 : 1, std::string(user), admin ? caller_role::admin : caller_role::clinician,
           std::nullopt,  a.csrf_token,      {}};
  sessions_[a.session_id] = a.who;
  return a;
}

std::optional<double> fake_gate::login_locked_for_s(std::string_view user, std::string_view, double) {
  return locked_users.contains(user) ? 30.0 : 0.0;
}

std::optional<caller> fake_gate::session(std::string_view id, double) {
  std::lock_guard lock(mutex_);
  const auto it = sessions_.find(std::string(id));
  if (it == sessions_.end()) return std::nullopt;
  return it->second;
}

void fake_gate::logout(std::string_view id) {
  std::lock_guard lock(mutex_);
  sessions_.erase(std::string(id));
}

std::optional<caller> fake_gate::bearer(std::string_view token, double) {
  if (token == clinician_token) return caller{1, "ann", caller_role::clinician, 11, "", {}};
  if (token == admin_token) return caller{2, "root", caller_role::admin, 12, "", {}};
  return std::nullopt;
}

void fake_gate::record_access(const caller& who, std::string_view action, std::string_view wearer, std::string_view,
                              double) {
  std::lock_guard lock(mutex_);
  accesses_.push_back(who.user + " " + std::string(action) + " " + std::string(wearer));
}

std::vector<std::string> fake_gate::accesses() const {
  std::lock_guard lock(mutex_);
  return accesses_;
}

namespace {

http_reply reply_of(const bhttp::response<bhttp::string_body>& res) {
  http_reply r;
  r.status = res.result_int();
  r.body = res.body();
  for (const auto& f : res) {
    std::string name(f.name_string());
    for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    r.headers[name] = std::string(f.value());
  }
  return r;
}

}  // namespace

http_reply fetch(std::uint16_t port, bhttp::verb method, const std::string& target,
                 const std::map<std::string, std::string>& headers, const std::string& body) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(10));
  stream.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  bhttp::request<bhttp::string_body> req{method, target, 11};
  req.set(bhttp::field::host, "127.0.0.1:" + std::to_string(port));
  for (const auto& [k, v] : headers) req.set(k, v);
  req.body() = body;
  if (!body.empty() || method == bhttp::verb::post) req.prepare_payload();
  bhttp::write(stream, req);
  beast::flat_buffer buffer;
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(64u << 20);
  parser.skip(method == bhttp::verb::head);
  bhttp::read(stream, buffer, parser);
  beast::error_code ec;
  stream.socket().shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  return reply_of(parser.get());
}

http_reply get(std::uint16_t port, const std::string& target, const std::string& token) {
  std::map<std::string, std::string> h;
  if (!token.empty()) h["Authorization"] = "Bearer " + token;
  return fetch(port, bhttp::verb::get, target, h);
}

std::string raw_exchange(std::uint16_t port, const std::string& bytes) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(5));
  stream.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  beast::error_code ec;
  asio::write(stream, asio::buffer(bytes), ec);
  std::string out;
  char buf[4096];
  while (true) {
    const auto n = stream.read_some(asio::buffer(buf), ec);
    out.append(buf, n);
    if (ec) break;
  }
  return out;
}

config::http_config http_fixture::default_config() {
  config::http_config c;
  c.port = 0;
  c.web_root = std::string(INSOLED_SOURCE_DIR) + "/web";
  c.requests_per_s_per_token = 1000;
  return c;
}

http_fixture::http_fixture(config::http_config cfg, int episodes, bool with_store, bool real_auth)
    : db_path_(dir_.file("insoled.db")), cfg_(std::move(cfg)), status_(server::host_now_s(), "test source", "ann") {
  const double now = server::host_now_s();
  data_.today_start_t_s = std::floor(now / 86400) * 86400;
  if (with_store) {
    db::episode_store store(db_path_);
    std::vector<db::store_item> items;
    for (int i = 0; i < episodes; ++i) {
      core::episode e;
      e.st = i % 2 ? core::state::walking : core::state::standing;
      e.start_t_s = now - 600 - (episodes - i) * 60.0;
      e.end_t_s = e.start_t_s + 60;
      e.steps = i % 2 ? 100 : 0;
      e.classifier = "ann";
      e.mean_confidence = 0.9;
      items.emplace_back(e);
    }
    items.emplace_back(core::gap{now - 590, now - 580});
    items.emplace_back(core::gap{now - 3 * 86400.0, now - 3 * 86400.0 + 120});
    core::episode open;
    open.st = core::state::walking;
    open.start_t_s = now - 300;
    open.end_t_s = now - 10;
    open.steps = 400;
    open.classifier = "ann";
    open.mean_confidence = 0.8;
    items.emplace_back(db::checkpoint{open});
    store.write(items);
    data_.episodes = episodes;
    store_thirty_summary_days(store.db(), now);
    readers_ = std::make_unique<db::reader_pool>(db_path_);
  }
  server::http::wearer_view w{.id = wearer_id,
                              .name = "Test Wearer",
                              .group = "patient",
                              .tz = core::time_zone::utc(),
                              .lag_s = 0.69,
                              .max_lag_s = 2.79,
                              .status = &status_,
                              .store = readers_.get()};
  server::http::access_gate* gate = &gate_;
  if (real_auth) {
    auth_ = std::make_unique<server::auth::auth_service>(db_path_, config::auth_limits{},
                                                         server::auth::password_cost::minimal);
    auth_->add_user("root", server::auth::role::admin, "root-password", now);
    auth_->add_user("ann", server::auth::role::clinician, "ann-password", now);
    root_token_ = auth_->create_token("root", std::nullopt, now).token;
    ann_token_ = auth_->create_token("ann", std::nullopt, now).token;
    auth_gate_ = std::make_unique<server::http::auth_gate>(*auth_);
    gate = auth_gate_.get();
  }
  server_ = std::make_unique<server::http::http_server>(cfg_, server::http::wearer_list{w}, gate, "test-version", 0.01);
  server_->attach({&status_});
  server_->start();
}

http_fixture::~http_fixture() { server_->stop(); }

}  // namespace insoled::test
