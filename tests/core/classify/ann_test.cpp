#include "core/classify/ann.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/classify/ann_training.hpp"

using namespace insoled::core;

namespace {

// A constructed problem with a known answer: walking iff COP_W > 100 deg/s; GRF and the COPs
// vary as noise.
struct problem {
  Eigen::MatrixXf x;
  Eigen::VectorXf y;
};

problem make_problem(std::size_t n, unsigned seed) {
  problem p{Eigen::MatrixXf(10, static_cast<Eigen::Index>(n)), Eigen::VectorXf(static_cast<Eigen::Index>(n))};
  unsigned s = seed;
  const auto u = [&s] {
    s = s * 1664525u + 1013904223u;
    return static_cast<float>(s >> 8) / 16777216.0f;
  };
  for (Eigen::Index c = 0; c < p.x.cols(); ++c) {
    for (Eigen::Index i = 0; i < 9; ++i) p.x(i, c) = u() - 0.5f;
    p.x(0, c) = 50 + 40 * u();  // GRF, N
    const bool walk = c % 3 == 0;
    p.x(9, c) = walk ? 130 + 500 * u() : 70 * u();  // COP_W, deg/s
    p.y[c] = walk ? 1.0f : 0.0f;
  }
  return p;
}

factor_values from_column(const Eigen::MatrixXf& x, Eigen::Index c) {
  factor_values f;
  f.grf_n = x(0, c);
  f.cop_x_m = x(1, c);
  f.cop_y_m = x(2, c);
  f.cop_lx_m = x(3, c);
  f.cop_rx_m = x(4, c);
  f.cop_ly_m = x(5, c);
  f.cop_ry_m = x(6, c);
  f.cop_gradient_deg = x(7, c);
  f.cop_dot_deg_s = x(8, c);
  f.cop_w_deg_s = x(9, c);
  return f;
}

}  // namespace

TEST(ann, learns_a_separable_problem_and_normalises_by_the_largest_value) {
  const auto train = make_problem(6000, 1), val = make_problem(1500, 2), test = make_problem(1500, 3);
  ann_training_options opt;
  opt.max_epochs = 30;
  const auto r = train_ann(train.x, train.y, val.x, val.y, opt);
  ASSERT_TRUE(r.net.well_formed());
  EXPECT_FLOAT_EQ(static_cast<float>(r.net.input_scale[9]), train.x.row(9).cwiseAbs().maxCoeff());
  ann_classifier c(r.net);
  std::size_t right = 0;
  for (Eigen::Index k = 0; k < test.x.cols(); ++k)
    right += (c.classify(from_column(test.x, k)).state == state::walking) == (test.y[k] > 0.5f);
  EXPECT_GT(static_cast<double>(right) / static_cast<double>(test.x.cols()), 0.99);
  EXPECT_GE(r.best_epoch, 1u);
}

TEST(ann, training_is_reproducible_for_a_seed) {
  const auto train = make_problem(3000, 1), val = make_problem(600, 2);
  ann_training_options opt;
  opt.max_epochs = 5;
  opt.seed = 42;
  const auto a = train_ann(train.x, train.y, val.x, val.y, opt);
  const auto b = train_ann(train.x, train.y, val.x, val.y, opt);
  EXPECT_EQ(a.net.w1, b.net.w1);
  EXPECT_EQ(a.net.w2, b.net.w2);
  EXPECT_EQ(a.net.b2, b.net.b2);
  opt.seed = 43;
  const auto c = train_ann(train.x, train.y, val.x, val.y, opt);
  EXPECT_NE(a.net.w1, c.net.w1);
}

TEST(ann, streaming_single_precision_path_agrees_with_the_reference) {
  const auto train = make_problem(3000, 1);
  ann_training_options opt;
  opt.max_epochs = 3;
  const auto r = train_ann(train.x, train.y, Eigen::MatrixXf(), Eigen::VectorXf(), opt);
  ann_classifier c(r.net);
  for (Eigen::Index k = 0; k < 500; ++k) {
    const auto f = from_column(train.x, k);
    const double p = r.net.probability(f);
    const auto got = c.classify(f);
    EXPECT_NEAR(got.walking_probability, p, 1e-5);
    if (std::abs(p - 0.5) > 1e-4) {
      EXPECT_EQ(got.state == state::walking, p >= 0.5);
    }
  }
}

TEST(ann, malformed_networks_are_detected) {
  ann_network n;
  EXPECT_FALSE(n.well_formed());
  n.input_scale.fill(1);
  n.w1 = Eigen::MatrixXd::Zero(20, 10);
  n.b1 = Eigen::VectorXd::Zero(20);
  n.w2 = Eigen::VectorXd::Zero(20);
  EXPECT_TRUE(n.well_formed());
  EXPECT_DOUBLE_EQ(n.probability(factor_values{}), 0.5);
  n.input_scale[4] = 0;
  EXPECT_FALSE(n.well_formed());
}

namespace {

// The patients' hard case in small: the class lies in small changes of inputs around a large
// mean (COP_LX and COP_RX of the feet move a few millimetres about their +-0.15 m; here walking
// iff both move the same way), beside a heavy-tailed input whose largest value is far above its
// usual ones (COP_dot). Divided by their largest |value| the informative inputs are squeezed
// into a sliver of [-1, 1] (0.97..1.0), and the first layer's gradients with them.
problem make_ill_conditioned(std::size_t n, unsigned seed) {
  problem p = make_problem(n, seed);
  unsigned s = seed * 7919u + 1u;
  const auto u = [&s] {
    s = s * 1664525u + 1013904223u;
    return static_cast<float>(s >> 8) / 16777216.0f;
  };
  for (Eigen::Index c = 0; c < p.x.cols(); ++c) {
    const float dl = 0.01f * (u() - 0.5f), dr = 0.01f * (u() - 0.5f);
    p.x(3, c) = -0.15f + dl;  // COP_LX, m
    p.x(4, c) = 0.15f + dr;   // COP_RX, m
    p.y[c] = dl * dr > 0 ? 1.0f : 0.0f;
    const float spike = u() < 0.002f ? 3000.0f : 20.0f;
    p.x(8, c) = spike * (u() - 0.5f);  // COP_dot, deg/s: no information, a heavy tail
    p.x(9, c) = 200 * u();             // COP_W, deg/s: no information
  }
  return p;
}

double accuracy_of(const ann_network& net, const problem& test) {
  ann_classifier c(net);
  std::size_t right = 0;
  for (Eigen::Index k = 0; k < test.x.cols(); ++k)
    right += (c.classify(from_column(test.x, k)).state == state::walking) == (test.y[k] > 0.5f);
  return static_cast<double>(right) / static_cast<double>(test.x.cols());
}

}  // namespace

TEST(ann, standardised_training_is_stored_as_the_papers_network_and_learns_an_ill_conditioned_input) {
  const auto train = make_ill_conditioned(8000, 11), val = make_ill_conditioned(2000, 12),
             test = make_ill_conditioned(2000, 13);
  ann_training_options opt;
  opt.max_epochs = 10;
  opt.balance_classes = false;   // the loss below is the plain cross-entropy
  ASSERT_TRUE(opt.standardise);  // the default
  const auto r = train_ann(train.x, train.y, val.x, val.y, opt);

  ASSERT_TRUE(r.net.well_formed());
  // Stored as the paper's: inputs over their largest |value|, whatever the training coordinates.
  for (Eigen::Index i = 0; i < 10; ++i)
    EXPECT_FLOAT_EQ(static_cast<float>(r.net.input_scale[static_cast<std::size_t>(i)]),
                    train.x.row(i).cwiseAbs().maxCoeff());
  EXPECT_GT(accuracy_of(r.net, test), 0.97);  // the points next to the boundary are a coin toss
  // The same training in the paper's coordinates does not get off the ground (0.50 when written).
  auto paper = opt;
  paper.standardise = false;
  EXPECT_LT(accuracy_of(train_ann(train.x, train.y, val.x, val.y, paper).net, test), 0.8);
  // The folded network is the one that was trained: its own validation loss, recomputed from
  // the stored weights, is the one training reported.
  double loss = 0;
  for (Eigen::Index k = 0; k < val.x.cols(); ++k) {
    const double p = std::clamp(r.net.probability(from_column(val.x, k)), 1e-12, 1 - 1e-12);
    loss -= val.y[k] > 0.5f ? std::log(p) : std::log(1 - p);
  }
  EXPECT_NEAR(loss / static_cast<double>(val.x.cols()), r.validation_loss, 1e-4);
}

TEST(ann, the_history_has_every_epoch_and_early_stopping_keeps_the_best_of_its_criterion) {
  const auto train = make_problem(3000, 1), val = make_problem(800, 2);
  for (const auto stop : {ann_training_options::stop_on::loss, ann_training_options::stop_on::accuracy}) {
    ann_training_options opt;
    opt.max_epochs = 12;
    opt.stop = stop;
    const auto r = train_ann(train.x, train.y, val.x, val.y, opt);
    ASSERT_EQ(r.history.size(), r.epochs_run);
    ASSERT_GE(r.best_epoch, 1u);
    EXPECT_LT(r.history.back().train_loss, r.history.front().train_loss);
    std::size_t best = 0;  // the first epoch of the best score
    for (std::size_t e = 1; e < r.history.size(); ++e) {
      const auto& h = r.history[e];
      const auto& b = r.history[best];
      if (stop == ann_training_options::stop_on::loss ? h.validation_loss < b.validation_loss
                                                      : h.validation_accuracy > b.validation_accuracy)
        best = e;
    }
    EXPECT_EQ(r.best_epoch, best + 1);
    EXPECT_DOUBLE_EQ(r.validation_loss, r.history[best].validation_loss);
    EXPECT_GT(r.history[best].validation_accuracy, 0.9);
  }
}
