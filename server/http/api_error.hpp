#pragma once
// What a request handler throws to answer with an error: the status and the JSON body
// {"error": <error>, "detail": <detail>} (docs/api.md, "Errors"). Caught by request_handler only.

#include <optional>
#include <stdexcept>
#include <string>

#include <boost/beast/http/status.hpp>

namespace insoled::server::http {

struct api_error : std::runtime_error {
  api_error(boost::beast::http::status s, std::string error_code, std::string detail_text)
      : std::runtime_error(detail_text), status(s), error(std::move(error_code)), detail(std::move(detail_text)) {}

  boost::beast::http::status status;
  std::string error;                    // a short stable code: "bad_parameter", "not_found", ...
  std::string detail;                   // one sentence for a person, naming the parameter at fault
  std::optional<double> retry_after_s;  // 429 and 503: the Retry-After header
  std::string allow;                    // 405: the Allow header
};

// 400 naming the parameter: "<name>: <why>".
inline api_error bad_parameter(const std::string& name, const std::string& why) {
  return {boost::beast::http::status::bad_request, "bad_parameter", name + ": " + why};
}

}  // namespace insoled::server::http
