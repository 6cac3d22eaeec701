#include "server/http/auth_gate.hpp"

namespace insoled::server::http {

namespace {

caller caller_of(const auth::principal& p) {
  return {p.user_id,  p.user,       p.r == auth::role::admin ? caller_role::admin : caller_role::clinician,
          p.token_id, p.csrf_token, {}};
}

auth::principal principal_of(const caller& c) {
  return {c.user_id, c.user, c.role == caller_role::admin ? auth::role::admin : auth::role::clinician, c.token_id,
          c.csrf_token};
}

}  // namespace

login_answer auth_gate::login(std::string_view user, std::string_view password, std::string_view remote_address,
                              double now_s) {
  const auto r = service_.login(user, password, remote_address, now_s);
  login_answer a;
  switch (r.result) {
    case auth::login_result::outcome::ok: a.result = login_answer::outcome::ok; break;
    case auth::login_result::outcome::bad_credentials: a.result = login_answer::outcome::bad_credentials; break;
    case auth::login_result::outcome::rate_limited: a.result = login_answer::outcome::rate_limited; break;
  }
  a.session_id = r.session_id;
  a.csrf_token = r.csrf_token;
  a.retry_after_s = static_cast<double>(r.retry_after_s);
  if (r.who) a.who = caller_of(*r.who);
  return a;
}

std::optional<double> auth_gate::login_locked_for_s(std::string_view user, std::string_view remote_address,
                                                    double now_s) {
  return static_cast<double>(service_.login_blocked_for_s(user, remote_address, now_s));
}

std::optional<caller> auth_gate::session(std::string_view session_id, double now_s) {
  const auto p = service_.session(session_id, now_s);
  if (!p) return std::nullopt;
  return caller_of(*p);
}

void auth_gate::logout(std::string_view session_id) { service_.logout(session_id); }

std::optional<caller> auth_gate::bearer(std::string_view token, double now_s) {
  const auto p = service_.bearer(token, now_s);
  if (!p) return std::nullopt;
  return caller_of(*p);
}

void auth_gate::record_access(const caller& who, std::string_view action, std::string_view wearer_id,
                              std::string_view remote_address, double now_s) {
  service_.record_access(principal_of(who), action, wearer_id, remote_address, now_s);
}

}  // namespace insoled::server::http
