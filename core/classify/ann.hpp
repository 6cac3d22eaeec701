#pragma once
// The ANN of METHOD.md section 3: the ten factors of ann_inputs, each divided by its largest
// absolute value in the training data, one hidden layer of 20 tanh nodes, a logistic output that
// is the probability of walking (walking iff >= 0.5).
//
// Hidden activation: tanh (the paper does not say; tanh is zero-centred, which suits the signed
// normalised inputs, and is a rescaled logistic, so nothing is lost against a sigmoid layer).

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "core/classify/classifier.hpp"

namespace insoled::core {

inline constexpr std::size_t ann_hidden_count = 20;

struct ann_network {
  // Largest |value| of each input in the training data; inputs are divided by it. All > 0.
  std::array<double, ann_input_count> input_scale{};
  Eigen::MatrixXd w1;  // hidden x inputs (20 x 10), w_ij of eq. 16 is w1(j, i)
  Eigen::VectorXd b1;  // 20 hidden biases
  Eigen::VectorXd w2;  // 20 output weights, v_j of eq. 16
  double b2 = 0;       // output bias

  // True when the shapes are 20 x 10, 20, 20 and every scale is > 0 (a loaded file may not be).
  bool well_formed() const;
  // Walking probability of one sample, in double precision (the reference path).
  double probability(const factor_values& f) const;
};

// The streaming ANN: normalisation folded into the first layer, single precision, fixed sizes,
// vectorised tanh. Agrees with ann_network::probability to about 1e-6.
class ann_classifier final : public classifier {
 public:
  // REQUIRES: net.well_formed().
  explicit ann_classifier(const ann_network& net);
  classification classify(const factor_values& f) override;
  void reset() override {}
  std::string_view name() const override { return "ann"; }

 private:
  Eigen::Matrix<float, ann_hidden_count, ann_input_count> w1_;  // already divided by input_scale
  Eigen::Matrix<float, ann_hidden_count, 1> b1_;
  Eigen::Matrix<float, ann_hidden_count, 1> w2_;
  float b2_ = 0;
};

}  // namespace insoled::core
