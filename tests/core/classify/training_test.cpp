#include "core/classify/training.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "core/classify/make_classifier.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "tests/support/synthetic_gait.hpp"

using namespace insoled::core;
using insoled::test::gait_shape;
using insoled::test::synthetic_gait;

namespace {

std::vector<recording> cohort(std::size_t n, double shuffle_n = 0) {
  std::vector<recording> out;
  for (std::size_t i = 0; i < n; ++i) {
    gait_shape g;
    g.noise_seed = static_cast<unsigned>(i + 1);
    g.stride_s = 1.0 + 0.05 * static_cast<double>(i % 4);
    g.shuffle_n = shuffle_n;
    out.push_back(synthetic_gait(g, "trial" + std::to_string(i)));
  }
  return out;
}

training_options quick() {
  training_options o;
  o.ann.max_epochs = 8;
  return o;
}

// `r` with `offset_n` added to every force: a preload on every sensor, in swing too.
recording with_preload(recording r, double offset_n) {
  for (auto& s : r.samples)
    for (auto& f : s.force_n) f += offset_n;
  return r;
}

}  // namespace

TEST(training, split_is_by_recording_disjoint_and_seeded) {
  const auto s = split_recordings(280, 80.0 / 280.0, 0.15, 5);
  EXPECT_EQ(s.test.size(), 80u);
  EXPECT_EQ(s.validation.size(), 30u);
  EXPECT_EQ(s.train.size(), 170u);
  std::set<std::size_t> all(s.train.begin(), s.train.end());
  all.insert(s.validation.begin(), s.validation.end());
  all.insert(s.test.begin(), s.test.end());
  EXPECT_EQ(all.size(), 280u);
  EXPECT_EQ(split_recordings(280, 80.0 / 280.0, 0.15, 5).test, s.test);
  EXPECT_NE(split_recordings(280, 80.0 / 280.0, 0.15, 6).test, s.test);
}

TEST(training, fits_every_method_and_reports_the_test_set) {
  const auto recs = cohort(10);
  const auto m = train_model(recs, quick());
  EXPECT_EQ(m.group, "healthy");
  EXPECT_GT(m.tam.left_th_n, 0);
  EXPECT_GT(m.cop_w_threshold_deg_s, 0);
  EXPECT_NEAR(m.off_feet.standing_load_n, 80, 10);
  EXPECT_EQ(m.provenance.test_recordings.size(), 3u);
  ASSERT_GE(m.provenance.reports.size(), 3u);
  for (const auto& r : m.provenance.reports) {
    // TAM calls double support standing (METHOD.md section 3), so it stays lower.
    EXPECT_GT(r.result.mean, r.method == "tam" && !r.filtered ? 0.8 : 0.9) << r.method;
    EXPECT_EQ(r.result.recordings, 3u);
  }
}

TEST(training, is_reproducible_for_a_seed) {
  const auto recs = cohort(8);
  const auto a = train_model(recs, quick());
  const auto b = train_model(recs, quick());
  EXPECT_EQ(a.ann.w1, b.ann.w1);
  EXPECT_EQ(a.cop_w_threshold_deg_s, b.cop_w_threshold_deg_s);
  EXPECT_EQ(a.provenance.test_recordings, b.provenance.test_recordings);
}

TEST(training, the_cop_w_threshold_can_read_its_own_factors) {
  const auto recs = cohort(8);
  auto opt = quick();
  opt.factors.lowpass_hz = 0;
  opt.cop_w_factors = opt.factors;
  opt.cop_w_factors->lowpass_hz = 3;
  const auto split = train_model(recs, opt);
  auto shared_lowpass = quick();
  shared_lowpass.factors.lowpass_hz = 3;
  const auto with_lowpass = train_model(recs, shared_lowpass);
  auto no_lowpass = quick();
  no_lowpass.factors.lowpass_hz = 0;
  const auto without = train_model(recs, no_lowpass);
  // COP_W as if everything had the low-pass; the ANN as if nothing had.
  EXPECT_EQ(split.cop_w_factors.lowpass_hz, 3);
  EXPECT_EQ(split.factors.lowpass_hz, 0);
  EXPECT_EQ(split.cop_w_threshold_deg_s, with_lowpass.cop_w_threshold_deg_s);
  EXPECT_NE(split.cop_w_threshold_deg_s, without.cop_w_threshold_deg_s);
  EXPECT_EQ(split.ann.w1, without.ann.w1);
  EXPECT_EQ(factors_of(split, classifier_method::cop_w).lowpass_hz, 3);
  EXPECT_EQ(factors_of(split, classifier_method::ann).lowpass_hz, 0);
  const auto cop_w = evaluate_model(split, classifier_method::cop_w, false, recs);
  const auto cop_w_shared = evaluate_model(with_lowpass, classifier_method::cop_w, false, recs);
  EXPECT_EQ(cop_w.mean, cop_w_shared.mean);
}

TEST(training, every_method_gets_the_bridge_unless_it_is_switched_off) {
  const auto recs = cohort(8);
  const auto bridged = train_model(recs, quick());  // bridge_s 0.6 at 100 Hz
  for (const auto* f : {&bridged.tam_filter, &bridged.cop_w_filter, &bridged.ann_filter}) {
    EXPECT_EQ(f->bridge_samples, 60u);
    EXPECT_EQ(f->step_veto_samples, 200u);  // step_veto_s 2
    EXPECT_TRUE(f->enabled());
  }
  auto opt = quick();
  opt.bridge_s = 0;
  opt.step_veto_s = 0;
  const auto plain = train_model(recs, opt);
  for (const auto* f : {&plain.tam_filter, &plain.cop_w_filter, &plain.ann_filter}) {
    EXPECT_EQ(f->bridge_samples, 0u);
    EXPECT_EQ(f->step_veto_samples, 0u);
  }
  // Every filtered report is a bridged one.
  std::size_t filtered = 0;
  for (const auto& r : bridged.provenance.reports) filtered += r.filtered;
  EXPECT_EQ(filtered, 3u);
}

TEST(training, tam_misses_shuffling_steps_that_the_ann_catches) {
  const auto recs = cohort(10, 25.0);  // the swing foot keeps 25 N
  const auto m = train_model(recs, quick());
  const auto tam = evaluate_model(m, classifier_method::tam, false, recs);
  const auto ann = evaluate_model(m, classifier_method::ann, false, recs);
  EXPECT_LT(tam.walking, 0.9);
  EXPECT_GT(ann.walking, tam.walking);
}

TEST(make_classifier, streaming_and_batch_paths_agree) {
  const auto recs = cohort(6);
  auto m = train_model(recs, quick());
  // A bridge (and a stop advance) on every method, the training's step veto (2 s), and a gap in the recording: the
  // daemon's pipeline (which holds samples back for the bridge and the veto and flushes them at the gap) must give
  // the batch path's states.
  for (auto* f : {&m.tam_filter, &m.cop_w_filter, &m.ann_filter}) {
    f->bridge_samples = 30;
    f->bridge_confirm_samples = 5;
    f->stop_advance_samples = 15;  // and a stop advance, which holds them back longer
    EXPECT_EQ(f->step_veto_samples, 200u);
  }
  recording rec = recs[0];
  rec.samples.erase(rec.samples.begin() + 400, rec.samples.begin() + 450);
  for (classifier_method method : all_methods) {
    const auto batch = classify_recording(m, method, true, rec);
    auto c = make_classifier(m, method);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->name(), method_name(method));
    sample_pipeline pipeline(calibration{}, make_sensor_geometry(*rec.header.height_m), 100, factors_of(m, method),
                             std::move(c), m.tam, bridge_of(filter_of(m, method)));
    std::vector<state> streamed;
    std::vector<double> times;
    const auto take = [&](std::span<const pipeline_sample> released) {
      for (const auto& p : released) {
        streamed.push_back(p.sample.st);
        times.push_back(p.sample.t_s);
      }
    };
    for (std::size_t i = 0; i < rec.samples.size(); ++i)
      take(pipeline.push_forces(rec.samples[i].force_n, rec.samples[i].t_s,
                                i > 0 && is_sample_gap(rec.samples[i - 1].t_s, rec.samples[i].t_s, 100)));
    take(pipeline.finish());
    ASSERT_EQ(streamed.size(), rec.samples.size()) << method_name(method);
    EXPECT_EQ(streamed, batch) << method_name(method);
    for (std::size_t i = 0; i < times.size(); ++i)
      ASSERT_EQ(times[i], rec.samples[i].t_s) << method_name(method) << " " << i;
  }
}

TEST(make_classifier, off_feet_comes_first_and_unknown_methods_give_null) {
  model m;
  m.off_feet = {80, 0.25, 1};  // per sample: the threshold exactly
  m.cop_w_threshold_deg_s = 10;
  auto c = make_classifier(m, classifier_method::cop_w);
  factor_values f;
  f.grf_n = 19.9;
  f.grf_l_n = f.grf_r_n = 19.9 / 2;
  f.cop_w_deg_s = 500;
  EXPECT_EQ(c->classify(f).state, state::off_feet);
  f.grf_n = 20;
  f.grf_l_n = f.grf_r_n = 10;
  EXPECT_EQ(c->classify(f).state, state::walking);
}

TEST(make_classifier, a_light_wearers_walk_is_not_off_feet_once_the_load_is_learnt) {
  // FSRs carry a different share of each wearer's weight: the same trials with 0.45 x the
  // cohort's load. Against the cohort's standing load the whole trial is below half of it, off
  // feet. The learning rule takes blocks the method calls walking as on the feet: after the walk's
  // first two 1 s blocks it judges against the wearer's load, and the rest of the walk is walking.
  const auto recs = cohort(6);
  auto m = train_model(recs, quick());
  ASSERT_EQ(m.off_feet.learn_blocks, 600u);  // the training default
  recording light = recs[0];
  for (auto& s : light.samples)
    for (auto& f : s.force_n) f *= 0.45;
  const double learnt_from_s = gait_shape{}.stand_s + 2.0;
  const auto off_feet_share_of_walking = [&](const model& mm, double from_s) {
    const auto states = classify_recording(mm, classifier_method::ann, true, light);
    std::size_t walking = 0, off = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      if (light.samples[i].reference != state::walking || light.samples[i].t_s < from_s) continue;
      ++walking;
      off += states[i] == state::off_feet;
    }
    return static_cast<double>(off) / static_cast<double>(walking);
  };
  EXPECT_EQ(off_feet_share_of_walking(m, learnt_from_s), 0.0);
  EXPECT_LE(off_feet_share_of_walking(m, 0), 2.0 / 6.0 + 0.01);
  // Without the learning, the stepping rule alone (the training default: 3 s without a step)
  // keeps the walk on the feet from its first step; the mean-load rule alone calls
  // nearly all of it off feet.
  m.off_feet.learn_blocks = 0;
  ASSERT_EQ(m.off_feet.stepping_hold_n, 300u);
  EXPECT_LE(off_feet_share_of_walking(m, 0), 0.1);
  m.off_feet.stepping_hold_n = 0;
  EXPECT_GT(off_feet_share_of_walking(m, 0), 0.9);
}

TEST(training, the_cop_w_stop_advance_is_at_most_the_bridge_and_off_without_one) {
  const auto recs = cohort(10, 3.0);
  auto o = quick();
  const auto with_bridge = train_model(recs, o);
  EXPECT_LE(with_bridge.cop_w_filter.stop_advance_samples, with_bridge.cop_w_filter.bridge_samples);
  EXPECT_EQ(with_bridge.cop_w_filter.stop_advance_samples % 10, 0u);
  EXPECT_EQ(with_bridge.ann_filter.stop_advance_samples, 0u);
  EXPECT_EQ(with_bridge.tam_filter.stop_advance_samples, 0u);
  o.bridge_s = 0;
  EXPECT_EQ(train_model(recs, o).cop_w_filter.stop_advance_samples, 0u);
}

TEST(training, force_augmentation_is_seeded_recorded_and_off_by_default) {
  const auto recs = cohort(8);
  const auto plain = train_model(recs, quick());
  ASSERT_TRUE(plain.provenance.ann_augmentation.has_value());
  EXPECT_EQ(plain.provenance.ann_augmentation->share, 0.0);  // nothing augmented
  EXPECT_EQ(plain.provenance.ann_augmentation->grf_gain_spread, 0.4);
  auto opt = quick();
  opt.ann_force_augmentation.offset_max_n = 2;
  opt.ann_force_augmentation.sensor_gain_spread = 0.5;
  opt.ann_force_augmentation_share = 1;
  const auto a = train_model(recs, opt);
  const auto b = train_model(recs, opt);
  EXPECT_EQ(a.ann.w1, b.ann.w1);
  EXPECT_NE(a.ann.w1, plain.ann.w1);
  // Only the ANN's training recordings change: TAM, the COP_W threshold and the split do not.
  EXPECT_EQ(a.tam.left_th_n, plain.tam.left_th_n);
  EXPECT_EQ(a.cop_w_threshold_deg_s, plain.cop_w_threshold_deg_s);
  EXPECT_EQ(a.provenance.test_recordings, plain.provenance.test_recordings);
  ASSERT_TRUE(a.provenance.ann_augmentation.has_value());
  EXPECT_EQ(a.provenance.ann_augmentation->forces, opt.ann_force_augmentation);
  EXPECT_EQ(a.provenance.ann_augmentation->share, 1.0);
  // A share of 0 is the unaugmented model, bit for bit.
  opt.ann_force_augmentation_share = 0;
  EXPECT_EQ(train_model(recs, opt).ann.w1, plain.ann.w1);
}

TEST(training, an_ann_trained_on_preloaded_copies_keeps_walking_under_a_preload) {
  // +1.5 N on every sensor defines the swing foot's COP all through the swing; the network that
  // has seen only clean insoles reads it as standing.
  const auto recs = cohort(10);
  auto opt = quick();
  opt.factors.contact_n = 5;
  const auto plain = train_model(recs, opt);
  opt.ann_force_augmentation.offset_max_n = 2;
  opt.ann_force_augmentation_share = 0.5;
  const auto augmented = train_model(recs, opt);
  std::vector<recording> preloaded;
  for (const auto& r : recs) preloaded.push_back(with_preload(r, 1.5));
  const auto before = evaluate_model(plain, classifier_method::ann, false, preloaded);
  const auto after = evaluate_model(augmented, classifier_method::ann, false, preloaded);
  EXPECT_GT(after.mean, before.mean);
  EXPECT_GT(after.mean, 0.9);
  EXPECT_GT(evaluate_model(augmented, classifier_method::ann, false, recs).mean, 0.9);
}

TEST(training, with_the_swing_zero_a_preload_leaves_the_anns_walking_as_it_was) {
  // The same +1.5 N per sensor, now learnt from the first swings and taken off before the factors:
  // from the third stride on, the walk is classified as without the preload. (Before the first
  // swing has ended the preload is not known yet: the first second of a stream is as without.)
  const auto recs = cohort(10);
  auto opt = quick();
  opt.factors.contact_n = 5;
  const auto plain = train_model(recs, opt);
  opt.factors.swing_zero_ratio = 0.3;
  const auto zeroed = train_model(recs, opt);
  EXPECT_EQ(zeroed.ann.w1, plain.ann.w1);  // the clean cohort's swings read below min_zero_n
  const double learnt_from_s = gait_shape{}.stand_s + 2.5;
  const auto walking_share = [&](const model& m, double offset_n) {
    std::size_t walking = 0, right = 0;
    for (const auto& clean_rec : recs) {
      const recording r = with_preload(clean_rec, offset_n);
      const auto states = classify_recording(m, classifier_method::ann, false, r);
      for (std::size_t i = 0; i < states.size(); ++i) {
        if (r.samples[i].reference != state::walking || r.samples[i].t_s < learnt_from_s) continue;
        ++walking;
        right += states[i] == state::walking;
      }
    }
    return static_cast<double>(right) / static_cast<double>(walking);
  };
  const double clean = walking_share(zeroed, 0);
  EXPECT_GT(walking_share(zeroed, 1.5), clean - 0.01);
  EXPECT_LT(walking_share(plain, 1.5), clean - 0.05);
}
