// The clinic hub's scale (issue 15, BENCHMARKS.md "Clinic hub"): a private PostgreSQL (as the
// tests start it), the hub's real HTTP server, gate, store and ingest in this process, and
// simulated homes posting a day each through POST /api/v1/ingest over keep-alive connections
// from client threads, as their uplinks would (one batch per home: ~185 episodes, a few gaps, 14
// days of summaries). Then the wearers view (GET /wearers sorted by the week against the
// baseline) and one wearer's 90 days of summaries, timed from the client.
//
//   bench_hub [--homes 10000] [--clients 4] [--episodes 185]
//
// Prints the ingest's wall time, rows per second, and the views' median and p90 of 20 requests.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

#include "db/postgres/hub_schema.hpp"
#include "db/postgres/pg_pool.hpp"
#include "server/base/host_clock.hpp"
#include "server/http/http_server.hpp"
#include "server/hub/hub_admin.hpp"
#include "server/hub/ingest_handler.hpp"
#include "server/hub/pg_gate.hpp"
#include "server/hub/pg_wearer_store.hpp"
#include "server/records/activity_json.hpp"
#include "tests/support/postgres_server.hpp"

namespace {

using namespace insoled;
using nlohmann::json;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
using clock_type = std::chrono::steady_clock;

struct client {
  boost::asio::io_context io;
  beast::tcp_stream stream{io};
  beast::flat_buffer buffer;
  explicit client(std::uint16_t port) {
    stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), port));
  }
  bhttp::response<bhttp::string_body> send(bhttp::verb v, const std::string& target, const std::string& token,
                                           std::string body = {}) {
    bhttp::request<bhttp::string_body> req(v, target, 11);
    req.set(bhttp::field::host, "127.0.0.1");
    req.set(bhttp::field::authorization, "Bearer " + token);
    if (!body.empty()) req.set(bhttp::field::content_type, "application/json");
    req.body() = std::move(body);
    req.prepare_payload();
    bhttp::write(stream, req);
    bhttp::response_parser<bhttp::string_body> p;
    p.body_limit(64 * 1024 * 1024);
    bhttp::read(stream, buffer, p);
    return p.release();
  }
};

std::string home_day(int home, int episodes, double day0, const std::string& today) {
  json items = json::array();
  std::int64_t id = 0;
  double t = day0 + 7 * 3600;
  for (int i = 0; i < episodes; ++i) {
    core::episode e;
    e.st = i % 3 == 0 ? core::state::walking : i % 3 == 1 ? core::state::standing : core::state::off_feet;
    e.start_t_s = t;
    e.end_t_s = t + 60 + (home * 7 + i * 13) % 300;
    e.steps = e.st == core::state::walking ? 80 : 0;
    e.classifier = "ann";
    e.mean_confidence = 0.8;
    t = e.end_t_s;
    items.push_back({{"id", ++id}, {"episode", server::records::episode_json(e)}});
    if (i % 60 == 59) items.push_back({{"id", ++id}, {"gap", server::records::gap_json({t, t + 5})}}), t += 5;
  }
  const auto d0 = core::parse_civil_date(today).value();
  for (int d = 0; d < 14; ++d) {
    core::daily_summary s;
    s.date = core::to_string(core::civil_from_days(core::days_from_civil(d0) - d));
    s.tz = "UTC";
    s.coverage_s = 50000;
    s.valid = true;
    s.walking_s = 2000 + (home * 37 + d * 101) % 3000;
    s.standing_s = 10000;
    s.off_feet_s = s.coverage_s - s.walking_s - s.standing_s;
    s.steps = static_cast<long>(s.walking_s * 1.8);
    s.walking_min_by_hour[10] = s.walking_s / 60;
    items.push_back({{"id", ++id}, {"summary", server::records::day_json(s)}});
  }
  return json{{"sent_t_s", day0 + 86400}, {"items", items}}.dump();
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  int homes = 10000, clients = 4, episodes = 185;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (k == "--homes")
      homes = v;
    else if (k == "--clients")
      clients = v;
    else if (k == "--episodes")
      episodes = v;
  }
  test::postgres_server pg;
  pg.create_database("bench");
  const auto url = pg.url("bench");
  const double now = server::host_now_s();
  const double day0 = std::floor(now / 86400) * 86400 - 86400;
  const auto today = core::to_string(core::time_zone::utc().local_date(now));
  std::vector<std::string> tokens;
  std::string admin_token;
  {
    db::pg::connection c(url);
    db::pg::migrate_hub(c);
    c.exec("BEGIN");
    for (int h = 0; h < homes; ++h) {
      const std::string id = "h" + std::to_string(h);
      db::pg::put_wearer(c, {id, "Home " + std::to_string(h), "patient", "UTC", 1.7, "", now});
      tokens.push_back(server::hub::create_device_token(c, id, now));
    }
    c.exec("COMMIT");
    server::hub::add_user_checked(c, "boss", "admin", "boss-password", now, true);
    admin_token = server::hub::create_api_token(c, "boss", std::nullopt, now).token;
  }
  config::http_config cfg;
  cfg.port = 0;
  cfg.threads = 2;
  cfg.max_body_bytes = 8 * 1024 * 1024;
  cfg.requests_per_s_per_token = 1e6;
  cfg.max_connections_per_address = 10000;
  db::pg::pool pool(url, static_cast<std::size_t>(clients) + 2);
  server::hub::pg_gate gate(pool, cfg.auth);
  server::hub::pg_wearer_store store(pool);
  server::hub::ingest_handler ingest(pool, 100000);
  server::http::http_server hub(cfg, {}, &gate, "bench", 0.01, {&store, &ingest});
  hub.start();

  // The bodies are made before the clock starts (the homes make them, not the hub).
  std::vector<std::string> bodies(static_cast<std::size_t>(homes));
  for (int h = 0; h < homes; ++h) bodies[static_cast<std::size_t>(h)] = home_day(h, episodes, day0, today);
  std::size_t rows = 0;
  for (const auto& b : bodies) rows += static_cast<std::size_t>(json::parse(b)["items"].size());

  std::atomic<int> next{0}, failures{0};
  const auto t0 = clock_type::now();
  std::vector<std::thread> threads;
  for (int k = 0; k < clients; ++k)
    threads.emplace_back([&] {
      client cl(hub.port());
      for (int h; (h = next++) < homes;) {
        const auto r = cl.send(bhttp::verb::post, "/api/v1/ingest", tokens[static_cast<std::size_t>(h)],
                               bodies[static_cast<std::size_t>(h)]);
        if (r.result_int() != 200) ++failures;
      }
    });
  for (auto& t : threads) t.join();
  const double ingest_s = std::chrono::duration<double>(clock_type::now() - t0).count();
  std::printf("ingest: %d homes, %zu rows in %.1f s: %.0f rows/s, %.2f ms per home; %d failed\n", homes, rows, ingest_s,
              static_cast<double>(rows) / ingest_s, 1000 * ingest_s / homes, failures.load());

  // The homes' once-a-second status (and episode in progress) alone, for 10 s: what the live
  // state of many homes costs.
  {
    const std::string status_body =
        json{{"sent_t_s", now},
             {"in_progress", server::records::episode_json([&] {
                core::episode e;
                e.start_t_s = now - 20;
                e.end_t_s = now - 1;
                e.classifier = "ann";
                return e;
              }())},
             {"status", {{"link", {{"state", "up"}}}, {"current", {{"state", "standing"}, {"t_s", now - 1}}}}}}
            .dump();
    std::atomic<long> posts{0};
    std::atomic<bool> stop{false};
    std::vector<std::thread> senders;
    const auto s0 = clock_type::now();
    for (int k = 0; k < clients; ++k)
      senders.emplace_back([&, k] {
        client c2(hub.port());
        for (int h = k; !stop; h = (h + clients) % homes) {
          if (c2.send(bhttp::verb::post, "/api/v1/ingest", tokens[static_cast<std::size_t>(h)], status_body)
                  .result_int() != 200)
            ++failures;
          ++posts;
        }
      });
    std::this_thread::sleep_for(std::chrono::seconds(10));
    stop = true;
    for (auto& t : senders) t.join();
    const double st = std::chrono::duration<double>(clock_type::now() - s0).count();
    std::printf("status only: %ld posts in %.1f s: %.0f per second\n", posts.load(), st,
                static_cast<double>(posts) / st);
  }

  client cl(hub.port());
  auto time_view = [&](const std::string& target) {
    std::vector<double> ms;
    std::size_t bytes = 0;
    for (int i = 0; i < 21; ++i) {
      const auto a = clock_type::now();
      const auto r = cl.send(bhttp::verb::get, target, admin_token);
      if (i > 0) ms.push_back(std::chrono::duration<double, std::milli>(clock_type::now() - a).count());
      bytes = r.body().size();
      if (r.result_int() != 200) std::printf("  %s: %u %s\n", target.c_str(), r.result_int(), r.body().c_str());
    }
    std::printf("%s: median %.1f ms, p90 %.1f ms (%zu bytes)\n", target.c_str(), percentile(ms, 0.5),
                percentile(ms, 0.9), bytes);
  };
  time_view("/api/v1/wearers?sort=-week_vs_baseline&limit=100");
  // Page 51 by name: the cursor reached by following next_cursor from the first page.
  {
    std::string cursor;
    for (int page = 1; page < 51; ++page) {
      const auto r = cl.send(bhttp::verb::get, "/api/v1/wearers?sort=name&limit=100" + cursor, admin_token);
      const auto next_cursor = json::parse(r.body())["next_cursor"];
      if (!next_cursor.is_string()) break;
      cursor = "&cursor=" + next_cursor.get<std::string>();
    }
    time_view("/api/v1/wearers?sort=name&limit=100" + cursor);
  }
  time_view("/api/v1/wearers?sort=-week_vs_baseline&limit=1000");
  time_view("/api/v1/wearers?sort=-week_vs_baseline&limit=100&cursor=" + [&] {
    const auto r = cl.send(bhttp::verb::get, "/api/v1/wearers?sort=-week_vs_baseline&limit=100", admin_token);
    return json::parse(r.body())["next_cursor"].get<std::string>();
  }());
  // The shifted path: every wearer's newest summary a day before today (after midnight, before
  // any home has sent the new day's), so the figures come from the 14-day arrays, not the
  // precomputed ones. The overview rows are moved back a day for this: derived data only.
  {
    db::pg::connection c(url);
    c.exec("UPDATE wearer_overview SET last_date = last_date - 1");
  }
  std::printf("with every overview a day old:\n");
  time_view("/api/v1/wearers?sort=-week_vs_baseline&limit=100");
  const std::string one = "/api/v1/wearers/h" + std::to_string(homes / 2);
  time_view(one + "/summaries/daily?from=" +
            core::to_string(core::civil_from_days(core::days_from_civil(core::parse_civil_date(today).value()) - 89)));
  time_view(one + "/episodes?limit=1000&from=2000-01-01");
  {
    db::pg::connection c(url);
    const auto r = c.run("SELECT pg_size_pretty(pg_database_size('bench')), (SELECT count(*) FROM episodes)");
    std::printf("database: %s, %s episodes\n", std::string(r.text(0, 0)).c_str(), std::string(r.text(0, 1)).c_str());
  }
  hub.stop();
  return failures.load() == 0 ? 0 : 1;
}
