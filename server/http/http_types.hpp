#pragma once
// The message types of the server and the one way to build a response. Every response gets the
// security headers (CSP without inline script, frame-ancestors 'none', nosniff, no referrer).

#include <memory>
#include <string>
#include <string_view>

#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <nlohmann/json_fwd.hpp>

#include "server/http/text_body.hpp"

namespace insoled::server::http {

namespace beast_http = boost::beast::http;
using request = beast_http::request<beast_http::string_body>;
using response = beast_http::response<text_body>;  // own or shared text (text_body.hpp)

// Compact JSON text; invalid UTF-8 (from a peer) is replaced, never thrown about.
std::string json_text(const nlohmann::json& j);

// A response to `req` (its version and keep-alive) with the security headers set.
response make_response(const request& req, beast_http::status status, std::string body, std::string_view content_type);
// The same with a text shared with a cache (not null), not copied: the response holds it.
response make_response(const request& req, beast_http::status status, std::shared_ptr<const std::string> body,
                       std::string_view content_type);

// {"error": error, "detail": detail}, with Cache-Control: no-store.
response make_error(const request& req, beast_http::status status, std::string_view error, std::string_view detail);

// The security headers, for responses built otherwise (the WebSocket handshake's).
template <class Fields>
void set_security_headers(Fields& f) {
  f.set("Content-Security-Policy",
        "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
        "object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'");
  f.set("X-Content-Type-Options", "nosniff");
  f.set("Referrer-Policy", "no-referrer");
  f.set("X-Frame-Options", "DENY");
  f.set("Cross-Origin-Opener-Policy", "same-origin");
}

}  // namespace insoled::server::http
