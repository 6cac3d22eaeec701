#include "core/sim/sim_day.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::core {

namespace {

class day_source final : public activity_source {
 public:
  day_source(const wearer& w, const day_params& p)
      : w_(w), p_(p), phase_(p.begins_on_feet ? phase::standing_up : phase::off_feet) {}

  std::optional<activity> next(seeded_rng& rng, double t_s) override {
    const bool patient = w_.group == sim_group::patient;
    const double day_s = 24 * 3600;
    const double clock_s = std::fmod(t_s, day_s);
    const double up_s = patient ? rng.uniform(2.5, 4.0) : rng.uniform(1.4, 2.4);
    switch (phase_) {
      case phase::night_start:
        if (clock_s >= p_.awake_h * 3600 - 1) {
          phase_ = phase::seated_after_night;
          return activity{activity_kind::not_worn, day_s - clock_s, 0, 1, 0};
        }
        phase_ = phase::off_feet;
        return next(rng, t_s);
      case phase::seated_after_night:
        phase_ = phase::standing_up;
        return activity{activity_kind::sit, rng.uniform(20, 120), 0, 1, 0};
      case phase::off_feet: {
        const double u = rng.uniform();
        const double median = p_.off_feet_median_s * (patient ? 1.8 : 1.0);
        const double d = std::clamp(rng.lognormal(median, 1.0), 20.0, 3 * 3600.0);
        if (u < 0.7) {
          phase_ = phase::standing_up;
          return activity{activity_kind::sit, d, 0, 1, 0};
        }
        phase_ = phase::seated_after_night;  // lie down or insoles off, then sit up first
        return activity{u < 0.88 ? activity_kind::lie : activity_kind::not_worn, d, 0, 1, 0};
      }
      case phase::standing_up:
        phase_ = phase::on_feet_stand;
        bouts_left_ = 1 + static_cast<int>(rng.exponential(p_.bouts_per_on_feet - 1) + 0.5);
        return activity{activity_kind::stand_up, up_s, 0, 1, 0};
      case phase::on_feet_stand:
        phase_ = bouts_left_-- > 0 ? phase::on_feet_walk : phase::sitting_down;
        return activity{activity_kind::stand,
                        std::clamp(rng.lognormal(p_.stand_median_s * (patient ? 1.5 : 1.0), 0.9), 1.5, 900.0), 0, 1, 0};
      case phase::on_feet_walk: {
        phase_ = phase::on_feet_stand;
        const double steps = std::clamp(2 + rng.lognormal(p_.bout_steps_median, 1.1), 3.0, patient ? 400.0 : 2500.0);
        // Indoors a walk turns often: every few metres (rooms, corridors).
        return activity{activity_kind::walk, 0, steps * w_.step_length_m, rng.lognormal(1.0, 0.08),
                        rng.lognormal(5.0, 0.5)};
      }
      case phase::sitting_down: phase_ = phase::night_start; return activity{activity_kind::sit_down, up_s, 0, 1, 0};
    }
    return std::nullopt;
  }

 private:
  enum class phase {
    night_start,
    seated_after_night,
    off_feet,
    standing_up,
    on_feet_stand,
    on_feet_walk,
    sitting_down
  };
  wearer w_;  // a copy: the source may outlive the caller's wearer
  day_params p_;
  phase phase_;
  int bouts_left_ = 0;
};

}  // namespace

std::unique_ptr<activity_source> make_day_source(const wearer& w, const day_params& p) {
  return std::make_unique<day_source>(w, p);
}

}  // namespace insoled::core
