// `insoled apen [--m 2] [--r 0.2] RECORDINGS...`: approximate entropy (eq. 9-12) of every ANN
// factor per group (the paper's Fig. 3), the factor whose ApEn differs least between the groups,
// and ApEn of phase-randomised Fourier surrogates beside the originals (Appendix B).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "core/base/population_stats.hpp"
#include "core/classify/apen.hpp"
#include "core/classify/surrogate.hpp"
#include "core/signal/factors.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/recording_inputs.hpp"

namespace insoled::server::cli {

namespace {

struct apen_args {
  std::size_t m = 2;
  double r = 0.2;
  std::uint64_t seed = 1;
  std::vector<std::string> inputs;
};

struct stats {
  std::vector<double> original, surrogate;
};

int run_apen(const apen_args& a) {
  const auto recs = read_recording_inputs(a.inputs);
  // group -> factor -> ApEn per recording
  std::map<std::string, std::array<stats, core::ann_input_count>> by_group;
  std::size_t refused = 0;
  for (const auto& rec : recs) {
    const auto f = core::compute_factors(rec);
    auto& g = by_group[rec.header.group.empty() ? "unknown" : rec.header.group];
    for (std::size_t k = 0; k < core::ann_input_count; ++k) {
      std::vector<double> x;
      x.reserve(f.size());
      for (const auto& v : f) x.push_back(core::ann_inputs(v)[k]);
      const auto e = core::approximate_entropy(x, a.m, core::apen_tolerance(x, a.r));
      if (!e) {
        ++refused;
        continue;
      }
      const auto s = core::phase_randomised_surrogate(x, a.seed + k);
      const auto es = core::approximate_entropy(s, a.m, core::apen_tolerance(s, a.r));
      g[k].original.push_back(*e);
      g[k].surrogate.push_back(es ? *es : std::nan(""));
    }
  }
  if (refused == recs.size() * core::ann_input_count)
    throw std::runtime_error("every recording is shorter than the 15 samples ApEn needs");

  char line[256];
  std::printf("ApEn(m = %zu, r = %.2f SD) of each factor, mean +- SD over recordings (eq. 9-12, Fig. 3)\n", a.m, a.r);
  std::printf("%-13s", "factor");
  for (const auto& [group, _] : by_group)
    std::printf(" %22s", (group + " (" + std::to_string(_[0].original.size()) + ")").c_str());
  std::printf("\n");
  std::size_t least = 0;
  double least_diff = INFINITY;
  for (std::size_t k = 0; k < core::ann_input_count; ++k) {
    std::printf("%-13s", std::string(core::ann_input_names[k]).c_str());
    std::vector<double> means;
    for (const auto& [group, s] : by_group) {
      std::snprintf(line, sizeof line, "%.4f +- %.4f", core::mean_of(s[k].original),
                    core::population_sd(s[k].original));
      std::printf(" %22s", line);
      means.push_back(core::mean_of(s[k].original));
    }
    std::printf("\n");
    if (means.size() >= 2 && std::abs(means[0] - means[1]) < least_diff) {
      least_diff = std::abs(means[0] - means[1]);
      least = k;
    }
  }
  if (by_group.size() >= 2)
    std::printf("least difference between %s and %s: %s (|diff| %.4f)\n", by_group.begin()->first.c_str(),
                std::next(by_group.begin())->first.c_str(), std::string(core::ann_input_names[least]).c_str(),
                least_diff);

  std::printf("\nphase-randomised Fourier surrogates (Appendix B): mean ApEn, original vs surrogate\n");
  std::printf("%-13s %-10s %10s %10s %10s\n", "factor", "group", "original", "surrogate", "difference");
  for (std::size_t k = 0; k < core::ann_input_count; ++k)
    for (const auto& [group, s] : by_group) {
      const double o = core::mean_of(s[k].original), su = core::mean_of(s[k].surrogate);
      std::printf("%-13s %-10s %10.4f %10.4f %10.4f\n", std::string(core::ann_input_names[k]).c_str(), group.c_str(), o,
                  su, su - o);
    }
  if (refused) std::printf("%zu factor series refused (fewer than 15 samples)\n", refused);
  std::fflush(stdout);
  return exit_ok;
}

}  // namespace

void add_apen_command(CLI::App& app, command_registry& out) {
  auto args = std::make_shared<apen_args>();
  auto* sub = app.add_subcommand("apen", "Approximate entropy of every factor per group, and of surrogates");
  sub->add_option("--m", args->m, "Embedding dimension m (default 2)")->check(CLI::Range(1, 10));
  sub->add_option("--r", args->r, "Tolerance r as a share of the SD (default 0.2)")->check(CLI::Range(0.0, 10.0));
  sub->add_option("--seed", args->seed, "Seed of the surrogates' random phases (default 1)");
  sub->add_option("recordings", args->inputs, "Recordings: files or folders of .csv")->required();
  out.push_back({sub, [args] { return run_apen(*args); }});
}

}  // namespace insoled::server::cli
