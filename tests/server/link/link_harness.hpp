#pragma once
// Runs the daemon's real-time path in the test process: a real byte_source on an io_context
// thread, the link supervisor, the sample pipeline with a real classifier, the status board. The
// test waits on status changes (never sleeps) and reads what was classified.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/strand.hpp>

#include "core/classify/method.hpp"
#include "core/classify/model.hpp"
#include "server/link/byte_source.hpp"
#include "server/link/link_supervisor.hpp"
#include "server/link/status_board.hpp"

namespace insoled::test {

// A small hand-made model: TAM thresholds, off feet below 20 N, a 3-sample minimum duration.
core::model test_model();

struct published {
  double t_s;
  core::state state;
  bool gap_before;
};

// `n` frames parsed and their samples published and listened to. The counters are published after
// a read's samples (status_board.hpp): a wait on the sample count alone can return while the last
// read's frames are not yet in the counters, nor its samples in link_harness::samples() (a
// failure seen under load). `held_back`: samples the post-filter's bridge still holds while the
// link is up (link_harness::lag_samples()); they are published when it goes down or stops.
inline bool all_published(const server::status_snapshot& s, std::size_t n, std::size_t held_back = 0) {
  return s.counters.frames.frames == n && s.samples == n - std::min(n, held_back);
}

// What the link published against the states the classifier gives the same frames offline
// (offline_states): `mismatches` counts the samples whose state differs, `sizes_differ` whether
// the two have different lengths; the rest counts what was published.
struct offline_comparison {
  bool sizes_differ = false;
  std::size_t mismatches = 0;
  std::size_t walking = 0, off_feet = 0, gaps = 0;
  bool times_increase = true;  // every published t_s after the one before
};
offline_comparison compare_with_offline(const std::vector<published>& got, const std::vector<core::state>& expected);

class link_harness {
 public:
  using source_factory = std::function<std::unique_ptr<server::byte_source>(boost::asio::any_io_executor)>;

  // Starts at once. `params` as the daemon would get them from the configuration.
  link_harness(const source_factory& make_source, const server::link_params& params,
               const core::model& m = test_model(), core::classifier_method method = core::classifier_method::tam,
               double height_m = 1.70);
  ~link_harness();  // stops the link and joins the io thread (bounded)

  server::status_board& status() { return status_; }
  // How many samples the model's post-filter bridge holds back (0 without one).
  std::size_t lag_samples() const { return lag_samples_; }

  // Waits up to `timeout` for `done(status)`; false on timeout.
  bool wait(const std::function<bool(const server::status_snapshot&)>& done,
            std::chrono::milliseconds timeout = std::chrono::seconds(10));

  std::vector<published> samples() const;
  void stop();

 private:
  boost::asio::io_context io_;
  server::status_board status_;
  std::shared_ptr<server::link_supervisor> link_;
  mutable std::mutex mutex_;
  std::vector<published> samples_;
  std::thread thread_;
  bool stopped_ = false;
  std::size_t lag_samples_ = 0;
};

}  // namespace insoled::test
