#include "server/http/http_types.hpp"

#include <type_traits>

#include <nlohmann/json.hpp>

namespace insoled::server::http {

std::string json_text(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

namespace {

template <class Text>
response response_of(const request& req, beast_http::status status, Text body, std::string_view content_type) {
  response res{status, req.version()};
  res.set(beast_http::field::server, "insoled");
  res.set(beast_http::field::content_type, content_type);
  set_security_headers(res);
  res.keep_alive(req.keep_alive());
  if constexpr (std::is_same_v<Text, std::string>)
    res.body() = std::move(body);
  else
    res.body().share(std::move(body));
  res.prepare_payload();
  return res;
}

}  // namespace

response make_response(const request& req, beast_http::status status, std::string body, std::string_view content_type) {
  return response_of(req, status, std::move(body), content_type);
}

response make_response(const request& req, beast_http::status status, std::shared_ptr<const std::string> body,
                       std::string_view content_type) {
  return response_of(req, status, std::move(body), content_type);
}

response make_error(const request& req, beast_http::status status, std::string_view error, std::string_view detail) {
  auto res = make_response(req, status, json_text({{"error", error}, {"detail", detail}}), "application/json");
  res.set(beast_http::field::cache_control, "no-store");
  return res;
}

}  // namespace insoled::server::http
