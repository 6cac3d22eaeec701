#pragma once
// Keeps the insole link alive: opens the source, feeds its bytes to the frame parser, maps each
// frame's device clock to host time and hands the samples on. An open failure, end of file, a read
// error, or silence (no good frame for the timeout, opening included) takes the link down: the
// source is closed, the gap is recorded, and it is reopened after a capped exponential backoff
// (reset once a connection delivers a good frame). It never gives up and never throws.
//
// Threading: everything runs on the strand given at construction; start() and stop() may be
// called from any thread. Lifetime: every handler holds shared_from_this(), so the supervisor
// lives until its last operation completes after stop().

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>

#include "config/daemon_config.hpp"
#include "core/wire/binary_frame_parser.hpp"
#include "core/wire/clock_mapper.hpp"
#include "core/wire/device_time.hpp"
#include "core/wire/text_frame_parser.hpp"
#include "server/link/byte_source.hpp"
#include "server/link/status_board.hpp"

namespace insoled::server {

struct link_params {
  config::frame_format format = config::frame_format::binary;
  double silence_timeout_s = 2;
  double backoff_initial_s = 0.5;
  double backoff_max_s = 30;
};

// Called on the strand only.
struct link_handlers {
  // A good frame, its host time (s, host_now_s clock), and whether the link was down before it.
  std::function<void(const core::raw_frame& f, double t_s, bool link_gap)> on_sample;
  // A link gap, from the last sample before it to the first after it (host seconds).
  std::function<void(double start_s, double end_s)> on_gap;
  // The link went down after delivering samples (before the reconnect attempts), or is being
  // stopped: whatever is held back downstream can be released now rather than after the gap.
  std::function<void()> on_link_down;
  // The source has finished (a replay at its end): called once, after on_link_down.
  std::function<void()> on_finished;
};

class link_supervisor : public std::enable_shared_from_this<link_supervisor> {
 public:
  // `executor` must be a strand; `source` was made on it. `status` must outlive the supervisor.
  link_supervisor(boost::asio::any_io_executor executor, std::unique_ptr<byte_source> source, const link_params& params,
                  link_handlers handlers, status_board& status);

  void start();  // any thread
  void stop();   // any thread; no handler runs after the stop has been processed on the strand

 private:
  using time_point = std::chrono::steady_clock::time_point;

  void do_open();
  void on_open(std::uint64_t generation, const boost::system::error_code& ec);
  void do_read(std::uint64_t generation);
  void on_read(std::uint64_t generation, const boost::system::error_code& ec, std::size_t n);
  void on_frame(const core::raw_frame& f, double arrival_s);
  void arm_watchdog(time_point deadline);
  void on_watchdog(std::uint64_t generation, const boost::system::error_code& ec);
  // The link is down for `why`: close, record the gap, wait the backoff, reopen.
  void link_down(const std::string& why);
  // The source has no more data, for `why`: close, release, report; no reopen.
  void finish(const std::string& why);
  // Ignores operation_aborted (a close we made); anything else takes the link down.
  void fail(const boost::system::error_code& ec, const char* what);
  void publish_counters();

  boost::asio::any_io_executor executor_;
  std::unique_ptr<byte_source> source_;
  link_params params_;
  link_handlers handlers_;
  status_board& status_;
  boost::asio::steady_timer watchdog_, backoff_timer_;
  std::variant<core::binary_frame_parser, core::text_frame_parser> parser_;
  core::clock_mapper clock_;
  std::optional<double> timeline_start_s_;  // a replay's, from the open
  core::device_time timeline_clock_;        // its device clock since the first frame
  std::array<std::uint8_t, 4096> buffer_{};
  std::vector<core::raw_frame> frames_;
  std::uint64_t generation_ = 0;  // bumped at each open and close: stale handlers see a mismatch
  // Where the connection is. connecting -> up (a good frame) -> backing_off (down) -> connecting
  // ...; finished (the source has no more data) and stopped (stop()) are final.
  enum class phase { connecting, up, backing_off, finished, stopped };
  phase phase_ = phase::connecting;
  // Where the data is: nothing yet, a stretch of samples, or a gap after them (from
  // gap_start_s_, closed by the next good frame).
  enum class stretch { none, streaming, in_gap };
  stretch stretch_ = stretch::none;
  time_point opened_at_{}, last_good_{};
  double backoff_s_;
  double last_sample_t_s_ = 0, gap_start_s_ = 0;
  link_counters counters_;
};

}  // namespace insoled::server
