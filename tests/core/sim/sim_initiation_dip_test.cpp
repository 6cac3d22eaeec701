// measurement_params::initiation_dip_share: an insole that reads low in a walk's first strides.
#include <algorithm>

#include <gtest/gtest.h>

#include "tests/core/sim/simulator_fixture.hpp"

using namespace insoled;
using namespace insoled::test;

namespace {

// Per trial: the lowest 1 s mean of the force sum over windows that end in walking within the
// first 4 s of the walk, as a share of the trial's median standing sum before the walk.
std::vector<double> initiation_dips(const std::vector<sim_trial_data>& data) {
  std::vector<double> out;
  for (const auto& d : data) {
    std::vector<double> grf, standing;
    std::size_t walk_start = 0;
    for (std::size_t i = 0; i < d.samples.size(); ++i) {
      double sum = 0;
      for (double f : d.samples[i].force_n) sum += f;
      grf.push_back(sum);
      if (d.samples[i].state == 0 && walk_start == 0) standing.push_back(sum);
      if (d.samples[i].state == 1 && walk_start == 0) walk_start = i;
    }
    const double stand_n = quantile(standing, 0.5);
    double lowest = 1e9;
    for (std::size_t end = walk_start + 100; end < std::min(grf.size(), walk_start + 400); ++end) {
      double s = 0;
      for (std::size_t k = end - 100; k < end; ++k) s += grf[k];
      lowest = std::min(lowest, s / 100 / stand_n);
    }
    out.push_back(lowest);
  }
  return out;
}

}  // namespace

TEST(sim_initiation_dip, the_first_strides_read_down_to_the_set_share_of_standing) {
  auto m = core::clean_insole();
  m.initiation_dip_share = 0.4;
  for (const auto g : {core::sim_group::healthy, core::sim_group::patient}) {
    const auto plain = initiation_dips(simulate_cohort(g, 4, 3));
    const auto dipped = initiation_dips(simulate_cohort(g, 4, 3, m));
    // Without the setting a walk's first strides carry most of the standing load ...
    EXPECT_GT(quantile(plain, 0.5), 0.6);
    // ... with it, about 40 % of it.
    EXPECT_NEAR(quantile(dipped, 0.5), 0.4, 0.07);
  }
}

TEST(sim_initiation_dip, only_the_first_strides_change) {
  auto m = core::clean_insole();
  m.initiation_dip_share = 0.4;
  const auto a = simulate_cohort(core::sim_group::healthy, 2, 2);
  const auto b = simulate_cohort(core::sim_group::healthy, 2, 2, m);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    const auto& sa = a[t].samples;
    const auto& sb = b[t].samples;
    ASSERT_EQ(sa.size(), sb.size());
    std::size_t walk_start = 0, walk_end = 0;
    for (std::size_t i = 0; i < sa.size(); ++i)
      if (sa[i].state == 1) (walk_start == 0 ? walk_start : walk_end) = i;
    ASSERT_GT(walk_end, walk_start + 400);  // a 5 m walk takes more than 4 s
    std::size_t changed = 0;
    for (std::size_t i = 0; i < sa.size(); ++i) {
      if (i + 10 < walk_start || i > walk_start + 400) {
        EXPECT_EQ(sa[i].adc, sb[i].adc) << t << " " << i;
      }
      changed += sa[i].adc != sb[i].adc;
    }
    EXPECT_GT(changed, 200u);
  }
}
