#include "core/classify/ann.hpp"

#include <cassert>
#include <cmath>

namespace insoled::core {

bool ann_network::well_formed() const {
  for (double s : input_scale)
    if (!(s > 0) || !std::isfinite(s)) return false;
  return w1.rows() == ann_hidden_count && w1.cols() == ann_input_count && b1.size() == ann_hidden_count &&
         w2.size() == ann_hidden_count;
}

double ann_network::probability(const factor_values& f) const {
  const auto in = ann_inputs(f);
  Eigen::VectorXd x(ann_input_count);
  for (std::size_t i = 0; i < ann_input_count; ++i) x[i] = in[i] / input_scale[i];
  const Eigen::VectorXd h = (w1 * x + b1).array().tanh().matrix();
  return 1.0 / (1.0 + std::exp(-(w2.dot(h) + b2)));
}

ann_classifier::ann_classifier(const ann_network& net) {
  assert(net.well_formed());
  for (std::size_t i = 0; i < ann_input_count; ++i) w1_.col(i) = (net.w1.col(i) / net.input_scale[i]).cast<float>();
  b1_ = net.b1.cast<float>();
  w2_ = net.w2.cast<float>();
  b2_ = static_cast<float>(net.b2);
}

classification ann_classifier::classify(const factor_values& f) {
  const auto in = ann_inputs(f);
  Eigen::Matrix<float, ann_input_count, 1> x;
  for (std::size_t i = 0; i < ann_input_count; ++i) x[i] = static_cast<float>(in[i]);
  const Eigen::Matrix<float, ann_hidden_count, 1> h = (w1_ * x + b1_).array().tanh().matrix();
  const float z = w2_.dot(h) + b2_;
  const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(z)));
  return {z >= 0 ? state::walking : state::standing, p};
}

}  // namespace insoled::core
