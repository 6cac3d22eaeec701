#include "core/sim/sim_trial.hpp"

#include <cstdio>

namespace insoled::core {

namespace {

class trial_source final : public activity_source {
 public:
  explicit trial_source(const trial_params& p) : p_(p) {}
  std::optional<activity> next(seeded_rng& rng, double) override {
    switch (step_++) {
      case 0: return activity{activity_kind::stand, rng.uniform(p_.stand_before_min_s, p_.stand_before_max_s), 0, 1, 0};
      case 1: return activity{activity_kind::walk, 0, p_.distance_m, 1, p_.turn_every_m};
      case 2: return activity{activity_kind::stand, rng.uniform(p_.stand_after_min_s, p_.stand_after_max_s), 0, 1, 0};
      default: return std::nullopt;
    }
  }

 private:
  trial_params p_;
  int step_ = 0;
};

std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = seed ^ (a * 0xff51afd7ed558ccdULL) ^ (b * 0xc4ceb9fe1a85ec53ULL);
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  return x;
}

}  // namespace

std::unique_ptr<activity_source> make_trial_source(const trial_params& p) { return std::make_unique<trial_source>(p); }

std::vector<wearer> make_cohort(sim_group group, int subjects, std::uint64_t seed, patient_type kind) {
  std::vector<wearer> out;
  const bool healthy = group == sim_group::healthy;
  if (healthy) kind = patient_type::hemiparetic;  // not used
  const std::uint64_t stream = healthy                              ? 1
                               : kind == patient_type::hemiparetic  ? 2
                               : kind == patient_type::parkinsonian ? 3
                                                                    : 4;
  seeded_rng rng(mix(seed, stream, 0));
  for (int i = 1; i <= subjects; ++i) {
    const patient_type k =
        kind == patient_type::mixed ? (i % 2 == 1 ? patient_type::hemiparetic : patient_type::parkinsonian) : kind;
    char name[16];
    std::snprintf(name, sizeof name, "%c%02d", healthy ? 'H' : k == patient_type::parkinsonian ? 'D' : 'P', i);
    out.push_back(make_wearer(group, name, rng, k));
  }
  return out;
}

simulator make_trial_simulator(const wearer& w, int trial, std::uint64_t seed, const measurement_params& m,
                               const trial_params& p) {
  std::uint64_t h = 0;
  for (char c : w.subject) h = h * 131 + static_cast<unsigned char>(c);
  return simulator(w, make_trial_source(p), m, mix(seed, h, static_cast<std::uint64_t>(trial)));
}

recording simulate_trial(const wearer& w, int trial, std::uint64_t seed, const measurement_params& m,
                         const trial_params& p) {
  auto sim = make_trial_simulator(w, trial, seed, m, p);
  recording rec;
  rec.header = sim.header();
  rec.header.extra["trial"] = std::to_string(trial);
  rec.name = w.subject + "_T" + std::to_string(trial);
  while (!sim.done()) {
    const auto& s = sim.next();
    rec.samples.push_back(to_recorded(s));
  }
  return rec;
}

}  // namespace insoled::core
