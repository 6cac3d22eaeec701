#include "core/classify/garson.hpp"

#include <gtest/gtest.h>

using namespace insoled::core;

TEST(garson, hand_set_network_gives_the_hand_computed_importance) {
  ann_network n;
  n.input_scale.fill(1);
  n.w1 = Eigen::MatrixXd::Zero(20, 10);
  n.b1 = Eigen::VectorXd::Zero(20);
  n.w2 = Eigen::VectorXd::Zero(20);
  // Node 0: inputs 0 and 1 equally (r = 0.5, 0.5); node 1: inputs 1 and 2 as 3 : 1 (0.75, 0.25).
  n.w1(0, 0) = 1;
  n.w1(0, 1) = -1;
  n.w2[0] = -2;
  n.w1(1, 1) = 3;
  n.w1(1, 2) = -1;
  n.w2[1] = 0.5;
  // Node 2 has input weights but no output weight: it adds nothing.
  n.w1(2, 9) = 5;
  const auto ri = garson_importance(n);
  EXPECT_DOUBLE_EQ(ri[0], 0.25);
  EXPECT_DOUBLE_EQ(ri[1], 0.625);
  EXPECT_DOUBLE_EQ(ri[2], 0.125);
  double sum = 0;
  for (double v : ri) sum += v;
  EXPECT_DOUBLE_EQ(sum, 1.0);
  EXPECT_EQ(ri[9], 0.0);
}
