#include "server/http/admin_routes.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "server/http/api_error.hpp"
#include "server/http/query_params.hpp"

namespace insoled::server::http {

namespace {

using beast_http::status;
using beast_http::verb;
using nlohmann::json;

[[noreturn]] void not_allowed(const char* allow) {
  api_error e(status::method_not_allowed, "method_not_allowed", std::string("allowed here: ") + allow);
  e.allow = allow;
  throw e;
}

json body_of(const request& req) {
  const auto j = json::parse(req.body(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw bad_parameter("body", "must be a JSON object");
  return j;
}

std::string string_field(const json& j, const char* name) {
  if (!j.contains(name) || !j[name].is_string()) throw bad_parameter(name, "must be a string");
  return j[name].get<std::string>();
}

response answer(const request& req, const json& body, status s = status::ok) {
  auto res = make_response(req, s, json_text(body), "application/json");
  res.set(beast_http::field::cache_control, "no-store");
  return res;
}

json optional_time(const std::optional<double>& t) { return t ? json(*t) : json(nullptr); }

[[noreturn]] void rethrow(const auth::auth_error& e) {
  using k = auth::auth_error::kind;
  switch (e.code()) {
    case k::not_found: throw api_error(status::not_found, "not_found", e.what());
    case k::already_exists:
    case k::last_admin: throw api_error(status::conflict, "conflict", e.what());
    default: throw api_error(status::bad_request, "bad_parameter", e.what());
  }
}

response users(auth::account_admin& s, const request& req, const std::vector<std::string_view>& seg, double now_s) {
  if (seg.size() == 1) {
    if (req.method() == verb::get) {
      json list = json::array();
      for (const auto& u : s.users())
        list.push_back(
            {{"id", u.id}, {"name", u.name}, {"role", auth::role_name(u.r)}, {"created_t_s", u.created_t_s}});
      return answer(req, {{"users", std::move(list)}});
    }
    if (req.method() == verb::post) {
      const auto j = body_of(req);
      const auto r = auth::parse_role(string_field(j, "role"));
      if (!r) throw bad_parameter("role", "must be clinician or admin");
      const auto u = s.add_user(string_field(j, "name"), *r, string_field(j, "password"), now_s);
      return answer(req, {{"id", u.id}, {"name", u.name}, {"role", auth::role_name(u.r)}}, status::created);
    }
    not_allowed("GET, POST");
  }
  if (seg.size() == 2) {
    if (req.method() != verb::delete_) not_allowed("DELETE");
    s.remove_user(seg[1]);
    return answer(req, {{"removed", seg[1]}});
  }
  if (seg.size() == 3 && seg[2] == "password") {
    if (req.method() != verb::post) not_allowed("POST");
    s.set_password(seg[1], string_field(body_of(req), "password"));
    return answer(req, {{"user", seg[1]}, {"password_set", true}});
  }
  throw api_error(status::not_found, "not_found", "no such API route");
}

response tokens(auth::account_admin& s, const request& req, const std::vector<std::string_view>& seg, double now_s) {
  if (seg.size() == 1) {
    if (req.method() == verb::get) {
      json list = json::array();
      for (const auto& t : s.tokens())
        list.push_back({{"id", t.id},
                        {"user", t.user},
                        {"created_t_s", t.created_t_s},
                        {"expires_t_s", optional_time(t.expires_t_s)},
                        {"revoked_t_s", optional_time(t.revoked_t_s)}});
      return answer(req, {{"tokens", std::move(list)}});
    }
    if (req.method() == verb::post) {
      const auto j = body_of(req);
      std::optional<int> days;
      if (j.contains("expires_days") && !j["expires_days"].is_null()) {
        if (!j["expires_days"].is_number_integer()) throw bad_parameter("expires_days", "must be an integer");
        days = j["expires_days"].get<int>();
      }
      const auto t = s.create_token(string_field(j, "user"), days, now_s);
      return answer(req, {{"id", t.id}, {"token", t.token}, {"expires_t_s", optional_time(t.expires_t_s)}},
                    status::created);
    }
    not_allowed("GET, POST");
  }
  if (seg.size() == 2) {
    if (req.method() != verb::delete_) not_allowed("DELETE");
    char* end = nullptr;
    const std::string id(seg[1]);
    const long long v = std::strtoll(id.c_str(), &end, 10);
    if (id.empty() || *end != '\0' || v <= 0) throw bad_parameter("id", "must be a token id (a positive integer)");
    s.revoke_token(v, now_s);
    return answer(req, {{"revoked", v}});
  }
  throw api_error(status::not_found, "not_found", "no such API route");
}

response audit(auth::account_admin& s, const request& req, std::string_view query, double now_s) {
  if (req.method() != verb::get) not_allowed("GET");
  const query_params q(query);
  q.allow_only({"from_t_s", "to_t_s", "limit"});
  auto number = [&](const char* name, double fallback) {
    const auto t = q.get(name);
    if (!t) return fallback;
    char* end = nullptr;
    const double v = std::strtod(t->c_str(), &end);
    if (t->empty() || *end != '\0' || !std::isfinite(v)) throw bad_parameter(name, "must be a number");
    return v;
  };
  const double to = number("to_t_s", now_s + 1), from = number("from_t_s", to - 7 * 86400);
  const double limit = number("limit", 1000);
  if (limit < 1 || limit > 10000 || limit != std::floor(limit))
    throw bad_parameter("limit", "must be an integer from 1 to 10000");
  json list = json::array();
  for (const auto& r : s.access_log(from, to, static_cast<int>(limit)))
    list.push_back({{"t_s", r.t_s},
                    {"count", r.count},
                    {"user_id", r.user_id},
                    {"user", r.user},
                    {"token_id", r.token_id ? json(*r.token_id) : json(nullptr)},
                    {"action", r.action},
                    {"wearer_id", r.wearer_id},
                    {"remote_addr", r.remote_addr}});
  return answer(req, {{"entries", std::move(list)}});
}

}  // namespace

response admin_route(auth::account_admin& service, const request& req, const std::vector<std::string_view>& seg,
                     std::string_view query, double now_s) {
  try {
    if (seg[0] == "users") return users(service, req, seg, now_s);
    if (seg[0] == "tokens") return tokens(service, req, seg, now_s);
    return audit(service, req, query, now_s);
  } catch (const auth::auth_error& e) {
    rethrow(e);
  }
}

}  // namespace insoled::server::http
