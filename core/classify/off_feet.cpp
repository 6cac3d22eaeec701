#include "core/classify/off_feet.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::core {

off_feet_detector::off_feet_detector(const off_feet_params& p)
    : p_(p), ring_(std::max<std::size_t>(1, p.window_n)), reference_n_(p.standing_load_n) {
  learnt_.reserve(p.learn_blocks);
  scratch_.reserve(p.learn_blocks);
}

void off_feet_detector::reset() {
  fill_ = next_ = 0;
  sum_ = 0;
  block_n_ = block_walking_n_ = 0;
  block_stepped_ = false;
  block_sum_ = 0;
  armed_[0] = armed_[1] = false;
  loaded_[0] = loaded_[1] = false;
  held_n_[0] = held_n_[1] = 0;
  if (!last_off_) quiet_n_ = 0;
}

void off_feet_detector::update_reference() {
  if (learnt_.size() < off_feet_params::learn_min_blocks) {
    reference_n_ = p_.standing_load_n;
    return;
  }
  scratch_.assign(learnt_.begin(), learnt_.end());
  const auto k = static_cast<std::size_t>(off_feet_params::learn_quantile * static_cast<double>(scratch_.size() - 1));
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k), scratch_.end());
  reference_n_ = std::clamp(scratch_[k], off_feet_params::learn_min_share * p_.standing_load_n,
                            off_feet_params::learn_max_share * p_.standing_load_n);
}

void off_feet_detector::end_block() {
  const double mean_n = block_sum_ / static_cast<double>(block_n_);
  // With the stepping rule a block teaches when it held a standing load, or a step while the
  // method called most of it walking (not merely a load above the off-feet threshold, nor a step
  // alone: either let heavy sitting pull the reference down to itself, after which its noise made
  // more steps); without it, as before.
  const bool on_feet = p_.stepping_hold_n > 0 ? (block_stepped_ && 2 * block_walking_n_ > block_n_) ||
                                                    mean_n >= off_feet_params::learn_standing_share * reference_n_
                                              : mean_n >= p_.fraction * reference_n_ || 2 * block_walking_n_ > block_n_;
  block_n_ = block_walking_n_ = 0;
  block_stepped_ = false;
  block_sum_ = 0;
  if (!on_feet) return;
  if (learnt_.size() < p_.learn_blocks)
    learnt_.push_back(mean_n);
  else
    learnt_[learnt_next_] = mean_n;
  learnt_next_ = (learnt_next_ + 1) % p_.learn_blocks;
  update_reference();
}

off_feet_learnt off_feet_detector::learnt() const {
  off_feet_learnt out;
  out.block_means_n.reserve(learnt_.size());
  // Oldest first: once the ring is full the oldest is at learnt_next_.
  const std::size_t start = learnt_.size() < p_.learn_blocks ? 0 : learnt_next_;
  for (std::size_t k = 0; k < learnt_.size(); ++k) out.block_means_n.push_back(learnt_[(start + k) % learnt_.size()]);
  return out;
}

void off_feet_detector::restore(const off_feet_learnt& l) {
  learnt_.clear();
  learnt_next_ = 0;
  if (p_.learn_blocks == 0) return;
  std::vector<double> v;  // a damaged value (stored data is input) is left out
  for (double x : l.block_means_n)
    if (std::isfinite(x) && x >= 0) v.push_back(x);
  const std::size_t from = v.size() > p_.learn_blocks ? v.size() - p_.learn_blocks : 0;
  learnt_.assign(v.begin() + static_cast<std::ptrdiff_t>(from), v.end());
  learnt_next_ = learnt_.size() % p_.learn_blocks;
  update_reference();
}

bool off_feet_detector::push(double left_n, double right_n, bool method_walking) {
  stepped_ = 0;
  if (p_.standing_load_n <= 0) return false;
  const double grf_n = left_n + right_n;
  if (fill_ == ring_.size())
    sum_ -= ring_[next_];
  else
    ++fill_;
  ring_[next_] = grf_n;
  sum_ += grf_n;
  next_ = (next_ + 1) % ring_.size();
  if (next_ == 0) {  // once per lap, re-add from scratch so the running sum never drifts
    sum_ = 0;
    for (std::size_t k = 0; k < fill_; ++k) sum_ += ring_[k];
  }
  std::uint8_t stepped = 0;
  if (p_.stepping_hold_n > 0) {
    const double foot_n[2] = {left_n, right_n};
    constexpr std::uint8_t foot_bit[2] = {step_left, step_right};
    const double low_n = off_feet_params::step_low_share * reference_n_;
    const double high_n = off_feet_params::step_high_share * reference_n_;
    // Both events happen with the other foot bearing weight (single support), which feet
    // resting under a chair never do, and each after its foot held its state for a while (a
    // swing, a stance), which noise does not.
    for (int f = 0; f < 2; ++f) {
      const bool other_bears = foot_n[1 - f] > off_feet_params::step_support_share * reference_n_;
      if (foot_n[f] < low_n) {
        // A foot-off: a weight-bearing foot lifted while the other one carries the weight (not
        // both feet unloading together, as in sitting down).
        if (held_n_[f] >= off_feet_params::step_min_hold_n && loaded_[f] && other_bears) stepped |= foot_bit[f];
        if (loaded_[f]) held_n_[f] = 0;
        armed_[f] = true;
        loaded_[f] = false;
        ++held_n_[f];
      } else if (foot_n[f] > high_n) {
        // A heel strike: loading after a swing.
        if (held_n_[f] >= off_feet_params::step_min_hold_n && armed_[f] && other_bears) stepped |= foot_bit[f];
        if (armed_[f]) held_n_[f] = 0;
        armed_[f] = false;
        loaded_[f] = true;
        ++held_n_[f];
      } else {
        ++held_n_[f];
      }
    }
    quiet_n_ = stepped ? 0 : std::min(quiet_n_ + 1, p_.stepping_hold_n);
  }
  const bool light = sum_ / static_cast<double>(fill_) < p_.fraction * reference_n_;
  const bool off = light && quiet_n_ >= p_.stepping_hold_n;
  if (p_.learn_blocks > 0) {
    block_sum_ += grf_n;
    block_walking_n_ += method_walking;
    block_stepped_ = block_stepped_ || stepped != 0;
    if (++block_n_ == ring_.size()) end_block();
  }
  last_off_ = off;
  stepped_ = stepped;
  return off;
}

}  // namespace insoled::core
