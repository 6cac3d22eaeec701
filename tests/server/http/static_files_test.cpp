// The dashboard's files: MIME, ETag, gzip, and never anything outside web/.
#include "server/http/static_files.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_support.hpp"

using namespace insoled;
using bverb = boost::beast::http::verb;

namespace {

struct site {
  test::temp_dir dir;
  test::http_fixture* server = nullptr;
};

// A web root with files, a secret beside it, and symlinks out of it.
std::unique_ptr<test::http_fixture> serve_site(test::temp_dir& dir) {
  std::filesystem::create_directories(dir.path() / "web" / "js");
  dir.write("web/index.html", "<!doctype html><title>t</title>");
  dir.write("web/js/app.js", "console.log('x');\n" + std::string(4000, ' ') + "// padding\n");
  dir.write("web/style.css", "body{}");
  dir.write("secret.txt", "SECRET");
  dir.write("web/.hidden", "HIDDEN");
  std::filesystem::create_symlink(dir.path() / "secret.txt", dir.path() / "web" / "link.txt");
  std::filesystem::create_directory_symlink(dir.path(), dir.path() / "web" / "up");
  auto cfg = test::http_fixture::default_config();
  cfg.web_root = (dir.path() / "web").string();
  return std::make_unique<test::http_fixture>(cfg, 0, false);
}

}  // namespace

TEST(static_files, serves_index_and_files_with_mime_etag_and_caching) {
  test::temp_dir dir;
  auto server = serve_site(dir);
  auto r = test::get(server->port(), "/", "");
  ASSERT_EQ(r.status, 200u);
  EXPECT_EQ(r.body, "<!doctype html><title>t</title>");
  EXPECT_EQ(r.header("content-type"), "text/html; charset=utf-8");
  EXPECT_EQ(r.header("cache-control"), "no-cache");
  const auto etag = r.header("etag");
  ASSERT_FALSE(etag.empty());
  r = test::fetch(server->port(), bverb::get, "/index.html", {{"If-None-Match", etag}});
  EXPECT_EQ(r.status, 304u);
  EXPECT_TRUE(r.body.empty());
  EXPECT_EQ(test::get(server->port(), "/style.css", "").header("content-type"), "text/css; charset=utf-8");
  EXPECT_EQ(test::get(server->port(), "/js/app.js", "").header("content-type"),
            "application/javascript; charset=utf-8");
  r = test::fetch(server->port(), bverb::head, "/js/app.js", {});
  EXPECT_EQ(r.status, 200u);
  EXPECT_TRUE(r.body.empty());
}

TEST(static_files, gzips_text_when_it_pays_and_the_client_takes_it) {
  test::temp_dir dir;
  auto server = serve_site(dir);
  const auto plain = test::get(server->port(), "/js/app.js", "");
  const auto gz = test::fetch(server->port(), bverb::get, "/js/app.js", {{"Accept-Encoding", "gzip, br"}});
  ASSERT_EQ(gz.status, 200u);
  EXPECT_EQ(gz.header("content-encoding"), "gzip");
  EXPECT_EQ(gz.header("vary"), "Accept-Encoding");
  EXPECT_LT(gz.body.size(), plain.body.size() / 4);
  EXPECT_EQ(static_cast<unsigned char>(gz.body[0]), 0x1f);
  EXPECT_EQ(plain.header("content-encoding"), "");
  const auto small = test::fetch(server->port(), bverb::get, "/style.css", {{"Accept-Encoding", "gzip"}});
  EXPECT_EQ(small.header("content-encoding"), "");  // too small to pay
}

TEST(static_files, never_serves_anything_outside_the_root) {
  test::temp_dir dir;
  auto server = serve_site(dir);
  const char* attempts[] = {
      "/../secret.txt",
      "/js/../../secret.txt",
      "/%2e%2e/secret.txt",
      "/%2E%2E/secret.txt",
      "/%252e%252e/secret.txt",
      "/..%2fsecret.txt",
      "/..%5csecret.txt",
      "/..\\secret.txt",
      "/js%2f..%2f..%2fsecret.txt",
      "/index.html%00.png",
      "/link.txt",
      "/up/secret.txt",
      "/.hidden",
      "/./index.html",
      "/%2e/index.html",
      "//etc/passwd",
      "/js/%2e%2e/%2e%2e/secret.txt",
      "/nothing.html",
  };
  for (const char* target : attempts) {
    const auto r = test::raw_exchange(
        server->port(), std::string("GET ") + target + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(r.find("SECRET"), std::string::npos) << target;
    EXPECT_EQ(r.find("HIDDEN"), std::string::npos) << target;
    EXPECT_TRUE(r.starts_with("HTTP/1.1 404") || r.starts_with("HTTP/1.1 400")) << target << ": " << r.substr(0, 40);
  }
}

TEST(static_files, safe_relative_path_table) {
  using server::http::safe_relative_path;
  EXPECT_EQ(safe_relative_path("/"), "index.html");
  EXPECT_EQ(safe_relative_path("/js/"), "js/index.html");
  EXPECT_EQ(safe_relative_path("/js/app.js"), "js/app.js");
  EXPECT_EQ(safe_relative_path("/a%20b.txt"), "a b.txt");
  for (const char* bad : {"", "x", "/..", "/a/../b", "/%2e%2e/x", "/%252e%252e/x", "/a\\b", "/a%00b", "/.git/config",
                          "/a%5c..%5cb", "/C:/x", "/%"})
    EXPECT_FALSE(safe_relative_path(bad)) << bad;
}

TEST(static_files, only_get_and_head) {
  test::temp_dir dir;
  auto server = serve_site(dir);
  const auto r = test::fetch(server->port(), bverb::post, "/index.html", {}, "x");
  EXPECT_EQ(r.status, 405u);
  EXPECT_EQ(r.header("allow"), "GET, HEAD");
}
