#pragma once
// Maps the insole's device clock (t_ms, PROTOCOL.md section 2) to host time, so that every sample
// carries a host timestamp that is monotonic and close to the instant it was taken.
//
// Method: a sample arrives after its true time, never before, so host_arrival - device_time is
// the clock offset plus a non-negative transport delay. The lower envelope of that difference is
// the offset: the minimum of each window (default 10 s) is kept, and a least-squares line through
// the last minima (default 30, i.e. 5 min) gives offset and drift (crystal error, ppm). Until two
// windows exist the minimum so far is used with the last known drift.
//
// Re-anchoring: the device clock is unwrapped by device_time (t_ms wraps at 2^32 ms). When it
// goes backwards or repeats (device_time's clock resets), or
// a sample arrives more than `resync_s` before the mapping says it was taken (the clock jumped
// forward), or after link_restarted(), the fit starts again; the drift is kept.
//
// Pure: time is passed in. Not thread-safe; one instance per link.

#include <cstddef>
#include <cstdint>
#include <deque>

#include "core/wire/device_time.hpp"

namespace insoled::core {

struct clock_mapper_params {
  double window_s = 10;      // length of one minimum window, in device seconds; > 0
  std::size_t windows = 30;  // minima kept for the fit; >= 2
  double resync_s = 1.0;     // how far ahead of the mapping the device clock may jump, s
  double min_step_s = 1e-6;  // smallest step between consecutive outputs (strict monotonicity)
};

class clock_mapper {
 public:
  explicit clock_mapper(const clock_mapper_params& params = {});

  // The host time (seconds, same clock and epoch as host_arrival_s) at which the sample stamped
  // `device_ms` was taken. `host_arrival_s` is when its last byte arrived; calls come in arrival
  // order. Strictly increasing from call to call, across re-anchors too.
  double map(std::uint32_t device_ms, double host_arrival_s);

  // The link was re-established: the device clock may have restarted. The next sample re-anchors.
  void link_restarted() { anchored_ = false; }

  // Estimated drift of the device clock: host seconds per device second, minus 1.
  double drift() const { return drift_; }

 private:
  struct point {
    double device_s;
    double offset_s;
  };
  void anchor(std::int64_t unwrapped_ms, double host_arrival_s);
  void close_window();
  double offset_at(double device_s) const;

  clock_mapper_params params_;
  bool anchored_ = false;
  device_time unwrap_;          // t_ms unwrapped; a backward step counts as a clock reset
  std::int64_t anchor_ms_ = 0;  // unwrapped device ms of the anchor sample
  std::int64_t device_ms_ = 0;  // since the anchor
  double base_host_s_ = 0;      // host time of the anchor sample's arrival
  std::int64_t window_index_ = 0;
  bool have_window_min_ = false;
  point window_min_{0, 0};
  std::deque<point> minima_;
  bool have_fit_ = false;
  double fit_offset_s_ = 0, drift_ = 0;
  bool have_output_ = false;
  double last_out_s_ = 0;
};

}  // namespace insoled::core
