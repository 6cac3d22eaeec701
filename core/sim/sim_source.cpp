#include "core/sim/sim_source.hpp"

#include <cmath>

#include "core/sim/sim_day.hpp"
#include "core/sim/sim_trial.hpp"

namespace insoled::core {

namespace {

class endless_trials final : public activity_source {
 public:
  std::optional<activity> next(seeded_rng& rng, double t_s) override {
    std::optional<activity> a;
    if (current_) a = current_->next(rng, t_s);
    if (!a) {
      current_ = make_trial_source();
      a = current_->next(rng, t_s);
    }
    return a;
  }

 private:
  std::unique_ptr<activity_source> current_;
};

std::unique_ptr<simulator> make_simulator(const sim_source_params& p) {
  seeded_rng rng(p.seed);
  wearer w = make_wearer(p.group, p.group == sim_group::patient ? "P01" : "H01", rng);
  auto plan = p.scenario == sim_scenario::trials ? make_endless_trials_source() : make_day_source(w);
  const auto limit = static_cast<std::uint64_t>(std::llround(p.hours * 3600 * 100));
  auto m = p.noisy_insole ? noisy_insole() : clean_insole();
  m.initiation_dip_share = p.initiation_dip_share;
  return std::make_unique<simulator>(std::move(w), std::move(plan), std::move(m), p.seed, 100, limit);
}

}  // namespace

std::unique_ptr<activity_source> make_endless_trials_source() { return std::make_unique<endless_trials>(); }

simulated_insole::simulated_insole(const sim_source_params& p)
    : sim_(make_simulator(p)), link_(*sim_, p.format, p.faults, p.seed + 7) {}

}  // namespace insoled::core
