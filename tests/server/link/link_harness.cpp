#include "tests/server/link/link_harness.hpp"

#include <future>

#include "core/classify/make_classifier.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "core/insole/sensor_layout.hpp"
#include "server/base/host_clock.hpp"
#include "server/link/live_link.hpp"

namespace insoled::test {

core::model test_model() {
  core::model m;
  m.group = "healthy";  // a model file names one of the two groups
  m.tam = {8.0, 8.0};
  m.off_feet.standing_load_n = 80;  // off feet below 20 N
  m.tam_filter.min_duration_samples = 3;
  // An untrained ANN of the right shape, so that model files of this model load.
  m.ann.input_scale.fill(1.0);
  m.ann.w1 = Eigen::MatrixXd::Zero(20, 10);
  m.ann.b1 = Eigen::VectorXd::Zero(20);
  m.ann.w2 = Eigen::VectorXd::Zero(20);
  return m;
}

link_harness::link_harness(const source_factory& make_source, const server::link_params& params, const core::model& m,
                           core::classifier_method method, double height_m)
    : status_(server::host_now_s(), "test", std::string(core::method_name(method))) {
  auto strand = boost::asio::make_strand(io_);
  auto pipeline = std::make_unique<core::sample_pipeline>(
      core::calibration{}, core::make_sensor_geometry(height_m), 100, core::factors_of(m, method),
      core::make_classifier(m, method, true), m.tam, core::bridge_of(core::filter_of(m, method)));
  lag_samples_ = pipeline->lag_samples();
  status_.add_listener([this](const core::pipeline_sample& s) {
    std::lock_guard lock(mutex_);
    samples_.push_back({s.sample.t_s, s.sample.st, s.sample.gap_before});
  });
  link_ = server::make_live_link(strand, make_source(strand), params, std::move(pipeline), status_, nullptr);
  link_->start();
  thread_ = std::thread([this] { io_.run(); });
}

bool link_harness::wait(const std::function<bool(const server::status_snapshot&)>& done,
                        std::chrono::milliseconds timeout) {
  return status_.wait_until(done, std::chrono::steady_clock::now() + timeout);
}

std::vector<published> link_harness::samples() const {
  std::lock_guard lock(mutex_);
  return samples_;
}

void link_harness::stop() {
  if (stopped_) return;
  stopped_ = true;
  link_->stop();
  link_.reset();
  // The io thread ends once the stop has closed everything; force it after a bound.
  auto finished = std::async(std::launch::async, [this] { thread_.join(); });
  if (finished.wait_for(std::chrono::seconds(5)) != std::future_status::ready) io_.stop();
  finished.wait();
}

link_harness::~link_harness() { stop(); }

offline_comparison compare_with_offline(const std::vector<published>& got, const std::vector<core::state>& expected) {
  offline_comparison c;
  c.sizes_differ = got.size() != expected.size();
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (i < expected.size()) c.mismatches += got[i].state != expected[i];
    if (i > 0 && !(got[i].t_s > got[i - 1].t_s)) c.times_increase = false;
    c.walking += got[i].state == core::state::walking;
    c.off_feet += got[i].state == core::state::off_feet;
    c.gaps += got[i].gap_before;
  }
  return c;
}

}  // namespace insoled::test
