#include "server/http/static_files.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <zlib.h>

#include "server/http/query_params.hpp"

namespace insoled::server::http {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_file_bytes = 32u << 20;  // nothing of the dashboard is near this

bool compressible(std::string_view type) {
  return type.starts_with("text/") || type.starts_with("application/javascript") ||
         type.starts_with("application/json") || type.starts_with("image/svg+xml");
}

// gzip (RFC 1952) of `in` at the best level; empty on failure.
std::string gzip(const std::string& in) {
  z_stream z{};
  if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK) return {};
  std::string out(deflateBound(&z, static_cast<uLong>(in.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return rc == Z_STREAM_END ? out : std::string();
}

bool inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q)
    if (q == p.end() || *r != *q) return false;
  return true;
}

}  // namespace

std::string_view mime_type(std::string_view name) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 16> types = {{
      {".html", "text/html; charset=utf-8"},
      {".js", "application/javascript; charset=utf-8"},
      {".mjs", "application/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".map", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".ico", "image/x-icon"},
      {".webp", "image/webp"},
      {".woff2", "font/woff2"},
      {".woff", "font/woff"},
      {".txt", "text/plain; charset=utf-8"},
      {".csv", "text/csv; charset=utf-8"},
      {".webmanifest", "application/manifest+json"},
  }};
  const auto dot = name.rfind('.');
  if (dot != std::string_view::npos)
    for (const auto& [ext, type] : types)
      if (name.substr(dot) == ext) return type;
  return "application/octet-stream";
}

std::optional<std::string> safe_relative_path(std::string_view url_path) {
  if (url_path.empty() || url_path.front() != '/') return std::nullopt;
  const auto decoded = percent_decode(url_path);
  if (!decoded) return std::nullopt;
  std::string out;
  std::string_view rest(*decoded);
  rest.remove_prefix(1);
  while (true) {
    const auto slash = rest.find('/');
    const auto seg = rest.substr(0, slash);
    if (seg == "." || seg == "..") return std::nullopt;
    for (char c : seg)
      if (c == '%' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == ':') return std::nullopt;
    if (!seg.empty()) {
      if (seg.front() == '.') return std::nullopt;  // no hidden files (.git, .htpasswd)
      out += (out.empty() ? "" : "/") + std::string(seg);
    }
    if (slash == std::string_view::npos) break;
    rest.remove_prefix(slash + 1);
  }
  if (out.empty() || decoded->back() == '/') out += (out.empty() ? "" : "/") + std::string("index.html");
  return out;
}

static_files::static_files(fs::path root) : root_(std::move(root)) {}

std::shared_ptr<const static_file> static_files::lookup(std::string_view url_path) {
  const auto rel = safe_relative_path(url_path);
  if (!rel) return nullptr;
  std::error_code ec;
  const auto root = fs::canonical(root_, ec);
  if (ec) return nullptr;
  const auto path = fs::canonical(root / *rel, ec);
  if (ec || !inside(root, path) || !fs::is_regular_file(path, ec)) return nullptr;
  const auto size = fs::file_size(path, ec);
  if (ec || size > max_file_bytes) return nullptr;
  const auto mtime = fs::last_write_time(path, ec);
  if (ec) return nullptr;
  {
    std::lock_guard lock(mutex_);
    const auto it = cache_.find(path.string());
    if (it != cache_.end() && it->second->size == size && it->second->mtime == mtime) return it->second;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return nullptr;
  std::ostringstream text;
  text << in.rdbuf();
  auto f = std::make_shared<static_file>();
  f->body = text.str();
  f->content_type = mime_type(path.filename().string());
  f->size = size;
  f->mtime = mtime;
  char etag[64];
  std::snprintf(etag, sizeof etag, "\"%jx-%llx\"", static_cast<std::uintmax_t>(f->body.size()),
                static_cast<unsigned long long>(mtime.time_since_epoch().count()));
  f->etag = etag;
  if (f->body.size() >= 1024 && compressible(f->content_type)) {
    auto z = gzip(f->body);
    if (!z.empty() && z.size() < f->body.size() * 9 / 10) f->gzip_body = std::move(z);
  }
  std::lock_guard lock(mutex_);
  if (cache_.size() > 1000) cache_.clear();
  cache_[path.string()] = f;
  return f;
}

}  // namespace insoled::server::http
