// HTTPS and WSS with a certificate the test makes itself (tests/support/test_certificate.hpp: a
// P-256 key, subjectAltName IP:127.0.0.1), verified by the client against that certificate; the same
// sessions and handler as plain HTTP. Also the configuration errors: missing, unreadable, not
// PEM, a key of another certificate, plain HTTP on a non-loopback address.
#include <sys/socket.h>
#include <sys/time.h>

#include <boost/asio/ssl.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/base/host_clock.hpp"
#include "server/http/tls_context.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/support/process.hpp"
#include "tests/support/test_certificate.hpp"

using namespace insoled;
namespace asio = boost::asio;
namespace ssl = boost::asio::ssl;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
namespace websocket = boost::beast::websocket;
using nlohmann::json;
using test::test_certificate;

namespace {

config::http_config tls_config(const test_certificate& c) {
  auto cfg = test::http_fixture::default_config();
  cfg.tls_cert = c.cert;
  cfg.tls_key = c.key;
  return cfg;
}

// A client that trusts only the test's certificate and checks it names 127.0.0.1.
struct tls_client {
  ssl::context ctx{ssl::context::tls_client};
  explicit tls_client(const test_certificate& c) {
    ctx.load_verify_file(c.cert);
    ctx.set_verify_mode(ssl::verify_peer);
  }
  template <class S>
  void connect(S& s, std::uint16_t port) {
    auto& tcp = beast::get_lowest_layer(s);
    tcp.socket().open(asio::ip::tcp::v4());
    const timeval limit{10, 0};  // blocking reads give up after 10 s
    ::setsockopt(tcp.socket().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
    tcp.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  }
  test::http_reply fetch(std::uint16_t port, bhttp::verb method, const std::string& target,
                         const std::map<std::string, std::string>& headers = {}, const std::string& body = {}) {
    asio::io_context io;
    beast::ssl_stream<beast::tcp_stream> s(io, ctx);
    connect(s, port);
    s.set_verify_callback(ssl::host_name_verification("127.0.0.1"));
    s.handshake(ssl::stream_base::client);
    bhttp::request<bhttp::string_body> req{method, target, 11};
    req.set(bhttp::field::host, "127.0.0.1:" + std::to_string(port));
    for (const auto& [k, v] : headers) req.set(k, v);
    req.body() = body;
    req.prepare_payload();
    bhttp::write(s, req);
    beast::flat_buffer buffer;
    bhttp::response<bhttp::string_body> res;
    bhttp::read(s, buffer, res);
    test::http_reply r;
    r.status = res.result_int();
    r.body = res.body();
    for (const auto& f : res) {
      std::string name(f.name_string());
      for (auto& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      r.headers[name] = std::string(f.value());
    }
    beast::error_code ec;
    s.shutdown(ec);  // the server's close_notify, or its end: either is fine here
    return r;
  }
};

}  // namespace

TEST(tls, https_answers_with_the_same_handler_and_a_secure_cookie) {
  test_certificate c;
  test::http_fixture server(tls_config(c), 0, false);
  ASSERT_TRUE(server.server().tls());
  tls_client client(c);
  auto r = client.fetch(server.port(), bhttp::verb::get, "/api/v1/health");
  ASSERT_EQ(r.status, 200u) << r.body;
  EXPECT_EQ(json::parse(r.body)["status"], "ok");
  r = client.fetch(server.port(), bhttp::verb::get, "/api/v1/wearers",
                   {{"Authorization", "Bearer " + test::clinician_token}});
  EXPECT_EQ(r.status, 200u);
  EXPECT_EQ(client.fetch(server.port(), bhttp::verb::get, "/api/v1/wearers").status, 401u);
  // A login through the worker, over TLS: the cookie is Secure, the Origin https.
  const std::string origin = "https://127.0.0.1:" + std::to_string(server.port());
  r = client.fetch(server.port(), bhttp::verb::post, "/api/v1/session",
                   {{"Origin", origin}, {"Content-Type", "application/json"}},
                   R"({"user":"ann","password":"ann-password"})");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto cookie = r.header("set-cookie");
  EXPECT_NE(cookie.find("; HttpOnly; SameSite=Strict; Secure"), std::string::npos) << cookie;
  r = client.fetch(
      server.port(), bhttp::verb::post, "/api/v1/session",
      {{"Origin", "http://127.0.0.1:" + std::to_string(server.port())}, {"Content-Type", "application/json"}},
      R"({"user":"ann","password":"ann-password"})");
  EXPECT_EQ(r.status, 403u);  // an http:// origin is not this server
}

TEST(tls, wss_streams_the_samples) {
  test_certificate c;
  test::http_fixture server(tls_config(c), 0, false);
  const double t0 = std::floor(server::host_now_s());
  for (int i = 0; i < 20; ++i) {
    core::pipeline_sample s;
    s.sample.t_s = t0 + i * 0.01 + 0.001;
    s.sample.st = core::state::walking;
    server.status().publish(s);
  }
  tls_client client(c);
  asio::io_context io;
  websocket::stream<beast::ssl_stream<beast::tcp_stream>> ws(io, client.ctx);
  client.connect(ws, server.port());
  ws.next_layer().set_verify_callback(ssl::host_name_verification("127.0.0.1"));
  ws.next_layer().handshake(ssl::stream_base::client);
  ws.set_option(websocket::stream_base::decorator(
      [](websocket::request_type& req) { req.set(bhttp::field::authorization, "Bearer " + test::clinician_token); }));
  ws.handshake("127.0.0.1:" + std::to_string(server.port()), "/api/v1/wearers/" + test::wearer_id + "/stream");
  beast::flat_buffer b;
  ws.read(b);
  const auto m = json::parse(beast::buffers_to_string(b.data()));
  ASSERT_EQ(m["type"], "history");
  ASSERT_FALSE(m["samples"].empty());
  EXPECT_EQ(m["samples"][0]["type"], "sample");
  EXPECT_EQ(m["samples"][0]["state"], "walking");
  ws.close(websocket::close_code::normal);
}

TEST(tls, plain_http_on_the_tls_port_gets_no_answer) {
  test_certificate c;
  test::http_fixture server(tls_config(c), 0, false);
  const auto out = test::raw_exchange(server.port(), "GET /api/v1/health HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(out.find("200 OK"), std::string::npos) << out;
}

TEST(tls, configuration_errors_are_one_clear_line) {
  test_certificate c;
  auto error_of = [&](const std::string& cert, const std::string& key) -> std::string {
    try {
      server::http::make_server_tls_context(cert, key);
    } catch (const server::http::tls_error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of(c.cert, c.key), "no error");
  auto e = error_of(c.dir.file("missing.pem"), c.key);
  EXPECT_NE(e.find("http.tls.cert " + c.dir.file("missing.pem") + ": cannot read: No such file"), std::string::npos)
      << e;
  e = error_of(c.cert, c.dir.file("missing.pem"));
  EXPECT_NE(e.find("http.tls.key"), std::string::npos) << e;
  e = error_of(c.dir.write("garbage.pem", "not a certificate\n"), c.key);
  EXPECT_NE(e.find("not a PEM certificate"), std::string::npos) << e;
  e = error_of(c.cert,
               c.dir.write("garbage-key.pem", "-----BEGIN PRIVATE KEY-----\nAAAA\n-----END PRIVATE KEY-----\n"));
  EXPECT_NE(e.find("not a PEM private key"), std::string::npos) << e;
  e = error_of(c.cert, c.other_key);
  EXPECT_NE(e.find("does not belong to the certificate"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  // The server says the same when it starts.
  auto cfg = tls_config(c);
  cfg.tls_key = c.other_key;
  EXPECT_THROW(test::http_fixture server(cfg, 0, false), server::http::tls_error);
}

TEST(tls, plain_http_binds_only_loopback_unless_allowed) {
  auto cfg = test::http_fixture::default_config();
  cfg.bind = "0.0.0.0";
  try {
    test::http_fixture server(cfg, 0, false);
    FAIL() << "bound 0.0.0.0 without TLS";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("http.allow_plain_remote=true"), std::string::npos) << e.what();
  }
}
