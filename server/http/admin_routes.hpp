#pragma once
// The admin routes of REST API v1 (docs/api.md): /users, /users/{name}, /users/{name}/password,
// /tokens, /tokens/{id}, /audit, over server/auth's account_admin (the home's SQLite or the
// hub's PostgreSQL). The caller is an admin (checked
// by request_handler, with Origin and CSRF for a session's state-changing requests).
//
// Threading: any I/O thread. Adding a user or setting a password blocks for one Argon2id hash.
// Errors: api_error (400, 404, 405 with Allow, 409).

#include <string_view>
#include <vector>

#include "server/auth/account_admin.hpp"
#include "server/http/http_types.hpp"

namespace insoled::server::http {

// `segments`: the path after /api/v1/ ("users", ...). Lifetime: `service` outlives the call.
response admin_route(auth::account_admin& service, const request& req, const std::vector<std::string_view>& segments,
                     std::string_view query, double now_s);

}  // namespace insoled::server::http
