#include "server/base/host_clock_watch.hpp"

#include <chrono>
#include <cmath>

#include "core/base/steady_duration.hpp"
#include "core/base/text_buffer.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"

namespace insoled::server {

double host_clock_offset_s() {
  const double wall_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return wall_s - host_now_s();
}

host_clock_watch::host_clock_watch(double threshold_s, double period_s)
    : threshold_s_(threshold_s), period_s_(period_s) {
  host_now_s();  // the record's time starts here at the latest
  thread_ = std::thread([this] { run(); });
}

host_clock_watch::~host_clock_watch() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void host_clock_watch::run() {
  double reported_s = host_clock_offset_s();  // the offset last logged (0 unless stepped before)
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, core::steady_duration(period_s_), [&] { return stop_; })) {
    const double offset_s = host_clock_offset_s();
    const double step_s = offset_s - reported_s;
    if (std::abs(step_s) < threshold_s_) continue;
    reported_s = offset_s;
    log(log_level::warning, "host clock: the wall clock stepped ", step_s > 0 ? "forward" : "back", " by ",
        core::rounded_decimal(std::abs(step_s), 1), " s (now ", core::rounded_decimal(offset_s, 1),
        " s from the record's time); the record keeps its own time, so nothing stored moves or overlaps; restart "
        "insoled to take the new time");
  }
}

}  // namespace insoled::server
