// The off-feet targets of issue 13 (docs/classifiers.md, "Off feet") measured on simulated
// cohorts and days (made in memory) and on recordings, with a model as the daemon runs it
// (off feet, the method, the post-filter, the bridge: classify_recording). An analysis program,
// not part of the daemon; one line per data set:
//   walking samples called off feet (and how many in the first 4 s of a walk, in how many runs),
//   off-feet samples detected (all, and those 1 s or more after the start of their run),
//   standing and walking accuracy,
//   the decisions held back beyond the post-filter's usual lag (by the step veto,
//   core/classify/step_veto.hpp): how many, and the longest lag of any decision.
//   usage: off_feet_targets --model M.json [--hold-n N] [--method ann|tam|cop_w] [--unfiltered]
//                           [--step-veto-s S] [--step-gate-s BACK[:AHEAD]] [--dip SHARE] [--scale GAIN] DATA...
//   --step-veto-s: the method's step veto set to S seconds (0 = off) instead of the model's
//   --step-gate-s: the method's step gate (core/classify/step_gate.hpp) set to BACK seconds before
//          and AHEAD (default: `insoled train`'s, 0.5) after (0 = off) instead of the model's
//   DATA:  trials:GROUP:SUBJECTS:TRIALS:SEED:INSOLE[:DISTANCE_M:TURN_EVERY_M]   (GROUP healthy|patient|pd)
//          day:GROUP:HOURS:SEED:INSOLE
//          faultweek:GROUP:HOURS:SEED:INSOLE   the sensor-fault detector (core/signal/sensor_faults.hpp)
//                 over simulated days, streamed: its alarms (false ones without --fault) and, with
//                 --fault, the walking seconds until the injected sensor shows a fault
//          a recording or a folder of them; every data set's forces times --scale
//   --fault KIND:SENSOR[:STUCK_N]: one faulty sensor (dead|stuck|saturated|noisy|swapped, sensor 0-9;
//          swapped exchanges it with its mirror on the other foot, so both are the injected ones) in
//          every data set from its first sample (core/sim/sim_sensor_fault.hpp)
//   --guard none|detect|fresh|kept|known: the readings go through core/signal/sensor_fault_guard.hpp
//          before classification (the daemon's pipeline): detect = detection only (no change),
//          fresh = substitution, a new guard per recording, kept = one guard per data set, its
//          faults kept across recordings (the daemon, whose fault state survives a restart),
//          known = a new guard per recording with the faults the recording shows by its end
//          restored at its start (a daemon that found them on earlier walks, order-free); each
//          recording ending with a sensor faulty prints it; per data set, the injected sensor's
//          reading as the factors got it while its fault was declared, against its true reading
//          (bias and mean |error| in standing and walking); with --dump, both per sample
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "config/model_file.hpp"
#include "core/classify/make_classifier.hpp"
#include "core/classify/training.hpp"
#include "core/insole/calibration.hpp"
#include "core/recording/recording_reader.hpp"
#include "core/signal/sensor_fault_guard.hpp"
#include "core/signal/sensor_faults.hpp"
#include "core/sim/sim_day.hpp"
#include "core/sim/sim_sensor_fault.hpp"
#include "core/sim/sim_trial.hpp"

using namespace insoled;

namespace {

bool print_misses = false;
double dump_from_s = -1, dump_to_s = -1;  // --dump FROM:TO: the per-foot sums, label and decision  // --misses: each
                                          // run of missed off-feet samples (after their first second)

// A reference label as its PROTOCOL.md code, -1 for none.
int code_of(std::optional<core::state> s) { return s ? static_cast<int>(*s) : -1; }

struct estimate_tally {  // the injected sensor's reading given to the factors against its true one
  double n = 0, bias = 0, abs = 0, truth = 0;
};
const std::vector<double>* dump_truth = nullptr;  // --dump: the injected sensor's true readings, per sample
std::size_t dump_sensor = 0;
estimate_tally estimate_error[2];  // standing, walking

struct tally {
  std::size_t walk = 0, walk_off = 0, walk_off_early = 0, walk_off_runs = 0;
  std::size_t off = 0, off_hit = 0, late = 0, late_hit = 0;
  std::size_t stand = 0, stand_ok = 0, walk_ok = 0;
  std::size_t recordings = 0;
  std::size_t samples = 0, held = 0, longest_lag = 0;  // decisions released later than the usual lag; the longest lag

  void add(const core::recording& rec, const std::vector<core::state>& pred) {
    ++recordings;
    int prev = -2;
    double run_start = 0;
    bool in_run = false;
    for (std::size_t i = 0; i < rec.samples.size(); ++i) {
      const auto& s = rec.samples[i];
      const int ref = code_of(s.reference);
      if (ref != prev) {
        prev = ref;
        run_start = s.t_s;
        in_run = false;
      }
      const int p = static_cast<int>(pred[i]);
      if (s.t_s >= dump_from_s && s.t_s <= dump_to_s) {
        double l = 0, r = 0;
        for (std::size_t k = 0; k < 5; ++k) {
          l += s.force_n[k];
          r += s.force_n[5 + k];
        }
        std::printf("    %.2f L %.1f R %.1f ref %d pred %d", s.t_s, l, r, ref, p);
        if (dump_truth && i < dump_truth->size())
          std::printf(" injected sensor: true %.1f given %.1f", (*dump_truth)[i], s.force_n[dump_sensor]);
        std::printf("\n");
      }
      if (ref == 1) {
        ++walk;
        walk_ok += p == 1;
        if (p == 2) {
          ++walk_off;
          walk_off_early += s.t_s - run_start < 4.0;
          walk_off_runs += !in_run;
          if (print_misses && !in_run)
            std::printf("  walking called off feet at %.2f s (%.2f s into the walk)\n", s.t_s, s.t_s - run_start);
          in_run = true;
        } else {
          in_run = false;
        }
      } else if (ref == 0) {
        ++stand;
        stand_ok += p == 0;
        if (print_misses && p == 1 &&
            (i == 0 || static_cast<int>(pred[i - 1]) != 1 || code_of(rec.samples[i - 1].reference) != 0)) {
          std::size_t j = i;
          while (j < rec.samples.size() && code_of(rec.samples[j].reference) == 0 && static_cast<int>(pred[j]) == 1)
            ++j;
          std::size_t end = j;
          while (end < rec.samples.size() && code_of(rec.samples[end].reference) == 0) ++end;
          std::printf(
              "  %s: standing called walking at %.2f s (%.2f s into the stand, %.2f s before its end): %zu samples\n",
              rec.name.c_str(), s.t_s, s.t_s - run_start,
              (end < rec.samples.size() ? rec.samples[end].t_s : rec.samples.back().t_s) - s.t_s, j - i);
        }
      } else if (ref == 2) {
        ++off;
        off_hit += p == 2;
        if (s.t_s - run_start >= 1.0) {
          ++late;
          late_hit += p == 2;
          if (print_misses && p != 2 &&
              (i == 0 || static_cast<int>(pred[i - 1]) == 2 || code_of(rec.samples[i - 1].reference) != 2)) {
            std::size_t j = i;
            double grf = 0;
            while (j < rec.samples.size() && code_of(rec.samples[j].reference) == 2 && static_cast<int>(pred[j]) != 2) {
              for (double f : rec.samples[j].force_n) grf += f;
              ++j;
            }
            std::printf("  missed off feet at %.2f s (%.2f s into the run): %zu samples, mean GRF %.1f N, called %d\n",
                        s.t_s, s.t_s - run_start, j - i, grf / static_cast<double>(j - i), p);
          }
        }
      }
    }
  }
};

double pct(std::size_t a, std::size_t n) { return n ? 100.0 * static_cast<double>(a) / static_cast<double>(n) : 0.0; }

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string x; std::getline(in, x, ':');) out.push_back(x);
  return out;
}

core::measurement_params insole(const std::string& name, double dip) {
  auto m = name == "noisy" ? core::noisy_insole() : core::clean_insole();
  m.initiation_dip_share = dip;
  return m;
}

core::sim_group group_of(const std::string& g) {
  return g == "healthy" ? core::sim_group::healthy : core::sim_group::patient;
}
core::patient_type kind_of(const std::string& g) {
  return g == "pd" ? core::patient_type::parkinsonian : core::patient_type::hemiparetic;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string model_path, method_name = "ann";
  long hold_n = -1;
  double veto_s = -1;
  double gate_back_s = -1, gate_ahead_s = -1;  // --step-gate-s; -1: the model's
  double fraction = -1;
  bool filtered = true;
  double dip = 0, scale = 1;
  std::vector<std::string> data;
  core::sensor_fault_injection fault;
  std::string guard_mode = "none";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&] {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return std::string(argv[++i]);
    };
    if (a == "--model")
      model_path = value();
    else if (a == "--hold-n")
      hold_n = std::stol(value());
    else if (a == "--step-veto-s")
      veto_s = std::stod(value());
    else if (a == "--step-gate-s") {
      const auto g = split(value());
      gate_back_s = std::stod(g.at(0));
      gate_ahead_s =
          g.size() > 1 ? std::stod(g[1]) : (gate_back_s > 0 ? core::training_options{}.step_gate_ahead_s : 0.0);
    } else if (a == "--fraction")
      fraction = std::stod(value());
    else if (a == "--method")
      method_name = value();
    else if (a == "--unfiltered")
      filtered = false;
    else if (a == "--misses")
      print_misses = true;
    else if (a == "--fault") {
      const auto f = split(value());
      fault.kind = *core::parse_injected_fault(f.at(0));
      fault.sensor = std::stoul(f.at(1));
      if (f.size() > 2) fault.stuck_n = std::stod(f[2]);
    } else if (a == "--guard") {
      guard_mode = value();
      if (guard_mode != "none" && guard_mode != "detect" && guard_mode != "fresh" && guard_mode != "kept" &&
          guard_mode != "known")
        throw std::runtime_error("--guard: none, detect, fresh, kept or known");
    } else if (a == "--dump") {
      const auto v = value();
      dump_from_s = std::stod(v.substr(0, v.find(':')));
      dump_to_s = std::stod(v.substr(v.find(':') + 1));
    } else if (a == "--dip")
      dip = std::stod(value());
    else if (a == "--scale")
      scale = std::stod(value());
    else
      data.push_back(a);
  }
  if (model_path.empty() || data.empty()) {
    std::fprintf(stderr,
                 "usage: off_feet_targets --model M.json [--hold-n N] [--method M] [--unfiltered] [--dip S] [--scale "
                 "G] DATA...\n");
    return 2;
  }
  core::model m = config::load_model(model_path);
  if (hold_n >= 0) m.off_feet.stepping_hold_n = static_cast<std::size_t>(hold_n);
  if (fraction >= 0) m.off_feet.fraction = fraction;
  const auto method = *core::parse_method(method_name);
  const auto samples = [](double s) { return static_cast<std::size_t>(std::lround(s * 100)); };  // at 100 Hz
  auto& filter = core::filter_of(m, method);
  if (veto_s >= 0) filter.step_veto_samples = samples(veto_s);
  if (gate_back_s >= 0) {
    filter.step_gate_back_samples = samples(gate_back_s);
    filter.step_gate_ahead_samples = samples(gate_ahead_s);
  }
  const std::size_t usual_lag = core::bridge_of(filter).lag_samples();
  filtered = filtered && filter.enabled();
  for (const auto& d : data) {
    tally t;
    const auto parts = split(d);
    std::optional<core::sensor_fault_guard> guard;  // one per data set with --guard kept
    const auto run = [&](core::recording rec) {
      core::sensor_fault_injector inject(fault, 11);
      std::vector<double> truth_n;  // the injected sensor's reading before the fault
      truth_n.reserve(rec.samples.size());
      for (auto& s : rec.samples) {
        for (auto& x : s.force_n) x *= scale;
        truth_n.push_back(fault.sensor < core::sensor_count ? s.force_n[fault.sensor] : 0.0);
        inject.apply(s.t_s, s.force_n);
      }
      if (guard_mode != "none") {
        if (guard_mode != "kept" || !guard) {
          const auto full_scale = core::calibration{}.full_scale_n();
          guard.emplace(full_scale, rec.header.fs_hz, guard_mode != "detect");
          if (guard_mode == "known") {
            // The faults this recording shows by its end, found by a first pass, restored into
            // a new guard as the daemon restores them at start (their fits learnt afresh).
            core::sensor_fault_guard first_pass(full_scale, rec.header.fs_hz, false);
            for (const auto& s : rec.samples) {
              core::force_array f = s.force_n;
              first_pass.apply(f);
            }
            guard->restore(first_pass.faults());
          }
        } else {
          guard->reset();  // the next recording follows a gap; what was found is kept
        }
        // Each sensor's first fault during the recording (a false alarm may clear before its end).
        std::array<core::sensor_fault, core::sensor_count> first_fault{};
        std::array<double, core::sensor_count> first_t_s{};
        for (std::size_t i = 0; i < rec.samples.size(); ++i) {
          auto& s = rec.samples[i];
          guard->apply(s.force_n);
          if (fault.kind != core::injected_fault::none && guard->faults()[fault.sensor] != core::sensor_fault::none) {
            const int ref = code_of(s.reference);
            if (ref == 0 || ref == 1) {
              auto& e = estimate_error[ref];
              const double err_n = s.force_n[fault.sensor] - truth_n[i];
              e.n += 1;
              e.bias += err_n;
              e.abs += std::abs(err_n);
              e.truth += truth_n[i];
            }
          }
          for (std::size_t k = 0; k < core::sensor_count; ++k)
            if (first_fault[k] == core::sensor_fault::none && guard->faults()[k] != core::sensor_fault::none) {
              first_fault[k] = guard->faults()[k];
              first_t_s[k] = s.t_s;
            }
        }
        for (std::size_t k = 0; k < core::sensor_count; ++k) {
          if (first_fault[k] != core::sensor_fault::none)
            std::printf("  %s: %s %s from %.2f s\n", rec.name.c_str(), std::string(core::sensor_names[k]).c_str(),
                        std::string(core::fault_name(first_fault[k])).c_str(), first_t_s[k]);
          if (guard->faults()[k] != core::sensor_fault::none)
            std::printf("  %s: faulty at its end: %s %s\n", rec.name.c_str(),
                        std::string(core::sensor_names[k]).c_str(),
                        std::string(core::fault_name(guard->faults()[k])).c_str());
        }
      }
      dump_truth = fault.kind != core::injected_fault::none ? &truth_n : nullptr;
      dump_sensor = fault.sensor;
      std::vector<std::size_t> released_at;
      const auto factors = core::compute_factors(rec, core::factors_of(m, method));
      t.add(rec, core::classify_recording(m, method, filtered, rec, factors, &released_at));
      dump_truth = nullptr;
      t.samples += released_at.size();
      for (std::size_t i = 0; i < released_at.size(); ++i) {
        const std::size_t lag = released_at[i] - i - 1;
        t.held += filtered && lag > usual_lag;
        t.longest_lag = std::max(t.longest_lag, lag);
      }
    };
    if (parts[0] == "trials" && parts.size() >= 6) {
      core::trial_params p;
      if (parts.size() >= 8) {
        p.distance_m = std::stod(parts[6]);
        p.turn_every_m = std::stod(parts[7]);
      }
      const auto seed = std::stoull(parts[4]);
      for (const auto& w : core::make_cohort(group_of(parts[1]), std::stoi(parts[2]), seed, kind_of(parts[1])))
        for (int k = 1; k <= std::stoi(parts[3]); ++k) run(core::simulate_trial(w, k, seed, insole(parts[5], dip), p));
    } else if (parts[0] == "faultweek" && parts.size() == 5) {
      const auto seed = std::stoull(parts[3]);
      core::seeded_rng rng(seed);
      auto w = core::make_wearer(group_of(parts[1]), parts[1] == "healthy" ? "H01" : "P01", rng, kind_of(parts[1]));
      const auto limit = static_cast<std::uint64_t>(std::stod(parts[2]) * 3600 * 100);
      core::simulator sim(w, core::make_day_source(w), insole(parts[4], dip), seed, 100, limit);
      core::sensor_fault_detector detector(core::calibration{}.full_scale_n(), 100);
      const auto injected = [&](std::size_t k) {  // the sensors the injected fault is on
        if (fault.kind == core::injected_fault::none) return false;
        return k == fault.sensor || (fault.kind == core::injected_fault::swapped &&
                                     k == (fault.sensor + core::sensors_per_foot) % core::sensor_count);
      };
      core::sensor_fault_injector inject(fault, 11);
      std::size_t alarms = 0, alarm_samples = 0, walking_samples = 0;
      double detect_walking_s = -1;
      while (!sim.done()) {
        const auto& s = sim.next();
        auto forces = s.force_n;
        for (auto& x : forces) x *= scale;
        inject.apply(s.t_s, forces);
        walking_samples += s.state == 1;
        if (detector.push(forces)) {
          for (std::size_t k = 0; k < core::sensor_count; ++k)
            if (detector.faults()[k] != core::sensor_fault::none && !injected(k)) {
              ++alarms;
              std::printf("  alarm at %.1f s: sensor %s %s\n", s.t_s, std::string(core::sensor_names[k]).c_str(),
                          std::string(core::fault_name(detector.faults()[k])).c_str());
            }
        }
        for (std::size_t k = 0; k < core::sensor_count; ++k)
          if (detector.faults()[k] != core::sensor_fault::none && !injected(k)) ++alarm_samples;
        if (fault.kind != core::injected_fault::none && detect_walking_s < 0 &&
            detector.faults()[fault.sensor] != core::sensor_fault::none)
          detect_walking_s = static_cast<double>(walking_samples) / 100;
      }
      std::printf(
          "%s: %.1f h, walking %.1f min; false alarms %zu (%.1f sensor-s); injected sensor faulty after %.1f s of "
          "walking (%s)\n",
          d.c_str(), std::stod(parts[2]), static_cast<double>(walking_samples) / 6000, alarms,
          static_cast<double>(alarm_samples) / 100, detect_walking_s,
          std::string(core::fault_name(detector.faults()[fault.sensor])).c_str());
      std::fflush(stdout);
      continue;
    } else if (parts[0] == "day" && parts.size() == 5) {
      const auto seed = std::stoull(parts[3]);
      core::seeded_rng rng(seed);
      auto w = core::make_wearer(group_of(parts[1]), parts[1] == "healthy" ? "H01" : "P01", rng, kind_of(parts[1]));
      const auto limit = static_cast<std::uint64_t>(std::stod(parts[2]) * 3600 * 100);
      core::simulator sim(w, core::make_day_source(w), insole(parts[4], dip), seed, 100, limit);
      core::recording rec;
      rec.header = sim.header();
      rec.samples.reserve(limit);
      while (!sim.done()) rec.samples.push_back(core::to_recorded(sim.next()));
      run(rec);
    } else {
      std::vector<std::string> files;
      if (std::filesystem::is_directory(d)) {
        for (const auto& e : std::filesystem::directory_iterator(d))
          if (e.path().extension() == ".csv") files.push_back(e.path().string());
      } else {
        files.push_back(d);
      }
      std::sort(files.begin(), files.end());  // one order everywhere (--guard kept carries faults across them)
      for (const auto& f : files) {
        run(core::read_recording(f));
      }
    }
    std::printf(
        "%s: %zu recordings; walking %zu, off feet %zu (%.3f %%; %zu in the first 4 s, %zu runs); "
        "off-feet %zu detected %.2f %%, after 1 s %zu detected %.2f %%; standing %.2f %% (%zu of %zu), walking %.2f "
        "%% (%zu of %zu); held beyond the usual lag of %zu samples: %zu (%.3f %%), longest lag %zu samples\n",
        d.c_str(), t.recordings, t.walk, t.walk_off, pct(t.walk_off, t.walk), t.walk_off_early, t.walk_off_runs, t.off,
        pct(t.off_hit, t.off), t.late, pct(t.late_hit, t.late), pct(t.stand_ok, t.stand), t.stand_ok, t.stand,
        pct(t.walk_ok, t.walk), t.walk_ok, t.walk, usual_lag, t.held, pct(t.held, t.samples), t.longest_lag);
    for (int r = 0; r < 2; ++r) {
      auto& e = estimate_error[r];
      if (e.n > 0)
        std::printf(
            "  %s, injected sensor while declared (%.0f samples): true mean %.2f N, bias %+.2f N, mean |error| %.2f "
            "N\n",
            r == 0 ? "standing" : "walking", e.n, e.truth / e.n, e.bias / e.n, e.abs / e.n);
      e = {};
    }
    std::fflush(stdout);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "off_feet_targets: %s\n", e.what());
  return 1;
}
