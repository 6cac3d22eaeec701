#pragma once
// POST /api/v1/ingest: the seam through which the clinic hub (server/hub/ingest_handler.hpp)
// takes the homes' uplinks. request_handler authenticates the caller (a device token only: a
// clinician or admin gets 403) and hands the request over; without one (at home) the route is
// a 404.
//
// Threading: handle() from any I/O thread at once. Errors: api_error.

#include <string_view>

#include "server/http/access_gate.hpp"
#include "server/http/http_types.hpp"

namespace insoled::server::http {

class ingest_route {
 public:
  virtual ~ingest_route() = default;
  // `who.device_wearer_id` is the only wearer the caller may write.
  virtual response handle(const request& req, const caller& who, std::string_view remote_address, double now_s) = 0;
};

}  // namespace insoled::server::http
