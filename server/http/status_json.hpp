#pragma once
// The body of GET /wearers/{id}/status from a status board's snapshot: at home the route
// answers it, and the uplink sends the same document to the hub once a second, which serves it
// back (with its age) from PostgreSQL.

#include <string>

#include <nlohmann/json.hpp>

#include "server/http/wearer_view.hpp"
#include "server/link/status_board.hpp"

namespace insoled::server::http {

nlohmann::json status_document(const wearer_view& w, const status_snapshot& s, const std::string& version,
                               double now_s);

}  // namespace insoled::server::http
