#include "core/classify/cop_w_ceiling.hpp"

#include <gtest/gtest.h>

#include "core/classify/training.hpp"
#include "tests/support/synthetic_gait.hpp"

using namespace insoled::core;
using insoled::test::gait_shape;
using insoled::test::synthetic_gait;

namespace {

std::vector<recording> cohort() {
  std::vector<recording> out;
  for (unsigned i = 0; i < 6; ++i) {
    gait_shape g;
    g.noise_seed = i + 1;
    g.stride_s = 1.0 + 0.05 * (i % 3);
    g.shuffle_n = 3.0 * (i % 2);
    out.push_back(synthetic_gait(g, "trial" + std::to_string(i)));
  }
  return out;
}

model trained(const std::vector<recording>& recs) {
  training_options o;
  o.ann.max_epochs = 2;
  return train_model(recs, o);
}

}  // namespace

TEST(cop_w_ceiling, is_at_least_the_score_of_any_setting_in_its_grid) {
  const auto recs = cohort();
  const model m = trained(recs);
  cop_w_ceiling_options o;
  o.factor_grid = {m.cop_w_factors, factor_params{20, 2.0, 3.0}};
  o.filter_grid = {m.cop_w_filter, post_filter_params{0.0, 5, 0, 0}};
  const auto points = cop_w_ceiling(m, recs, o);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].factors, m.cop_w_factors);
  EXPECT_EQ(points[1].factors.window_n, 20u);
  // The model's own threshold lies inside the searched range, so the oracle cannot do worse...
  const double own = evaluate_model(m, classifier_method::cop_w, true, recs).mean;
  EXPECT_GE(points[0].result.mean + 0.02, own);  // ...than the nearest grid threshold allows
  for (const auto& p : points) {
    EXPECT_GT(p.threshold_deg_s, 0);
    EXPECT_GE(p.result.mean, 0.5);
    EXPECT_LE(p.result.mean, 1.0);
  }
}

TEST(cop_w_ceiling, best_point_reproduces_its_figures) {
  const auto recs = cohort();
  const model m = trained(recs);
  cop_w_ceiling_options o;
  o.factor_grid = {m.cop_w_factors};
  o.filter_grid = {post_filter_params{}, post_filter_params{0.0, 3, 60, 10}};
  const auto p = cop_w_ceiling(m, recs, o).at(0);
  model again = m;
  again.cop_w_factors = p.factors;
  again.cop_w_threshold_deg_s = p.threshold_deg_s;
  again.cop_w_filter = p.filter;
  const auto s = evaluate_model(again, classifier_method::cop_w, true, recs);
  EXPECT_DOUBLE_EQ(s.mean, p.result.mean);
  EXPECT_EQ(s.standing_samples, p.result.standing_samples);
}

TEST(cop_w_ceiling, a_finer_threshold_grid_never_scores_lower) {
  const auto recs = cohort();
  const model m = trained(recs);
  cop_w_ceiling_options coarse;
  coarse.factor_grid = {m.cop_w_factors};
  coarse.filter_grid = {post_filter_params{}};
  coarse.coarse_ratio = 1.5;
  coarse.fine_ratio = 1.4;
  cop_w_ceiling_options fine = coarse;
  fine.fine_ratio = 1.02;
  EXPECT_GE(cop_w_ceiling(m, recs, fine)[0].result.mean, cop_w_ceiling(m, recs, coarse)[0].result.mean);
}
