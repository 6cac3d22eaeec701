#pragma once
// The storage thread: the real-time caller hands it episodes, gaps, checkpoints and raw minutes
// through a bounded queue and never waits for SQLite; the thread groups them into transactions.
//
// Failures (full disk, read-only file, database locked by another process, the file vanishing):
// one log line through `log`, the batch is kept in memory and retried with exponential backoff
// (capped), the connection reopened each time. A failed transaction rolls back, so nothing stored
// is ever damaged. Only when the queue is full are new items refused (and counted).

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/base/log_level.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "core/daily/time_zone.hpp"
#include "db/episode_store.hpp"
#include "db/store_item.hpp"

namespace insoled::db {

using core::log_level;
// Called on the writer thread; must not block for long and must not call back into the writer.
using log_sink = std::function<void(log_level, const std::string& line)>;

struct writer_options {
  store_options store;
  std::size_t queue_capacity = 100000;  // items waiting (an episode every few seconds: days of them)
  double max_batch_delay_s = 0.2;       // how long an item may wait for company before a commit
  double retry_initial_s = 0.5;         // first retry after a failure; doubles up to retry_max_s
  double retry_max_s = 30;
  double shutdown_timeout_s = 5;  // how long close() keeps retrying a failing write
  // Open (create, migrate, recover) the store in the constructor, on the calling thread, so that
  // a database that cannot be opened is a start-up error (it throws); otherwise the writer's
  // thread opens it and retries a failing open like a failed write.
  bool open_at_start = false;
  // Raw minutes waiting or being retried (about 33 KB each); more are refused, so that a long
  // storage failure cannot grow memory with optional data. Episodes, gaps and checkpoints are
  // bounded by queue_capacity only.
  std::size_t max_pending_raw_minutes = 120;
  std::optional<core::time_zone> tz;  // when set, summaries of the days touched are kept current
  core::summary_rules summary_rules;
  log_sink log;  // none: silent
};

struct writer_stats {
  std::uint64_t accepted = 0;     // items submitted and queued
  std::uint64_t committed = 0;    // of them, in the database (coalesced checkpoints included)
  std::uint64_t rejected = 0;     // refused because the queue (or the raw minutes' bound) was full
  std::uint64_t raw_pending = 0;  // raw minutes accepted and not yet committed
  std::uint64_t failures = 0;     // failed write attempts
  // Committed but left out: episodes and gaps over time already stored (write_outcome).
  std::uint64_t refused_covered = 0;
  bool failing = false;    // the last attempt failed
  std::string last_error;  // why it failed ("" while writing works)
};

class episode_writer {
 public:
  // Starts the thread, which opens (creating, migrating, recovering) the store at `path`; an open
  // that fails is retried like a failed write. With options.open_at_start the store is opened
  // first, here, and a failure throws sqlite_error or std::runtime_error.
  episode_writer(std::string path, writer_options options);
  // close().
  ~episode_writer();
  // Stops taking items, writes what is queued (retrying a failing write for at most
  // shutdown_timeout_s, then giving up with one log line), and joins the thread. Idempotent; later
  // submissions are refused. stats() then tells whether everything accepted was committed.
  void close();
  episode_writer(const episode_writer&) = delete;
  episode_writer& operator=(const episode_writer&) = delete;

  // Non-blocking (a short mutex, never SQLite). False when the queue is full. Thread-safe.
  bool submit(store_item item);
  // The builder's output for one sample: its closed episode and its gap, in time order.
  bool submit(const core::builder_step& step);
  // The open episode; replaces a checkpoint still waiting in the queue.
  bool checkpoint(const core::episode& open) { return submit(store_item{db::checkpoint{open}}); }

  // Blocks until everything accepted before the call is committed; false after timeout_s.
  bool flush(double timeout_s);
  writer_stats stats() const;

 private:
  struct queued {
    store_item item;
    std::uint64_t weight = 1;  // submissions it stands for (coalesced checkpoints)
  };
  // What one write attempt changed, read under the lock and logged outside it.
  struct attempt {
    bool recovered = false;  // succeeded after failures
    bool give_up = false;    // failed, and the shutdown's retry time is over
    std::uint64_t rejected = 0, failures = 0;
  };
  static void append(std::vector<queued>& to, queued q);
  void run();
  // Waits for items and moves them into `batch` (after a short wait for company); false when
  // stopping with nothing left to write. Starts the shutdown's retry clock once stopping.
  bool gather(std::vector<queued>& batch);
  // One transaction; throws what the store throws.
  void write_batch(const std::vector<queued>& batch);
  // The batch's fate in the counters: committed when `error` is empty, else one more failure.
  attempt account(const std::vector<queued>& batch, const std::string& error);
  // Waits backoff_s, or less when the shutdown's retry time ends first.
  void wait_before_retry(double backoff_s);
  void log(log_level level, const std::string& line) const;
  void open_store();  // on the writer thread, or in the constructor before it starts

  const std::string path_;
  writer_options options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;     // new items or stop
  std::condition_variable written_;  // committed advanced
  std::vector<queued> queue_;
  writer_stats stats_;
  bool stop_ = false;
  std::optional<episode_store> store_;                               // writer thread only
  bool opened_once_ = false;                                         // writer thread only
  std::optional<std::chrono::steady_clock::time_point> give_up_at_;  // writer thread only
  std::thread thread_;
};

}  // namespace insoled::db
