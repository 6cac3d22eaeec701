#include "db/episode_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/base/steady_duration.hpp"
#include "core/base/text_buffer.hpp"
#include "core/daily/wall_time.hpp"
#include "db/sqlite_error.hpp"

namespace insoled::db {

namespace {

using core::steady_duration;

std::string describe(const std::exception& e) {
  if (const auto* se = dynamic_cast<const sqlite_error*>(&e)) {
    const int primary = se->code() & 0xff;
    const char* kind = primary == 13   ? " [disk full]"
                       : primary == 8  ? " [read-only]"
                       : primary == 5  ? " [locked by another process]"
                       : primary == 6  ? " [locked]"
                       : primary == 10 ? " [I/O error]"
                                       : "";
    return std::string(e.what()) + kind;
  }
  return e.what();
}

}  // namespace

episode_writer::episode_writer(std::string path, writer_options options)
    : path_(std::move(path)), options_(std::move(options)) {
  if (options_.open_at_start) open_store();
  thread_ = std::thread([this] { run(); });
}

episode_writer::~episode_writer() { close(); }

void episode_writer::close() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void episode_writer::open_store() {
  // Crash recovery belongs to the first open only: when a write failed and the store is reopened,
  // the checkpoint in the file is this writer's own episode in progress, still going on, not one
  // a crash left behind (recovering it would close it cut short and refuse the rest of it).
  auto store_options = options_.store;
  if (opened_once_) store_options.recover_in_progress = false;
  store_.emplace(path_, store_options);
  opened_once_ = true;
  if (const auto& r = store_->recovered())
    log(log_level::warning, "recovered an episode cut short by a crash (state " +
                                std::to_string(static_cast<int>(r->st)) + ", " +
                                std::to_string(std::lround(r->duration_s())) + " s)");
}

void episode_writer::log(log_level level, const std::string& line) const {
  if (options_.log) options_.log(level, line);
}

void episode_writer::append(std::vector<queued>& to, queued q) {
  if (!to.empty() && std::holds_alternative<db::checkpoint>(to.back().item) &&
      std::holds_alternative<db::checkpoint>(q.item)) {
    to.back().item = std::move(q.item);
    to.back().weight += q.weight;
    return;
  }
  to.push_back(std::move(q));
}

bool episode_writer::submit(store_item item) {
  {
    std::lock_guard lock(mutex_);
    const bool coalesces = !queue_.empty() && std::holds_alternative<db::checkpoint>(queue_.back().item) &&
                           std::holds_alternative<db::checkpoint>(item);
    const bool raw = std::holds_alternative<raw_minute>(item);
    if (stop_ || (!coalesces && queue_.size() >= options_.queue_capacity) ||
        (raw && stats_.raw_pending >= options_.max_pending_raw_minutes)) {
      ++stats_.rejected;
      return false;
    }
    append(queue_, {std::move(item), 1});
    ++stats_.accepted;
    if (raw) ++stats_.raw_pending;
  }
  wake_.notify_one();
  return true;
}

bool episode_writer::submit(const core::builder_step& step) {
  bool ok = true;
  // A closed episode ends no later than the gap that closed it starts; a gap inside the open
  // episode comes first either way.
  if (step.closed) ok = submit(store_item{*step.closed}) && ok;
  if (step.hole) ok = submit(store_item{*step.hole}) && ok;
  return ok;
}

bool episode_writer::flush(double timeout_s) {
  std::unique_lock lock(mutex_);
  const auto target = stats_.accepted;
  return written_.wait_for(lock, steady_duration(timeout_s), [&] { return stats_.committed >= target; });
}

writer_stats episode_writer::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void episode_writer::write_batch(const std::vector<queued>& batch) {
  if (!store_) open_store();
  std::vector<store_item> items;
  items.reserve(batch.size());
  std::optional<double> first_t, last_t;
  for (const auto& q : batch) {
    items.push_back(q.item);
    if (const auto* e = std::get_if<core::episode>(&q.item)) {
      first_t = std::min(first_t.value_or(e->start_t_s), e->start_t_s);
      last_t = std::max(last_t.value_or(e->end_t_s), e->end_t_s);
    }
  }
  const auto outcome = store_->write(items);
  std::uint64_t refused_before = 0;
  {
    std::lock_guard lock(mutex_);
    refused_before = stats_.refused_covered;
    stats_.refused_covered += outcome.refused_episodes + outcome.refused_gaps;
  }
  if (outcome.first_refused && refused_before == 0) {
    const auto& e = *outcome.first_refused;
    const auto utc = core::time_zone::utc();
    log(log_level::warning, "not storing the episode " + core::format_wall_time(e.start_t_s, utc, 2, true) + " to " +
                                core::format_wall_time(e.end_t_s, utc, 2, true) +
                                " and any other over time already in " + path_ +
                                " (a second replay or import of it, or a clock that went back): the stored record "
                                "is kept; see docs/episodes.md");
  }
  if (options_.tz && first_t) {
    if (const auto& r = store_->recovered()) first_t = std::min(*first_t, r->start_t_s);
    store_->recompute_summaries(*options_.tz, options_.tz->local_date(*first_t), options_.tz->local_date(*last_t),
                                options_.summary_rules);
  }
}

bool episode_writer::gather(std::vector<queued>& batch) {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [&] { return stop_ || !queue_.empty() || !batch.empty(); });
  if (!stop_ && batch.empty())  // let a burst gather into one transaction
    wake_.wait_for(lock, steady_duration(options_.max_batch_delay_s), [&] { return stop_; });
  std::size_t moved = 0;
  for (; moved < queue_.size() && batch.size() < options_.queue_capacity; ++moved)
    append(batch, std::move(queue_[moved]));
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(moved));
  if (stop_ && batch.empty()) return false;
  if (stop_ && !give_up_at_)
    give_up_at_ = std::chrono::steady_clock::now() + steady_duration(options_.shutdown_timeout_s);
  return true;
}

episode_writer::attempt episode_writer::account(const std::vector<queued>& batch, const std::string& error) {
  const bool ok = error.empty();
  std::uint64_t weight = 0, raw_minutes = 0;
  for (const auto& q : batch) {
    weight += q.weight;
    raw_minutes += std::holds_alternative<raw_minute>(q.item) ? 1 : 0;
  }
  attempt a;
  std::lock_guard lock(mutex_);
  if (ok) {
    a.recovered = stats_.failing;
    stats_.committed += weight;
    stats_.raw_pending -= raw_minutes;
    stats_.failing = false;
    stats_.last_error.clear();
  } else {
    stats_.last_error = error;
    ++stats_.failures;
    stats_.failing = true;
    a.give_up = give_up_at_ && std::chrono::steady_clock::now() >= *give_up_at_;
  }
  a.rejected = stats_.rejected;
  a.failures = stats_.failures;
  return a;
}

void episode_writer::wait_before_retry(double backoff_s) {
  std::unique_lock lock(mutex_);
  auto wait = steady_duration(backoff_s);
  if (give_up_at_) wait = std::min(wait, *give_up_at_ - std::chrono::steady_clock::now());
  wake_.wait_for(lock, wait, [&] { return stop_ && !give_up_at_; });
}

void episode_writer::run() {
  std::vector<queued> batch;
  double backoff_s = options_.retry_initial_s;
  std::uint64_t rejected_reported = 0;
  std::string error_reported;  // a fault is logged once, again only when its reason changes
  while (gather(batch)) {
    std::string error;
    try {
      write_batch(batch);
    } catch (const std::exception& e) {
      error = describe(e);
      store_.reset();  // reopen next time: the file may have been fixed, remounted or replaced
    }
    const attempt a = account(batch, error);
    // Log outside the lock: a slow sink must never hold up the real-time caller's submit().
    if (a.rejected > rejected_reported) {
      log(log_level::warning,
          "queue full (or too many raw minutes waiting), " + std::to_string(a.rejected) + " items refused so far");
      rejected_reported = a.rejected;
    }
    if (error.empty()) {
      if (a.recovered)
        log(log_level::info, "writing to " + path_ + " again after " + std::to_string(a.failures) + " failed attempts");
      error_reported.clear();
      batch.clear();
      backoff_s = options_.retry_initial_s;
      written_.notify_all();
      continue;
    }
    if (a.give_up) {
      log(log_level::error, "giving up at shutdown, " + std::to_string(batch.size()) + " items not stored: " + error);
      return;
    }
    if (error != error_reported)
      log(log_level::warning, "cannot write " + std::to_string(batch.size()) + " items: " + error +
                                  "; keeping them and retrying (first in " + core::rounded_decimal(backoff_s, 2) +
                                  " s, then at most every " + core::rounded_decimal(options_.retry_max_s, 2) +
                                  " s); said again only when the reason changes");
    error_reported = error;
    wait_before_retry(backoff_s);
    backoff_s = std::min(backoff_s * 2, options_.retry_max_s);
  }
}

}  // namespace insoled::db
