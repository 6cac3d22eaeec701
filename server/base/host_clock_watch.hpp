#pragma once
// Watches the host's wall clock against the record's time (host_now_s: the wall clock read once,
// at the start, then advanced by the steady clock). A step of the wall clock while insoled runs
// (NTP correcting a clock without battery, an administrator, a virtual machine resumed) is logged
// once, with its size, when it exceeds threshold_s. The record's time is deliberately not moved:
// moving it back would overlap episodes already stored, moving it forward would open a hole that
// is no gap in the data; the log line says that a restart takes the new time. (The systemd unit
// starts insoled after time-sync.target, so that the first reading is already right.)
//
// Threading: one thread of its own, checking every period_s; offset_s() from any thread.
// Lifetime: the destructor stops the thread within one period.

#include <condition_variable>
#include <mutex>
#include <thread>

namespace insoled::server {

// The wall clock minus the record's time, now (s): 0 while the clock never stepped.
double host_clock_offset_s();

class host_clock_watch {
 public:
  explicit host_clock_watch(double threshold_s = 2, double period_s = 1);
  ~host_clock_watch();
  host_clock_watch(const host_clock_watch&) = delete;
  host_clock_watch& operator=(const host_clock_watch&) = delete;

 private:
  void run();

  const double threshold_s_, period_s_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace insoled::server
