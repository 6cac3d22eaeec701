#include "core/classify/make_classifier.hpp"

#include <utility>

#include "core/classify/cop_w_threshold.hpp"
#include "core/classify/run_bridge.hpp"
#include "core/classify/tam.hpp"

namespace insoled::core {

namespace {

// Off feet first, then the method, then the post-filter.
class model_classifier final : public classifier {
 public:
  model_classifier(std::unique_ptr<classifier> inner, const off_feet_params& off, const post_filter_params& pf)
      : inner_(std::move(inner)), off_(off), filter_(pf) {}

  // The method decides every sample, off feet or not (the bare methods keep no history), so
  // that the off-feet rule can learn the wearer's load from what the method calls walking.
  classification classify(const factor_values& f) override {
    const classification method = inner_->classify(f);
    const bool off = off_.push(f.grf_l_n, f.grf_r_n, method.state == state::walking);
    if (off) filter_.reset();
    classification out = off ? classification{state::off_feet, 0.0} : filter_.apply(method);
    out.step = off_.stepped();
    return out;
  }
  void reset() override {
    inner_->reset();
    filter_.reset();
    off_.reset();
  }
  std::string_view name() const override { return inner_->name(); }
  off_feet_learnt learnt() const override { return off_.learnt(); }
  void restore(const off_feet_learnt& l) override { off_.restore(l); }

 private:
  std::unique_ptr<classifier> inner_;
  off_feet_detector off_;
  post_filter filter_;
};

}  // namespace

const factor_params& factors_of(const model& m, classifier_method method) {
  return method == classifier_method::cop_w ? m.cop_w_factors : m.factors;
}

const post_filter_params& filter_of(const model& m, classifier_method method) {
  switch (method) {
    case classifier_method::tam: return m.tam_filter;
    case classifier_method::cop_w: return m.cop_w_filter;
    case classifier_method::ann: return m.ann_filter;
  }
  return m.ann_filter;
}

post_filter_params& filter_of(model& m, classifier_method method) {
  return const_cast<post_filter_params&>(filter_of(std::as_const(m), method));
}

std::unique_ptr<classifier> make_classifier(const model& m, classifier_method method, bool filtered) {
  std::unique_ptr<classifier> inner;
  switch (method) {
    case classifier_method::tam: inner = std::make_unique<tam_classifier>(m.tam); break;
    case classifier_method::cop_w: inner = std::make_unique<cop_w_classifier>(m.cop_w_threshold_deg_s); break;
    case classifier_method::ann: inner = std::make_unique<ann_classifier>(m.ann); break;
  }
  return std::make_unique<model_classifier>(std::move(inner), m.off_feet,
                                            filtered ? filter_of(m, method) : post_filter_params{});
}

std::unique_ptr<classifier> make_classifier(const model& m, classifier_method method) {
  return make_classifier(m, method, true);
}

std::vector<state> classify_recording(const model& m, classifier_method method, bool filtered, const recording& rec) {
  const auto factors = compute_factors(rec, factors_of(m, method));
  return classify_recording(m, method, filtered, rec, factors);
}

std::vector<state> classify_recording(const model& m, classifier_method method, bool filtered, const recording& rec,
                                      std::span<const factor_values> factors, std::vector<std::size_t>* released_at) {
  auto c = make_classifier(m, method, filtered);
  run_bridge bridge = filtered ? bridge_of(filter_of(m, method)) : run_bridge();
  std::vector<state> out;
  out.reserve(factors.size());
  if (released_at) released_at->clear();
  std::size_t pushed = 0;
  const auto release = [&] {
    while (bridge.ready()) {
      out.push_back(bridge.pop());
      if (released_at) released_at->push_back(pushed);
    }
  };
  for (std::size_t i = 0; i < factors.size(); ++i) {
    if (i > 0 && is_sample_gap(rec.samples[i - 1].t_s, rec.samples[i].t_s, rec.header.fs_hz)) {
      c->reset();
      bridge.finish();
      release();
    }
    const classification d = c->classify(factors[i]);
    bridge.push(d.state, d.step);
    ++pushed;
    release();
  }
  bridge.finish();
  release();
  return out;
}

}  // namespace insoled::core
