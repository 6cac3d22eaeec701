#pragma once
// The home's uplink to the clinic hub (docs/hub.md): a thread of its own, off the real-time path
// (never the link's strand, never the storage thread), that reads the outbox of the SQLite file
// (db/outbox.hpp) through a connection of its own, posts batches to the hub's POST
// /api/v1/ingest with the episode in progress and the live status, and deletes from the outbox
// exactly what the hub answered stored (and what it rejected as malformed, counted). A failed
// POST (hub down, network cut, 5xx, 401) is retried with capped exponential backoff; the outbox
// keeps everything meanwhile, across restarts, so an outage of days loses nothing. While the hub
// answers, a batch goes at least every uplink.status_interval_s (the status), and at once again
// while the outbox holds more than a batch.
//
// Threading: the constructor starts the thread; counters() from any thread; stop() (and the
// destructor) from the owner, bounded by uplink.timeout_s (a POST in flight) plus a little.
// Lifetime: `board` (may be null) outlives the sender.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "config/daemon_config.hpp"
#include "db/connection.hpp"
#include "server/http/wearer_view.hpp"
#include "server/link/status_board.hpp"
#include "server/uplink/hub_client.hpp"

namespace insoled::server::uplink {

struct uplink_counters {
  std::uint64_t posts_ok = 0;
  std::uint64_t posts_failed = 0;
  std::uint64_t items_stored = 0;    // acknowledged by the hub, deleted from the outbox
  std::uint64_t items_rejected = 0;  // refused by the hub as malformed, deleted and counted
  std::uint64_t items_vanished = 0;  // queued but gone from the store before they were sent
  std::int64_t outbox_rows = -1;     // after the last read; -1 before the first
  bool failing = false;              // the last POST failed
  std::string last_error;
};

class uplink_sender {
 public:
  // `wearer`: the identity, zone and lag in the status document (status_json.hpp). Throws
  // std::runtime_error (one line) for a uplink.url that cannot be parsed, http::tls_error for a
  // uplink.ca_file that cannot be loaded. A plain http:// url to a host other than this computer
  // is taken with a warning (the record and the token travel unencrypted; a VPN may be the
  // clinic's choice).
  uplink_sender(const config::uplink_config& cfg, std::string database_path, const status_board* board,
                http::wearer_view wearer, std::string version);
  ~uplink_sender();
  uplink_sender(const uplink_sender&) = delete;
  uplink_sender& operator=(const uplink_sender&) = delete;

  void stop();
  // At the daemon's stop, after the storage's last write: sends what the outbox holds (until it is
  // empty or a POST fails, each bounded by uplink.timeout_s), then stops. What is left stays in
  // the outbox for the next start.
  void finish();
  uplink_counters counters() const;

 private:
  void run();
  // One read of the outbox and one POST; true when the outbox has more to send at once.
  bool send_once();
  bool wait_for(double seconds);  // false when stopped meanwhile

  config::uplink_config cfg_;
  std::unique_ptr<hub_client> client_;    // the sender thread's only
  std::unique_ptr<db::connection> conn_;  // the sender thread's only; reset after a failure
  std::string path_;
  const status_board* board_;
  http::wearer_view wearer_;
  std::string version_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool finish_ = false;
  uplink_counters counters_;
  std::thread thread_;
};

}  // namespace insoled::server::uplink
