// What the pipeline learns about the wearer (the off-feet rule's standing load, the swing zeros)
// can be taken out and put into a new pipeline, as the daemon does across a restart.
#include <algorithm>

#include <gtest/gtest.h>

#include "core/classify/make_classifier.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "core/insole/sensor_layout.hpp"
#include "tests/support/synthetic_gait.hpp"

using namespace insoled;
using namespace insoled::core;

namespace {

model tam_model() {
  model m;
  m.group = "healthy";
  m.factors.contact_n = 5;
  m.factors.swing_zero_ratio = 0.3;
  m.off_feet.standing_load_n = 70;
  m.off_feet.learn_blocks = 600;
  m.off_feet.stepping_hold_n = 200;
  m.tam = {10, 10};
  return m;
}

sample_pipeline make_pipeline(const model& m) {
  return sample_pipeline(calibration{}, make_sensor_geometry(1.70), 100, m.factors,
                         make_classifier(m, classifier_method::tam, false), m.tam);
}

}  // namespace

TEST(sample_pipeline, what_it_learnt_goes_into_a_new_pipeline) {
  const model m = tam_model();
  auto rec = test::synthetic_gait(test::gait_shape{.walk_s = 12});
  for (auto& s : rec.samples)
    for (auto& f : s.force_n) f += 1.2;  // a preload the swings reveal
  auto a = make_pipeline(m);
  for (const auto& s : rec.samples) a.push_forces(s.force_n, s.t_s, false);
  const wearer_learnt l = a.learnt();
  ASSERT_GE(l.off_feet.block_means_n.size(), 10u);
  ASSERT_TRUE(l.swing_zero_n);
  for (double z : *l.swing_zero_n) EXPECT_NEAR(z, 1.2, 0.6);

  auto b = make_pipeline(m);
  EXPECT_NE(b.learnt(), l);
  b.restore(l);
  EXPECT_EQ(b.learnt(), l);
  // The restored zeros are taken off from the first sample on (without a bridge each push
  // releases its own sample).
  auto again = make_pipeline(m);
  again.restore(l);
  const double restored_grf = again.push_forces(rec.samples.front().force_n, 0, false).front().factors.grf_n;
  const double fresh_grf = make_pipeline(m).push_forces(rec.samples.front().force_n, 0, false).front().factors.grf_n;
  double zero_sum = 0;  // what the zeros take off (a reading never goes below 0)
  for (std::size_t k = 0; k < sensor_count; ++k)
    zero_sum += std::min((*l.swing_zero_n)[k], rec.samples.front().force_n[k]);
  EXPECT_GT(zero_sum, 5.0);
  EXPECT_NEAR(fresh_grf - restored_grf, zero_sum, 1e-9);
}
