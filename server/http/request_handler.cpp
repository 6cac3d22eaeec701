#include "server/http/request_handler.hpp"

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/http/admin_routes.hpp"
#include "server/http/api_error.hpp"
#include "server/http/sqlite_wearer_store.hpp"

namespace insoled::server::http {

namespace {

using beast_http::field;
using beast_http::status;
using beast_http::to_string;
using beast_http::verb;
using nlohmann::json;

std::vector<std::string_view> split_path(std::string_view path) {
  std::vector<std::string_view> out;
  while (!path.empty()) {
    const auto slash = path.find('/');
    out.push_back(path.substr(0, slash));
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  return out;
}

// Constant time in the length of `a` and `b` together.
bool same_secret(std::string_view a, std::string_view b) {
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    diff |= static_cast<unsigned>(static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]));
  return diff == 0;
}

std::optional<std::string_view> cookie_value(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const auto semi = header.find(';');
    auto item = header.substr(0, semi);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    const auto eq = item.find('=');
    if (eq != std::string_view::npos && item.substr(0, eq) == name) return item.substr(eq + 1);
    if (semi == std::string_view::npos) break;
    header.remove_prefix(semi + 1);
  }
  return std::nullopt;
}

const char* role_name(caller_role r) { return r == caller_role::admin ? "admin" : "clinician"; }

response json_ok(const request& req, const json& body, status s = status::ok) {
  auto res = make_response(req, s, json_text(body), "application/json");
  res.set(field::cache_control, "no-store");
  return res;
}

bool state_changing(verb v) { return v != verb::get && v != verb::head && v != verb::options; }

}  // namespace

login_body parse_login_body(std::string_view text) {
  login_body b;
  const auto body = json::parse(text, nullptr, false);
  if (body.is_discarded() || !body.is_object())
    b.error = bad_parameter("body", "must be a JSON object");
  else if (!body.contains("user") || !body["user"].is_string())
    b.error = bad_parameter("user", "must be a string");
  else if (!body.contains("password") || !body["password"].is_string())
    b.error = bad_parameter("password", "must be a string");
  else {
    b.user = body["user"].get<std::string>();
    b.password = body["password"].get<std::string>();
  }
  return b;
}

request_handler::request_handler(const config::http_config& cfg, const wearer_list& wearers, access_gate* gate,
                                 std::string version, std::function<double()> now_s, hub_parts hub)
    : cfg_(cfg),
      wearers_(wearers),
      gate_(gate),
      version_(std::move(version)),
      now_s_(std::move(now_s)),
      files_(cfg.web_root),
      per_token_(cfg.requests_per_s_per_token, std::max(1.0, 4 * cfg.requests_per_s_per_token)),
      failed_auth_(1, 20) {
  if (!hub.store) home_store_ = std::make_unique<sqlite_wearer_store>(wearers_, version_);
  store_ = hub.store ? hub.store : home_store_.get();
  ingest_ = hub.ingest;
  if (gate_) routes_ = std::make_unique<wearer_routes>(*store_, *gate_, cfg.summaries_cache_s);
}

bool request_handler::is_stream_target(std::string_view target) {
  const auto path = target.substr(0, target.find('?'));
  const auto seg = split_path(path);
  return seg.size() == 6 && seg[0].empty() && seg[1] == "api" && seg[2] == "v1" && seg[3] == "wearers" &&
         seg[5] == "stream";
}

request_plan request_handler::plan(const request& req, std::string_view remote_address) const {
  request_plan p;
  if (req.method() != verb::post) return p;
  const auto path = req.target().substr(0, req.target().find('?'));
  if (path == "/api/v1/users" || path.starts_with("/api/v1/users/")) {
    p.needs_worker = true;
    return p;
  }
  if (path != "/api/v1/session" || !gate_) return p;  // no gate: answered 503 at once
  p.login = parse_login_body(req.body());
  if (p.login->error) return p;  // refused as fast on this thread
  const auto locked_s = gate_->login_locked_for_s(p.login->user, remote_address, now_s_());
  p.needs_worker = !(locked_s && *locked_s > 0);
  return p;
}

response request_handler::handle(const request& req, std::string_view remote_address, const login_body* login) {
  const double now_s = now_s_();
  try {
    return dispatch(req, remote_address, now_s, login);
  } catch (const api_error& e) {
    auto res = make_error(req, e.status, e.error, e.detail);
    if (e.retry_after_s) res.set(field::retry_after, std::to_string(static_cast<long>(std::ceil(*e.retry_after_s))));
    if (!e.allow.empty()) res.set(field::allow, e.allow);
    return res;
  } catch (const std::exception& e) {
    return make_error(req, status::internal_server_error, "internal", e.what());
  }
}

void request_handler::check_origin(const request& req) const {
  const auto origin = req[field::origin];
  const auto host = req[field::host];
  const std::string expected = (cfg_.tls_cert.empty() ? "http://" : "https://") + std::string(host);
  if (origin.empty() || host.empty() || origin != expected)
    throw api_error(status::forbidden, "bad_origin",
                    "Origin must be this server (" + expected + "), got \"" + std::string(origin) + "\"");
}

caller request_handler::authenticate(const request& req, std::string_view remote_address, double now_s,
                                     bool device_ok) {
  std::optional<caller> who;
  bool by_cookie = false;
  const auto auth = req[field::authorization];
  if (!auth.empty()) {
    if (gate_ && auth.size() > 7 && auth.substr(0, 7) == "Bearer ") who = gate_->bearer(auth.substr(7), now_s);
  } else if (const auto c = cookie_value(req[field::cookie], session_cookie); c && gate_) {
    who = gate_->session(*c, now_s);
    by_cookie = true;
  }
  if (!who) {
    if (const auto wait = failed_auth_.take(std::string(remote_address), now_s)) {
      api_error e(status::too_many_requests, "rate_limited", "too many failed authentications from this address");
      e.retry_after_s = *wait;
      throw e;
    }
    throw api_error(status::unauthorized, "unauthorized",
                    gate_ ? "log in (POST /api/v1/session) or send Authorization: Bearer TOKEN"
                          : "authentication is not available on this server");
  }
  if (!who->device_wearer_id.empty() && !device_ok)
    throw api_error(status::forbidden, "forbidden",
                    "a device token may only send its wearer's record (POST /api/v1/ingest)");
  const std::string key = !who->device_wearer_id.empty() ? "d" + who->device_wearer_id
                          : who->token_id                ? "t" + std::to_string(*who->token_id)
                                                         : "u" + std::to_string(who->user_id);
  if (const auto wait = per_token_.take(key, now_s)) {
    api_error e(status::too_many_requests, "rate_limited",
                "more than " + std::to_string(cfg_.requests_per_s_per_token) + " requests per second");
    e.retry_after_s = *wait;
    throw e;
  }
  if (by_cookie && state_changing(req.method())) {
    check_origin(req);
    if (!same_secret(req["X-CSRF-Token"], who->csrf_token) || who->csrf_token.empty())
      throw api_error(status::forbidden, "bad_csrf_token", "X-CSRF-Token must be the session's CSRF token");
  }
  return *who;
}

response request_handler::dispatch(const request& req, std::string_view remote_address, double now_s,
                                   const login_body* login) {
  const std::string_view target = req.target();
  if (target.size() > cfg_.max_target_bytes)
    throw api_error(status::uri_too_long, "uri_too_long",
                    "the request target is longer than " + std::to_string(cfg_.max_target_bytes) + " bytes");
  if (target.empty() || target.front() != '/') throw bad_parameter("target", "must start with /");
  const auto q = target.find('?');
  const auto path = target.substr(0, q);
  const auto query = q == std::string_view::npos ? std::string_view{} : target.substr(q + 1);
  if (path != "/api" && !path.starts_with("/api/")) return static_route(req, path);

  auto seg = split_path(path);  // "", "api", "v1", ...
  if (seg.size() < 4 || seg[2] != "v1" || seg.back().empty())
    throw api_error(status::not_found, "not_found", "no such API route (the API is under /api/v1/)");
  seg.erase(seg.begin(), seg.begin() + 3);
  if (seg[0] == "health") {
    if (req.method() != verb::get) {
      api_error e(status::method_not_allowed, "method_not_allowed", "only GET is allowed here");
      e.allow = "GET";
      throw e;
    }
    return json_ok(req, {{"status", "ok"}, {"version", version_}});
  }
  if (seg[0] == "session" && seg.size() == 1) return session_route(req, remote_address, now_s, login);
  if (seg[0] == "ingest" && seg.size() == 1 && ingest_) {
    if (req.method() != verb::post) {
      api_error e(status::method_not_allowed, "method_not_allowed", "only POST is allowed here");
      e.allow = "POST";
      throw e;
    }
    const caller who = authenticate(req, remote_address, now_s, true);
    if (who.device_wearer_id.empty())
      throw api_error(status::forbidden, "forbidden", "only a home's device token may send a record");
    return ingest_->handle(req, who, remote_address, now_s);
  }
  const caller who = authenticate(req, remote_address, now_s);
  if (seg[0] == "wearers") {
    if (seg.size() == 3 && seg[2] == "stream")
      throw api_error(status::upgrade_required, "websocket_expected", "the stream is a WebSocket: send an upgrade");
    return routes_->handle(req, seg, query, who, remote_address, now_s);
  }
  if (seg[0] == "users" || seg[0] == "tokens" || seg[0] == "audit") {
    if (who.role != caller_role::admin) throw api_error(status::forbidden, "forbidden", "only an admin may do this");
    auto* service = gate_->admin_service();
    if (!service) throw api_error(status::not_implemented, "not_implemented", "no user administration on this server");
    gate_->record_access(who, std::string("admin ") + std::string(to_string(req.method())) + " " + std::string(seg[0]),
                         "", remote_address, now_s);
    return admin_route(*service, req, seg, query, now_s);
  }
  throw api_error(status::not_found, "not_found", "no such API route");
}

response request_handler::session_route(const request& req, std::string_view remote_address, double now_s,
                                        const login_body* login) {
  const std::string secure = cfg_.tls_cert.empty() ? "" : "; Secure";
  if (req.method() == verb::post) {
    check_origin(req);
    if (!gate_) throw api_error(status::service_unavailable, "auth_unavailable", "authentication is not available");
    if (req[field::content_type].substr(0, 16) != "application/json")
      throw bad_parameter("Content-Type", "must be application/json");
    login_body parsed_here;
    if (!login) {
      parsed_here = parse_login_body(req.body());
      login = &parsed_here;
    }
    if (login->error) throw *login->error;
    const auto a = gate_->login(login->user, login->password, remote_address, now_s);
    if (a.result == login_answer::outcome::rate_limited) {
      api_error e(status::too_many_requests, "rate_limited", "too many failed logins; wait before trying again");
      e.retry_after_s = std::max(1.0, a.retry_after_s);
      throw e;
    }
    if (a.result != login_answer::outcome::ok)
      throw api_error(status::unauthorized, "bad_credentials", "unknown user or wrong password");
    auto res = json_ok(req, {{"user", a.who.user}, {"role", role_name(a.who.role)}, {"csrf_token", a.csrf_token}});
    res.set(field::set_cookie,
            std::string(session_cookie) + "=" + a.session_id + "; Path=/; HttpOnly; SameSite=Strict" + secure);
    return res;
  }
  if (req.method() == verb::get) {
    const caller who = authenticate(req, remote_address, now_s);
    return json_ok(req, {{"user", who.user},
                         {"role", role_name(who.role)},
                         {"csrf_token", who.csrf_token},
                         {"token", who.token_id.has_value()}});
  }
  if (req.method() == verb::delete_) {
    authenticate(req, remote_address, now_s);  // Origin and CSRF for a cookie
    if (const auto c = cookie_value(req[field::cookie], session_cookie)) gate_->logout(*c);
    auto res = json_ok(req, {{"logged_out", true}});
    res.set(field::set_cookie,
            std::string(session_cookie) + "=; Path=/; Max-Age=0; HttpOnly; SameSite=Strict" + secure);
    return res;
  }
  api_error e(status::method_not_allowed, "method_not_allowed", "the session takes GET, POST and DELETE");
  e.allow = "GET, POST, DELETE";
  throw e;
}

response request_handler::static_route(const request& req, std::string_view path) {
  if (req.method() != verb::get && req.method() != verb::head) {
    api_error e(status::method_not_allowed, "method_not_allowed", "files take GET and HEAD");
    e.allow = "GET, HEAD";
    throw e;
  }
  const auto f = files_.lookup(path);
  if (!f) throw api_error(status::not_found, "not_found", "no such file");
  const bool gz = !f->gzip_body.empty() && req[field::accept_encoding].find("gzip") != std::string_view::npos;
  response res;
  if (req[field::if_none_match] == f->etag) {
    res = make_response(req, status::not_modified, std::string(), f->content_type);
    res.content_length(boost::none);
  } else {
    // The cached file's text, shared (the response holds the file until it is written).
    res = make_response(req, status::ok, std::shared_ptr<const std::string>(f, gz ? &f->gzip_body : &f->body),
                        f->content_type);
    if (gz) res.set(field::content_encoding, "gzip");
  }
  res.set(field::etag, f->etag);
  res.set(field::cache_control, "no-cache");
  if (!f->gzip_body.empty()) res.set(field::vary, "Accept-Encoding");
  if (req.method() == verb::head) {
    const auto n = res.body().size();
    res.body().clear();
    res.content_length(n);
  }
  return res;
}

std::variant<response, stream_grant> request_handler::authorize_stream(const request& req,
                                                                       std::string_view remote_address) {
  const double now_s = now_s_();
  try {
    if (req[field::authorization].empty()) check_origin(req);  // a browser's cookie: cross-site WebSocket hijacking
    const caller who = authenticate(req, remote_address, now_s);
    const auto seg = split_path(req.target().substr(0, req.target().find('?')));
    // The live stream is the home's (its status board); the hub has none and answers 404.
    const auto* w = find_wearer(wearers_, seg[4]);
    if (!w || !store_->find(w->id, who))
      throw api_error(status::not_found, "not_found", "no wearer with id \"" + std::string(seg[4]) + "\"");
    gate_->record_access(who, "stream", w->id, remote_address, now_s);
    return stream_grant{who, w};
  } catch (const api_error& e) {
    auto res = make_error(req, e.status, e.error, e.detail);
    if (e.retry_after_s) res.set(field::retry_after, std::to_string(static_cast<long>(std::ceil(*e.retry_after_s))));
    return res;
  }
}

}  // namespace insoled::server::http
