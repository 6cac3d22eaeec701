#include "core/sim/sim_episodes.hpp"

namespace insoled::core {

std::string_view to_string(activity_kind k) {
  switch (k) {
    case activity_kind::stand: return "stand";
    case activity_kind::walk: return "walk";
    case activity_kind::sit: return "sit";
    case activity_kind::lie: return "lie";
    case activity_kind::not_worn: return "not_worn";
    case activity_kind::stand_up: return "stand_up";
    case activity_kind::sit_down: return "sit_down";
  }
  return "?";
}

std::optional<sim_episode> episode_tracker::push(const sim_sample& s) {
  std::optional<sim_episode> done;
  if (open_ && s.state != current_.state) {
    current_.end_s = s.t_s;
    done = current_;
    open_ = false;
  }
  if (!open_) {
    current_ = {s.t_s, s.t_s, s.state, s.activity, 0};
    open_ = true;
  }
  current_.steps += s.heel_strikes;
  last_t_s_ = s.t_s;
  return done;
}

std::optional<sim_episode> episode_tracker::finish() {
  if (!open_) return std::nullopt;
  open_ = false;
  current_.end_s = last_t_s_ + dt_s_;
  return current_;
}

}  // namespace insoled::core
