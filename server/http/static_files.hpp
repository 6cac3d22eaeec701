#pragma once
// The dashboard's files from one folder (http.web_root). Nothing outside it is ever served: the
// path is percent-decoded once and refused when it then holds '%', '\', NUL, a control
// character, or a "." or ".." segment; the resolved file (symlinks followed) must lie inside the
// folder's own resolved path. Files are cached in memory with their ETag and, for text types
// worth it, their gzip form; a changed size or mtime reloads them.
//
// Threading: lookup() from any thread.

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

namespace insoled::server::http {

struct static_file {
  std::string body;
  std::string gzip_body;  // empty when gzip does not pay
  std::string content_type;
  std::string etag;  // quoted
  std::filesystem::file_time_type mtime;
  std::uintmax_t size = 0;
};

// The Content-Type of a file name by its extension ("application/octet-stream" when unknown).
std::string_view mime_type(std::string_view file_name);

// The path below the root a URL path names ("/" is "index.html"), or nothing when it is refused.
// Pure: no file system access.
std::optional<std::string> safe_relative_path(std::string_view url_path);

class static_files {
 public:
  explicit static_files(std::filesystem::path root);

  // The file for `url_path` (without the query), or nothing (refused or missing: 404).
  std::shared_ptr<const static_file> lookup(std::string_view url_path);

 private:
  std::filesystem::path root_;
  std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const static_file>> cache_;
};

}  // namespace insoled::server::http
