#include "core/daily/episode_builder.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace insoled::core {

namespace {
std::size_t code(state st) { return static_cast<std::size_t>(st); }
}  // namespace

void episode_builder::accumulator::add(const classified_sample& s, int strikes) {
  last_t_s = s.t_s;
  steps += strikes;
  confidence_sum += s.confidence;
  faulty_sensors = static_cast<std::uint16_t>(faulty_sensors | s.faulty_sensors);
  ++samples;
  ++samples_by_state[code(s.st)];
}

void episode_builder::accumulator::absorb(const accumulator& o) {
  last_t_s = std::max(last_t_s, o.last_t_s);
  steps += o.steps;
  confidence_sum += o.confidence_sum;
  faulty_sensors = static_cast<std::uint16_t>(faulty_sensors | o.faulty_sensors);
  samples += o.samples;
  gap_s += o.gap_s;
  for (std::size_t i = 0; i < samples_by_state.size(); ++i) samples_by_state[i] += o.samples_by_state[i];
}

state episode_builder::accumulator::dominant(std::optional<state> except) const {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < samples_by_state.size(); ++i) {
    if (except && i == code(*except)) continue;
    if (!best || samples_by_state[i] > samples_by_state[*best]) best = i;
  }
  assert(best);  // `except` leaves two states
  return static_cast<state>(*best);
}

episode_builder::episode_builder(episode_rules rules, std::string classifier)
    : rules_(rules), classifier_(std::move(classifier)), left_(rules.min_swing_s), right_(rules.min_swing_s) {}

episode episode_builder::make_episode(state st, const accumulator& a, double end_t_s, bool cut_short) const {
  episode e;
  e.st = st;
  e.start_t_s = round_to_ms(a.start_t_s);
  e.end_t_s = round_to_ms(end_t_s);
  e.steps = a.steps;
  e.classifier = classifier_;
  e.mean_confidence =
      a.samples ? round_to_decimals(a.confidence_sum / static_cast<double>(a.samples), probability_decimals) : 0.0;
  e.gap_s = std::min(round_to_ms(a.gap_s), e.duration_s());
  e.cut_short = cut_short;
  e.faulty_sensors = a.faulty_sensors;
  return e;
}

bool episode_builder::tail_confirmed(double now_t_s) const {
  const state x = tail_.dominant(open_state_);
  double need = rules_.min_duration_s[code(x)];
  if (open_state_) {
    need = std::max(need, rules_.merge_gap_s);
    // Flickers of the open state inside the tail must not outnumber the new state.
    if (tail_.samples_by_state[code(x)] <= tail_.samples_by_state[code(*open_state_)]) return false;
  }
  if (now_t_s + rules_.sample_period_s - tail_.start_t_s < need - 1e-9) return false;
  return x != state::walking || tail_.steps >= rules_.min_walking_steps;
}

std::optional<episode> episode_builder::flush() {
  std::optional<episode> out;
  if (open_state_) {
    open_.absorb(tail_);
    open_.absorb(back_);
    out = make_episode(*open_state_, open_, open_.last_t_s + rules_.sample_period_s, true);
  } else if (!tail_.empty()) {
    out = make_episode(tail_.dominant(), tail_, tail_.last_t_s + rules_.sample_period_s, true);
  }
  open_state_.reset();
  open_ = {};
  tail_ = {};
  back_ = {};
  left_.reset();
  right_.reset();
  return out;
}

builder_step episode_builder::push(const classified_sample& s) {
  builder_step out;
  std::optional<gap> hole;
  if (last_t_s_) {
    const double dt = s.t_s - *last_t_s_;
    if (!(dt > 0)) {
      ++dropped_;
      return out;
    }
    if (dt > rules_.max_sample_interval_s) {
      hole = gap{round_to_ms(*last_t_s_ + rules_.sample_period_s), round_to_ms(s.t_s)};
      out.hole = hole;
      if (hole->duration_s() > rules_.max_gap_inside_s) {
        out.closed = flush();
        hole.reset();  // recorded, but between episodes
      }
    }
  }
  if (s.gap_before || hole) {
    left_.reset();
    right_.reset();
  }
  const bool strike_l = left_.push(s.t_s, s.grf_l_n, s.grf_th_l_n);
  const bool strike_r = right_.push(s.t_s, s.grf_r_n, s.grf_th_r_n);
  last_t_s_ = s.t_s;
  add_sample(s, int{strike_l} + int{strike_r}, hole);
  if (open_state_ && !tail_.empty() && back_.empty() && tail_confirmed(s.t_s)) {
    out.closed = make_episode(*open_state_, open_, tail_.start_t_s, false);
    open_state_ = tail_.dominant(open_state_);
    open_ = tail_;
    tail_ = {};
  } else if (!open_state_ && tail_confirmed(s.t_s)) {
    open_state_ = tail_.dominant();
    open_ = tail_;
    tail_ = {};
  }
  return out;
}

void episode_builder::add_sample(const classified_sample& s, int strikes, std::optional<gap> hole) {
  const double hole_s = hole ? hole->duration_s() : 0.0;
  auto start_at = [&](accumulator& a) {
    if (a.empty()) a.start_t_s = hole ? hole->start_t_s : s.t_s;
    a.gap_s += hole_s;
    a.add(s, strikes);
  };
  if (open_state_ && s.st == *open_state_) {
    if (tail_.empty()) {
      open_.gap_s += hole_s;
      open_.add(s, strikes);
      return;
    }
    // The open state is back: once it has held for settle_s, the tail was a pause.
    start_at(back_);
    if (s.t_s + rules_.sample_period_s - back_.start_t_s >= rules_.settle_s - 1e-9) {
      open_.absorb(tail_);
      open_.absorb(back_);
      tail_ = {};
      back_ = {};
    }
    return;
  }
  if (!back_.empty()) {  // it was a flicker of the open state inside the tail
    tail_.absorb(back_);
    back_ = {};
  }
  start_at(tail_);
}

builder_step episode_builder::finish() {
  builder_step out;
  out.closed = flush();
  last_t_s_.reset();
  return out;
}

std::optional<episode> episode_builder::in_progress() const {
  if (open_state_) {
    accumulator a = open_;
    a.absorb(tail_);
    a.absorb(back_);
    return make_episode(*open_state_, a, a.last_t_s + rules_.sample_period_s, true);
  }
  if (!tail_.empty()) return make_episode(tail_.dominant(), tail_, tail_.last_t_s + rules_.sample_period_s, true);
  return std::nullopt;
}

}  // namespace insoled::core
