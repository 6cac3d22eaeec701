#include "core/classify/training.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include "core/base/seeded_rng.hpp"
#include "core/classify/ann_training.hpp"
#include "core/classify/cop_w_threshold.hpp"
#include "core/classify/make_classifier.hpp"
#include "core/classify/tam.hpp"

namespace insoled::core {

namespace {

std::size_t share_of(std::size_t n, double fraction) {
  if (fraction <= 0 || n < 2) return 0;
  const auto k = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(n)));
  return std::clamp<std::size_t>(k, 1, n - 1);
}

// The factors of each recording, computed once: with the model's factors, and with the COP_W
// threshold's where they differ (else cop_w is empty and f serves both).
struct factored {
  const recording* rec;
  std::vector<factor_values> f;
  std::vector<factor_values> cop_w;

  const std::vector<factor_values>& of(classifier_method method) const {
    return method == classifier_method::cop_w && !cop_w.empty() ? cop_w : f;
  }
};

// A reference label of standing or walking (PROTOCOL.md section 6), the two states trained on.
bool labelled(std::optional<state> s) { return s == state::standing || s == state::walking; }

// Walks the labelled standing/walking samples of `parts` that are on the feet under `off`:
// fn(recording's factors, sample index, state).
template <typename Fn>
void for_each_labelled(const std::vector<factored>& all, const std::vector<std::size_t>& parts,
                       const off_feet_params& off, Fn fn) {
  for (std::size_t r : parts)
    for (std::size_t i = 0; i < all[r].f.size(); ++i) {
      const std::optional<state> s = all[r].rec->samples[i].reference;
      if (labelled(s) && !is_off_feet(off, all[r].f[i].grf_n)) fn(all[r], i, *s);
    }
}

// Per sample of `r`: whether it lies within guard_s of a change between standing and walking.
std::vector<bool> near_transition(const recording& r, double guard_s) {
  std::vector<bool> out(r.samples.size(), false);
  if (guard_s <= 0) return out;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const std::optional<state> a = r.samples[i - 1].reference, b = r.samples[i].reference;
    if (!labelled(a) || !labelled(b) || a == b) continue;
    const double t = r.samples[i].t_s;
    for (std::size_t k = i; k-- > 0 && t - r.samples[k].t_s <= guard_s;) out[k] = true;
    for (std::size_t k = i; k < r.samples.size() && r.samples[k].t_s - t < guard_s; ++k) out[k] = true;
  }
  return out;
}

// The ANN's samples of `parts`: labelled, on the feet, not near a transition. `gains[k]`
// multiplies the GRF input of parts[k] (empty: no gain).
void to_matrix(const std::vector<factored>& all, const std::vector<std::size_t>& parts, const off_feet_params& off,
               double guard_s, const std::vector<double>& gains, Eigen::MatrixXf& x, Eigen::VectorXf& y) {
  std::vector<std::vector<bool>> skip;
  std::size_t n = 0;
  for (std::size_t r : parts) {
    skip.push_back(near_transition(*all[r].rec, guard_s));
    for (std::size_t i = 0; i < all[r].f.size(); ++i)
      n += labelled(all[r].rec->samples[i].reference) && !skip.back()[i] && !is_off_feet(off, all[r].f[i].grf_n);
  }
  x.resize(static_cast<Eigen::Index>(ann_input_count), static_cast<Eigen::Index>(n));
  y.resize(static_cast<Eigen::Index>(n));
  Eigen::Index c = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double gain = gains.empty() ? 1.0 : gains[k];
    const factored& r = all[parts[k]];
    for (std::size_t i = 0; i < r.f.size(); ++i) {
      const std::optional<state> s = r.rec->samples[i].reference;
      if (!labelled(s) || skip[k][i] || is_off_feet(off, r.f[i].grf_n)) continue;
      auto in = ann_inputs(r.f[i]);
      static_assert(ann_input_names[0] == std::string_view("GRF"), "the gain applies to GRF");
      in[0] *= gain;
      for (std::size_t j = 0; j < ann_input_count; ++j) x(static_cast<Eigen::Index>(j), c) = static_cast<float>(in[j]);
      y[c++] = static_cast<float>(*s);  // the ANN's target: 0 standing, 1 walking
    }
  }
}

evaluation_summary score(const model& m, classifier_method method, bool filtered, const std::vector<factored>& all,
                         const std::vector<std::size_t>& parts) {
  evaluation e;
  for (std::size_t r : parts)
    e.add(*all[r].rec, classify_recording(m, method, filtered, *all[r].rec, all[r].of(method)));
  return e.summary();
}

// The post-filter of `method` with the best validation mean accuracy; without a bridge, the
// unfiltered method unless a filter is strictly better; with one, the bridge alone unless adding
// a causal filter of the grid is strictly better.
// Sets filter_of(m, method) to the choice.
void choose_filter(model& m, classifier_method method, std::vector<post_filter_params> grid, std::size_t bridge_samples,
                   std::size_t confirm_samples, const std::vector<factored>& all, const std::vector<std::size_t>& val) {
  post_filter_params& slot = filter_of(m, method);
  // With a fixed bridge: the bridge alone, or with the grid's best causal part.
  post_filter_params base{};
  if (bridge_samples > 1) {
    base.bridge_samples = bridge_samples;
    base.bridge_confirm_samples = confirm_samples;
    for (auto& p : grid) {
      p.bridge_samples = bridge_samples;
      p.bridge_confirm_samples = confirm_samples;
    }
  }
  slot = base;
  if (val.empty()) return;
  post_filter_params best = base;
  double best_mean = score(m, method, base.enabled(), all, val).mean;
  for (const auto& p : grid) {
    slot = p;
    const double mean = score(m, method, true, all, val).mean;
    if (mean > best_mean + 1e-3) {  // 0.1 percentage points: each causal part costs delay
      best_mean = mean;
      best = p;
    }
  }
  slot = best;
}

}  // namespace

recording_split split_recordings(std::size_t count, double test_fraction, double validation_fraction,
                                 std::uint64_t seed) {
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  seeded_rng gen(seed);
  for (std::size_t k = count; k > 1; --k) std::swap(order[k - 1], order[gen.next_u64() % k]);
  recording_split out;
  const std::size_t n_test = share_of(count, test_fraction);
  const std::size_t n_val = share_of(count - n_test, validation_fraction);
  out.test.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n_test));
  out.validation.assign(order.begin() + static_cast<std::ptrdiff_t>(n_test),
                        order.begin() + static_cast<std::ptrdiff_t>(n_test + n_val));
  out.train.assign(order.begin() + static_cast<std::ptrdiff_t>(n_test + n_val), order.end());
  for (auto* v : {&out.train, &out.validation, &out.test}) std::sort(v->begin(), v->end());
  return out;
}

namespace {

// Seeds of the training's random draws, each derived from the one training seed (--seed) by its
// own constant, so that the draws are independent of each other and a change to one (say, more
// augmented copies) leaves the others, and so the split and the ANN's initial weights, as they were.
constexpr std::uint64_t augmentation_seed_salt = 0x2545f4914f6cdd1dULL;  // which recordings are copied
constexpr std::uint64_t grf_gain_seed_salt = 0x5bd1e995ULL;              // each recording's GRF gain

// The factors of every recording, once with the model's factors and once with COP_W's.
std::vector<factored> factor_all(std::span<const recording> recordings, const factor_params& factors,
                                 const factor_params& cop_w_factors) {
  std::vector<factored> all;
  all.reserve(recordings.size());
  for (const auto& r : recordings)
    all.push_back(
        {.rec = &r,
         .f = compute_factors(r, factors),
         .cop_w = cop_w_factors == factors ? std::vector<factor_values>{} : compute_factors(r, cop_w_factors)});
  return all;
}

// The training recordings' group, "mixed" when they differ, "" for none.
std::string group_of(std::span<const recording> recordings) {
  std::string group = recordings.empty() ? "" : recordings.front().header.group;
  for (const auto& r : recordings)
    if (r.header.group != group) return "mixed";
  return group;
}

// The off-feet rule's standing load (the median standing GRF), TAM's GRF_TH (eq. 14) and
// COP_W.TH (eq. 15), from the labelled training samples.
void fit_thresholds(model& m, const training_options& opt, const std::vector<factored>& all,
                    const std::vector<std::size_t>& train) {
  std::vector<double> standing_load;
  std::vector<factor_values> calibration;
  std::vector<double> cop_w_standing, cop_w_walking;
  for_each_labelled(all, train, off_feet_params{}, [&](const factored& r, std::size_t i, state s) {
    const factor_values& f = r.f[i];
    calibration.push_back(f);
    (s == state::standing ? cop_w_standing : cop_w_walking).push_back(r.of(classifier_method::cop_w)[i].cop_w_deg_s);
    if (s == state::standing) standing_load.push_back(f.grf_n);
  });
  assert(!cop_w_standing.empty() && !cop_w_walking.empty());
  auto mid = standing_load.begin() + static_cast<std::ptrdiff_t>(standing_load.size() / 2);
  std::nth_element(standing_load.begin(), mid, standing_load.end());
  m.off_feet.standing_load_n = *mid;
  m.off_feet.fraction = opt.off_feet_fraction;
  m.off_feet.learn_blocks = opt.off_feet_learn_blocks;
  m.off_feet.stepping_hold_n = opt.off_feet_stepping_hold_n;
  m.tam = fit_tam(calibration);                                                  // eq. 14
  m.cop_w_threshold_deg_s = fit_cop_w_threshold(cop_w_standing, cop_w_walking);  // eq. 15
}

// The ANN's training recordings: those of the split, some replaced (or joined) by force-augmented
// copies, which `augmented` owns. REQUIRES: `augmented` empty; it must outlive the result.
std::vector<factored> ann_training_set(const training_options& opt, const std::vector<factored>& all,
                                       const std::vector<std::size_t>& train, std::vector<recording>& augmented) {
  std::vector<factored> out;
  const bool augment = opt.ann_force_augmentation.enabled() && opt.ann_force_augmentation_share > 0;
  seeded_rng gen(opt.seed ^ augmentation_seed_salt);
  augmented.reserve(augment ? train.size() : 0);  // no reallocation: `out` points into it
  for (std::size_t r : train) {
    const std::uint64_t copy_seed = gen.next_u64();
    const bool copy = augment && gen.chance(opt.ann_force_augmentation_share);
    if (!copy || opt.ann_force_augmentation_adds) out.push_back(all[r]);
    if (copy) {
      augmented.push_back(augment_forces(*all[r].rec, opt.ann_force_augmentation, copy_seed));
      out.push_back({.rec = &augmented.back(), .f = compute_factors(augmented.back(), opt.factors), .cop_w = {}});
    }
  }
  return out;
}

// Trains m.ann on `ann_train`, validated on the validation recordings of `all`.
ann_training_result fit_ann(model& m, const training_options& opt, const std::vector<factored>& ann_train,
                            const std::vector<factored>& all, const std::vector<std::size_t>& validation) {
  std::vector<std::size_t> parts(ann_train.size());
  std::iota(parts.begin(), parts.end(), std::size_t{0});
  std::vector<double> gains;
  if (opt.grf_gain_spread > 0) {
    seeded_rng gen(opt.seed ^ grf_gain_seed_salt);
    const double top = std::log1p(opt.grf_gain_spread);
    for (std::size_t k = 0; k < ann_train.size(); ++k) gains.push_back(std::exp(top * gen.uniform(-1.0, 1.0)));
  }
  Eigen::MatrixXf tx, vx;
  Eigen::VectorXf ty, vy;
  const off_feet_params light = opt.ann_leaves_out_light_samples ? m.off_feet : off_feet_params{.standing_load_n = 0};
  to_matrix(ann_train, parts, light, opt.transition_guard_s, gains, tx, ty);
  to_matrix(all, validation, light, opt.transition_guard_s, {}, vx, vy);
  auto ann_opt = opt.ann;
  ann_opt.seed = opt.seed;
  auto trained = train_ann(tx, ty, vx, vy, ann_opt);
  m.ann = trained.net;
  return trained;
}

// Each method's post-filter, chosen on the validation recordings from its own grid.
void choose_filters(model& m, const training_options& opt, double fs_hz, const std::vector<factored>& all,
                    const std::vector<std::size_t>& validation) {
  const auto samples = [fs_hz](double s) { return static_cast<std::size_t>(std::llround(std::max(0.0, s) * fs_hz)); };
  const std::size_t bridge = samples(opt.bridge_s), confirm = samples(opt.bridge_confirm_s);
  std::vector<post_filter_params> ann_grid, cop_w_grid, tam_grid;
  for (double h : {0.0, 0.2, 0.4})
    for (std::size_t d : {1, 2, 3})
      if (h > 0 || d > 1) ann_grid.push_back({.hysteresis = h, .min_duration_samples = d});
  // COP_W: minimum durations, each also with a stop advance of up to the bridge's length (the
  // window and the COP low-pass keep COP_W high after the COP has come to rest; run_bridge.hpp).
  for (std::size_t d : {1, 3, 5, 10, 20})
    for (std::size_t a = 0; a <= bridge; a += 10)
      if (d > 1 || a > 0) cop_w_grid.push_back({.min_duration_samples = d, .stop_advance_samples = a});
  // TAM reads double support as standing; a minimum duration longer than it bridges the gap.
  for (std::size_t d : {10, 20, 30}) tam_grid.push_back({.min_duration_samples = d});
  choose_filter(m, classifier_method::ann, ann_grid, bridge, confirm, all, validation);
  choose_filter(m, classifier_method::cop_w, cop_w_grid, bridge, confirm, all, validation);
  choose_filter(m, classifier_method::tam, tam_grid, bridge, confirm, all, validation);
  for (classifier_method method : all_methods) {
    auto& f = filter_of(m, method);
    f.step_veto_samples = samples(opt.step_veto_s);
    f.step_gate_back_samples = samples(opt.step_gate_s);
    f.step_gate_ahead_samples = samples(opt.step_gate_ahead_s);
  }
}

// What the model was made from and how, and each method's figures on the test recordings.
void record_provenance(model& m, const training_options& opt, std::span<const recording> recordings,
                       const recording_split& split, const ann_training_result& trained,
                       const std::vector<factored>& all) {
  auto& p = m.provenance;
  p.data = opt.data;
  p.seed = opt.seed;
  p.test_fraction = opt.test_fraction;
  p.date_utc = opt.date_utc;
  p.ann_epochs = trained.epochs_run;
  p.ann_best_epoch = trained.best_epoch;
  const bool augment = opt.ann_force_augmentation.enabled() && opt.ann_force_augmentation_share > 0;
  p.ann_augmentation = ann_augmentation_record{.grf_gain_spread = opt.grf_gain_spread,
                                               .forces = opt.ann_force_augmentation,
                                               .share = augment ? opt.ann_force_augmentation_share : 0.0,
                                               .adds = augment && opt.ann_force_augmentation_adds};
  for (std::size_t r : split.train) p.train_recordings.push_back(recordings[r].name);
  for (std::size_t r : split.validation) p.validation_recordings.push_back(recordings[r].name);
  for (std::size_t r : split.test) p.test_recordings.push_back(recordings[r].name);
  if (split.test.empty()) return;
  const std::string data = "test: " + std::to_string(split.test.size()) + " held-out recordings";
  for (classifier_method method : all_methods) {
    const std::string name(method_name(method));
    p.reports.push_back(
        {.data = data, .method = name, .filtered = false, .result = score(m, method, false, all, split.test)});
    if (filter_of(m, method).enabled())
      p.reports.push_back(
          {.data = data, .method = name, .filtered = true, .result = score(m, method, true, all, split.test)});
  }
}

}  // namespace

model train_model(std::span<const recording> recordings, const training_options& opt, ann_training_result* ann) {
  const factor_params cop_w_factors = opt.cop_w_factors.value_or(opt.factors);
  const std::vector<factored> all = factor_all(recordings, opt.factors, cop_w_factors);
  const auto split = split_recordings(recordings.size(), opt.test_fraction, opt.validation_fraction, opt.seed);

  model m;
  m.factors = opt.factors;
  m.cop_w_factors = cop_w_factors;
  m.group = group_of(recordings);
  fit_thresholds(m, opt, all, split.train);

  std::vector<recording> augmented;
  const std::vector<factored> ann_train = ann_training_set(opt, all, split.train, augmented);
  const ann_training_result trained = fit_ann(m, opt, ann_train, all, split.validation);

  const double fs_hz = recordings.empty() ? 100.0 : recordings.front().header.fs_hz;
  choose_filters(m, opt, fs_hz, all, split.validation);
  record_provenance(m, opt, recordings, split, trained, all);
  if (ann) *ann = trained;
  return m;
}

evaluation_summary evaluate_model(const model& m, classifier_method method, bool filtered,
                                  std::span<const recording> recordings) {
  evaluation e;
  for (const auto& r : recordings) e.add(r, classify_recording(m, method, filtered, r));
  return e.summary();
}

}  // namespace insoled::core
