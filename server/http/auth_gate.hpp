#pragma once
// The access_gate of the daemon: server/auth's auth_service (users, Argon2id passwords, sessions,
// API tokens, the failed-login limiter, the access log in the SQLite file).
//
// Threading: as auth_service, every method from any thread. login() blocks its caller for one
// Argon2id check (about 0.2 s): the session runs it on the slow_worker, not on an I/O thread. Lifetime: `service` must
// outlive the gate.

#include "server/auth/auth_service.hpp"
#include "server/http/access_gate.hpp"

namespace insoled::server::http {

class auth_gate final : public access_gate {
 public:
  explicit auth_gate(auth::auth_service& service) : service_(service) {}

  login_answer login(std::string_view user, std::string_view password, std::string_view remote_address,
                     double now_s) override;
  std::optional<double> login_locked_for_s(std::string_view user, std::string_view remote_address,
                                           double now_s) override;
  std::optional<caller> session(std::string_view session_id, double now_s) override;
  void logout(std::string_view session_id) override;
  std::optional<caller> bearer(std::string_view token, double now_s) override;
  void record_access(const caller& who, std::string_view action, std::string_view wearer_id,
                     std::string_view remote_address, double now_s) override;

  auth::auth_service* admin_service() override { return &service_; }

 private:
  auth::auth_service& service_;
};

}  // namespace insoled::server::http
