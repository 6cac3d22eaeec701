#include "core/classify/ann_training.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "core/base/seeded_rng.hpp"

namespace insoled::core {

namespace {

using matrix = Eigen::MatrixXf;
using vector = Eigen::VectorXf;
using row = Eigen::RowVectorXf;

struct params {
  matrix w1;  // hidden x inputs
  vector b1;
  vector w2;
  float b2 = 0;
};

// Adam moment estimates for one parameter block.
struct adam_state {
  params m, v;
};

float clamp_logit(float z) { return std::clamp(z, -30.0f, 30.0f); }

// The cross-entropy of one sample whose clamped logit is `zz`:
// -log sigmoid(zz) = log(1 + e^-zz) when walking, -log(1 - sigmoid(zz)) = log(1 + e^zz) when not.
float cross_entropy(float zz, bool walking) { return walking ? std::log1p(std::exp(-zz)) : std::log1p(std::exp(zz)); }

// Weighted cross-entropy of `x` (already in training coordinates) under `p`, in chunks, and the
// mean of the two per-state accuracies (walking iff z >= 0; a state without samples is left out).
struct scored {
  double loss = 0;
  double accuracy = 0;
};

scored score_of(const params& p, const matrix& x, const vector& y, float w0, float w1) {
  double total = 0, weight = 0;
  double right[2] = {0, 0}, count[2] = {0, 0};
  const Eigen::Index chunk = 8192;
  for (Eigen::Index c = 0; c < x.cols(); c += chunk) {
    const Eigen::Index n = std::min(chunk, x.cols() - c);
    const matrix h = ((p.w1 * x.middleCols(c, n)).colwise() + p.b1).array().tanh().matrix();
    const row z = (p.w2.transpose() * h).array() + p.b2;
    for (Eigen::Index k = 0; k < n; ++k) {
      const float zz = clamp_logit(z[k]);
      const float yk = y[c + k];
      const bool walking = yk > 0.5f;
      const float w = walking ? w1 : w0;
      total += w * cross_entropy(zz, walking);
      weight += w;
      count[walking] += 1;
      right[walking] += (z[k] >= 0) == walking;
    }
  }
  scored out;
  out.loss = weight > 0 ? total / weight : 0;
  double sum = 0;
  int states = 0;
  for (int k = 0; k < 2; ++k)
    if (count[k] > 0) {
      sum += right[k] / count[k];
      ++states;
    }
  out.accuracy = states ? sum / states : 0;
  return out;
}

template <typename M>
void adam_step(M& param, M& m, M& v, const M& g, float lr, float b1t, float b2t) {
  constexpr float beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f;
  m = beta1 * m + (1 - beta1) * g;
  v = beta2 * v + (1 - beta2) * g.cwiseProduct(g);
  param.array() -= lr * (m.array() / (1 - b1t)) / ((v.array() / (1 - b2t)).sqrt() + eps);
}

}  // namespace

ann_training_result train_ann(const matrix& train_x, const vector& train_y, const matrix& val_x, const vector& val_y,
                              const ann_training_options& opt) {
  assert(train_x.rows() == static_cast<Eigen::Index>(ann_input_count));
  assert(train_x.cols() == train_y.size() && train_x.cols() > 0);
  assert(val_x.cols() == 0 || val_x.rows() == train_x.rows());
  const auto n_in = static_cast<Eigen::Index>(ann_input_count);
  const auto n_hid = static_cast<Eigen::Index>(ann_hidden_count);

  ann_training_result result;
  // Normalisation: divide by the largest |value| of each input (METHOD.md section 3). Training
  // runs in coordinates u = (x - shift) / spread: the paper's (shift 0, spread = that scale) or,
  // with `standardise`, each input's mean and SD; the network is folded back into the paper's
  // coordinates at the end.
  vector scale = train_x.cwiseAbs().rowwise().maxCoeff();
  for (Eigen::Index i = 0; i < n_in; ++i)
    if (!(scale[i] > 0)) scale[i] = 1;
  vector shift = vector::Zero(n_in), spread = scale;
  if (opt.standardise) {
    const Eigen::VectorXd mean = train_x.cast<double>().rowwise().mean();
    for (Eigen::Index i = 0; i < n_in; ++i) {
      const double var = (train_x.row(i).cast<double>().array() - mean[i]).square().mean();
      shift[i] = static_cast<float>(mean[i]);
      spread[i] = var > 0 ? static_cast<float>(std::sqrt(var)) : 1.0f;
    }
  }
  const vector inv = spread.cwiseInverse();
  // Into training coordinates (without `standardise` the shift is 0, and x - 0 is x exactly).
  const auto to_training = [&](const matrix& raw) { return matrix(inv.asDiagonal() * (raw.colwise() - shift)); };
  const matrix x = to_training(train_x);
  const matrix vx = val_x.cols() ? to_training(val_x) : matrix();

  const double n_walk = train_y.sum();
  const double n_all = static_cast<double>(train_y.size());
  float w0 = 1, w1 = 1;
  if (opt.balance_classes && n_walk > 0 && n_walk < n_all) {
    w1 = static_cast<float>(n_all / (2 * n_walk));
    w0 = static_cast<float>(n_all / (2 * (n_all - n_walk)));
  }

  // Glorot-uniform initialisation.
  seeded_rng gen(opt.seed);  // the same numbers with every standard library
  params p{matrix(n_hid, n_in), vector::Zero(n_hid), vector(n_hid), 0};
  const double a1 = std::sqrt(6.0 / static_cast<double>(n_in + n_hid));
  const double a2 = std::sqrt(6.0 / static_cast<double>(n_hid + 1));
  for (Eigen::Index j = 0; j < n_hid; ++j)
    for (Eigen::Index i = 0; i < n_in; ++i) p.w1(j, i) = static_cast<float>((2 * gen.uniform() - 1) * a1);
  for (Eigen::Index j = 0; j < n_hid; ++j) p.w2[j] = static_cast<float>((2 * gen.uniform() - 1) * a2);
  adam_state st{{matrix::Zero(n_hid, n_in), vector::Zero(n_hid), vector::Zero(n_hid), 0},
                {matrix::Zero(n_hid, n_in), vector::Zero(n_hid), vector::Zero(n_hid), 0}};
  float mb2 = 0, vb2 = 0;

  std::vector<Eigen::Index> order(static_cast<std::size_t>(x.cols()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  const auto batch = static_cast<Eigen::Index>(std::max<std::size_t>(opt.batch_size, 1));
  matrix xb(n_in, batch);
  vector yb(batch), wb(batch);
  float lr = static_cast<float>(opt.learning_rate);
  float b1t = 1, b2t = 1;
  const auto l2 = static_cast<float>(opt.l2);
  params best = p;
  double best_loss = std::numeric_limits<double>::infinity();
  double best_score = -std::numeric_limits<double>::infinity();  // the criterion's, higher is better
  std::size_t since_best = 0;

  const auto batches_per_pass = static_cast<std::size_t>((x.cols() + batch - 1) / batch);
  const std::size_t passes = std::max<std::size_t>(
      1, (opt.min_batches_per_epoch + batches_per_pass - 1) / std::max<std::size_t>(batches_per_pass, 1));
  for (std::size_t epoch = 1; epoch <= opt.max_epochs; ++epoch) {
    ann_epoch record;
    record.learning_rate = lr;
    double epoch_loss = 0, epoch_weight = 0;
    for (std::size_t pass = 0; pass < passes; ++pass) {
      for (std::size_t k = order.size(); k > 1; --k)  // Fisher-Yates with our own generator
        std::swap(order[k - 1], order[gen.next_u64() % k]);
      for (Eigen::Index start = 0; start < x.cols(); start += batch) {
        const Eigen::Index n = std::min(batch, x.cols() - start);
        for (Eigen::Index k = 0; k < n; ++k) {
          const Eigen::Index c = order[static_cast<std::size_t>(start + k)];
          xb.col(k) = x.col(c);
          yb[k] = train_y[c];
          wb[k] = train_y[c] > 0.5f ? w1 : w0;
        }
        const auto xn = xb.leftCols(n);
        const matrix h = ((p.w1 * xn).colwise() + p.b1).array().tanh().matrix();
        const row z = (p.w2.transpose() * h).array() + p.b2;
        row dz(n);  // d loss / d z of the mean weighted cross-entropy
        float wsum = 0;
        for (Eigen::Index k = 0; k < n; ++k) wsum += wb[k];
        for (Eigen::Index k = 0; k < n; ++k) {
          const float zz = clamp_logit(z[k]);
          const float prob = 1.0f / (1.0f + std::exp(-zz));
          dz[k] = wb[k] * (prob - yb[k]) / wsum;
          epoch_loss += wb[k] * cross_entropy(zz, yb[k] > 0.5f);
        }
        epoch_weight += wsum;
        vector g_w2 = h * dz.transpose();
        const float g_b2 = dz.sum();
        const matrix dh = ((p.w2 * dz).array() * (1 - h.array().square())).matrix();
        matrix g_w1 = dh * xn.transpose();
        if (l2 > 0) {
          g_w1 += l2 * p.w1;
          g_w2 += l2 * p.w2;
        }
        const vector g_b1 = dh.rowwise().sum();
        b1t *= 0.9f;
        b2t *= 0.999f;
        adam_step(p.w1, st.m.w1, st.v.w1, g_w1, lr, b1t, b2t);
        adam_step(p.b1, st.m.b1, st.v.b1, g_b1, lr, b1t, b2t);
        adam_step(p.w2, st.m.w2, st.v.w2, g_w2, lr, b1t, b2t);
        mb2 = 0.9f * mb2 + 0.1f * g_b2;
        vb2 = 0.999f * vb2 + 0.001f * g_b2 * g_b2;
        p.b2 -= lr * (mb2 / (1 - b1t)) / (std::sqrt(vb2 / (1 - b2t)) + 1e-8f);
      }
    }
    result.epochs_run = epoch;
    record.train_loss = epoch_weight > 0 ? epoch_loss / epoch_weight : 0;
    if (vx.cols() == 0) {
      result.history.push_back(record);
      continue;
    }
    const scored v = score_of(p, vx, val_y, w0, w1);
    record.validation_loss = v.loss;
    record.validation_accuracy = v.accuracy;
    result.history.push_back(record);
    const double criterion = opt.stop == ann_training_options::stop_on::loss ? -v.loss : v.accuracy;
    if (criterion > best_score) {
      best_score = criterion;
      best_loss = v.loss;
      best = p;
      result.best_epoch = epoch;
      since_best = 0;
    } else {
      if (opt.halve_learning_rate) lr *= 0.5f;
      if (++since_best >= opt.patience) break;
    }
  }
  if (vx.cols() == 0) best = p;
  result.train_loss = score_of(best, x, train_y, w0, w1).loss;
  result.validation_loss = vx.cols() ? best_loss : 0;

  ann_network& net = result.net;
  for (std::size_t i = 0; i < ann_input_count; ++i) net.input_scale[i] = scale[static_cast<Eigen::Index>(i)];
  // Back to the paper's coordinates x / scale: W u + b with u = (x - shift) / spread is
  // W diag(scale / spread) (x / scale) + b - W (shift / spread). Exact (factors of 1, shift 0)
  // without `standardise`.
  net.w1 = best.w1.cast<double>();
  net.b1 = best.b1.cast<double>();
  if (opt.standardise) {
    const Eigen::VectorXd sp = spread.cast<double>();
    net.b1 -= net.w1 * shift.cast<double>().cwiseQuotient(sp);
    net.w1 = net.w1 * scale.cast<double>().cwiseQuotient(sp).asDiagonal();
  }
  net.w2 = best.w2.cast<double>();
  net.b2 = best.b2;
  return result;
}

}  // namespace insoled::core
