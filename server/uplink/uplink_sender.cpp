#include "server/uplink/uplink_sender.hpp"

#include <algorithm>
#include <memory>
#include <pthread.h>
#include <stdexcept>

#include "config/config_loader.hpp"
#include "db/connection.hpp"
#include "db/outbox.hpp"
#include "db/schema.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"
#include "server/http/status_json.hpp"
#include "server/uplink/hub_client.hpp"
#include "server/uplink/uplink_batch.hpp"

namespace insoled::server::uplink {

namespace {

hub_url checked_url(const std::string& text) {
  const auto u = parse_hub_url(text);
  if (!u) throw std::runtime_error("uplink.url is not http[s]://host[:port][/path]: " + text);
  if (!u->tls && !config::is_loopback_host(u->host))
    log(log_level::warning, "uplink: ", text,
        " is plain http:// to another computer: the device token and the wearer's record cross the network "
        "unencrypted; use https://");
  return *u;
}

}  // namespace

uplink_sender::uplink_sender(const config::uplink_config& cfg, std::string database_path, const status_board* board,
                             http::wearer_view wearer, std::string version)
    : cfg_(cfg),
      client_(std::make_unique<hub_client>(checked_url(cfg.url), cfg.ca_file, cfg.timeout_s)),
      path_(std::move(database_path)),
      board_(board),
      wearer_(std::move(wearer)),
      version_(std::move(version)) {
  thread_ = std::thread([this] { run(); });
}

uplink_sender::~uplink_sender() { stop(); }

void uplink_sender::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void uplink_sender::finish() {
  {
    std::lock_guard lock(mutex_);
    finish_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

uplink_counters uplink_sender::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

bool uplink_sender::wait_for(double seconds) {
  std::unique_lock lock(mutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return stop_ || finish_; });
  return !stop_;
}

bool uplink_sender::send_once() {
  // One connection while the posts succeed (opening the file and reading its schema every second
  // was most of the sender's CPU); a new one after a failure, so a replaced or repaired file is
  // picked up.
  if (!conn_) conn_ = std::make_unique<db::connection>(path_, db::connection::open_mode::read_write_create, 2000);
  auto& conn = *conn_;
  const auto entries = db::read_outbox(conn, cfg_.max_batch_items);
  const auto open = db::stored_in_progress(conn);
  const double now_s = host_now_s();
  std::optional<nlohmann::json> status;
  if (board_) status = http::status_document(wearer_, board_->snapshot(now_s), version_, now_s);
  const auto batch = build_batch(entries, open, status ? &*status : nullptr, now_s, cfg_.max_batch_bytes);
  if (!batch.vanished.empty()) db::remove_outbox(conn, batch.vanished);
  const auto answer = client_->post_json("/api/v1/ingest", cfg_.token, batch.body);
  if (answer.status != 200)
    throw std::runtime_error("the hub answered " + std::to_string(answer.status) + ": " + answer.body.substr(0, 200));
  const auto a = read_answer(answer.body, batch.sent);
  auto done = a.stored;
  done.insert(done.end(), a.rejected.begin(), a.rejected.end());
  db::remove_outbox(conn, done);
  for (std::size_t i = 0; i < a.rejected.size() && i < 3; ++i)
    log(log_level::warning, "uplink: the hub refused outbox row ", a.rejected[i].first, ": ", a.reasons[i],
        " (dropped; it would never be stored)");
  const auto left = db::outbox_size(conn);
  std::lock_guard lock(mutex_);
  ++counters_.posts_ok;
  counters_.items_stored += a.stored.size();
  counters_.items_rejected += a.rejected.size();
  counters_.items_vanished += batch.vanished.size();
  counters_.outbox_rows = left;
  return batch.full || entries.size() == cfg_.max_batch_items;
}

void uplink_sender::run() {
  ::pthread_setname_np(::pthread_self(), "uplink");  // for top -H and bench_uplink
  double backoff_s = cfg_.retry_initial_s;
  for (;;) {
    bool finishing = false;  // as it was before this read of the outbox
    {
      std::lock_guard lock(mutex_);
      if (stop_) return;
      finishing = finish_;
    }
    bool more = false;
    std::string error;
    try {
      more = send_once();
    } catch (const std::exception& e) {
      error = e.what();
      conn_.reset();
    }
    bool was_failing = false;
    {
      std::lock_guard lock(mutex_);
      was_failing = counters_.failing;
      counters_.failing = !error.empty();
      if (!error.empty()) {
        ++counters_.posts_failed;
        counters_.last_error = error;
      }
    }
    if (error.empty()) {
      if (was_failing) log(log_level::info, "uplink: the hub at ", cfg_.url, " takes the record again");
      backoff_s = cfg_.retry_initial_s;
      if (!more && finishing) return;
      if (!more && !wait_for(cfg_.status_interval_s)) return;
      continue;
    }
    if (finishing) return;
    if (!was_failing)
      log(log_level::warning, "uplink: ", error, "; the outbox keeps the record, retrying (backoff up to ",
          cfg_.retry_max_s, " s)");
    else
      log(log_level::debug, "uplink: failed again, next try in ", backoff_s, " s: ", error);
    if (!wait_for(backoff_s)) return;
    backoff_s = std::min(backoff_s * 2, cfg_.retry_max_s);
  }
}

}  // namespace insoled::server::uplink
