#include "tests/server/link/frame_script.hpp"

#include <cmath>
#include <numbers>

#include "core/classify/make_classifier.hpp"
#include "core/insole/calibration.hpp"
#include "core/wire/frame_encoder.hpp"

namespace insoled::test {

namespace {

// One foot's five forces: `load_n` spread heel to toe, the COP rolling forward with `phase` (0..1).
void put_foot(core::force_array& f, std::size_t first, double load_n, double phase) {
  const double w[5] = {0.15 + 0.5 * phase, 0.15 + 0.3 * phase, 0.1 + 0.2 * phase, 0.2,
                       1.0 - 0.9 * phase};  // toe, met1, met5, mid, heel
  double sum = 0;
  for (double x : w) sum += x;
  for (std::size_t i = 0; i < 5; ++i) f[first + i] = load_n * w[i] / sum;
}

}  // namespace

core::recording scripted_recording(double seconds, const std::string& start_iso) {
  const core::calibration cal;
  core::recording rec;
  rec.header.height_m = 1.70;
  rec.header.has_state_column = false;
  rec.header.start = start_iso;
  for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(seconds * 100); ++k)
    rec.samples.push_back({static_cast<double>(k) * 0.01, cal.to_newtons(scripted_frame(k).adc), std::nullopt});
  return rec;
}

core::raw_frame scripted_frame(std::uint64_t k) {
  const double t_s = static_cast<double>(k) * 0.01;
  const double cycle_s = 11;
  const double in = std::fmod(t_s, cycle_s);
  core::force_array f{};
  if (in < 3 || (in >= 7 && in < 9)) {  // standing, swaying a little
    const double sway = 0.05 * std::sin(2 * std::numbers::pi * 0.3 * t_s);
    put_foot(f, 0, 40 * (1 + sway), 0.4);
    put_foot(f, 5, 40 * (1 - sway), 0.4);
  } else if (in < 7) {  // walking: 1 s gait cycle, each foot in stance 60 % of it
    const double p = std::fmod(in - 3, 1.0);
    const double pr = std::fmod(p + 0.5, 1.0);
    put_foot(f, 0, p < 0.6 ? 55 * std::sin(std::numbers::pi * p / 0.6) + 5 : 0.5, std::min(p / 0.6, 1.0));
    put_foot(f, 5, pr < 0.6 ? 55 * std::sin(std::numbers::pi * pr / 0.6) + 5 : 0.5, std::min(pr / 0.6, 1.0));
  } else {  // off feet: sitting, feet resting
    put_foot(f, 0, 1.5, 0.5);
    put_foot(f, 5, 1.5, 0.5);
  }
  const core::calibration cal;
  core::raw_frame r;
  r.flags = core::flag_left_link_up;
  r.seq = static_cast<std::uint16_t>(k & 0xFFFF);
  r.t_ms = static_cast<std::uint32_t>(k * 10);
  for (std::size_t i = 0; i < core::sensor_count; ++i) r.adc[i] = cal.to_adc(i, f[i]);
  return r;
}

wire_segment make_wire_segment(std::uint64_t first_k, std::uint64_t count, const fault_plan& plan, std::uint32_t seed) {
  wire_segment w;
  std::mt19937 rng(seed);
  std::uint64_t pending_loss = 0;
  for (std::uint64_t k = first_k; k < first_k + count; ++k) {
    const std::uint64_t i = k - first_k;
    if (plan.drop && i > 0 && i % 251 < 3) {  // never sent
      ++w.lost;
      ++pending_loss;
      continue;
    }
    if (plan.garbage && i % 37 == 36) {
      const auto n = std::uniform_int_distribution<int>(1, 20)(rng);
      for (int g = 0; g < n; ++g) w.bytes.push_back(static_cast<char>(rng() % 0x80));
      w.garbage_bytes += static_cast<std::uint64_t>(n);
    }
    auto frame = scripted_frame(k);
    auto bytes = core::encode_binary_frame(frame);
    if (plan.corrupt && i % 101 == 100) {
      bytes[12] ^= 0x01;  // an ADC bit: the CRC no longer matches
      ++w.corrupted;
      ++w.lost;
      ++pending_loss;
    } else {
      frame.lost_before = static_cast<std::uint32_t>(pending_loss);
      pending_loss = 0;
      w.delivered.push_back(frame);
    }
    w.bytes.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  // Losses after the last delivered frame are not visible as a seq gap.
  w.lost -= pending_loss;
  return w;
}

std::vector<core::state> offline_states(const std::vector<core::raw_frame>& delivered, const core::model& m,
                                        core::classifier_method method, double height_m) {
  const core::calibration cal;
  core::recording rec;
  rec.name = "offline";
  rec.header.height_m = height_m;
  rec.header.fs_hz = 100;
  rec.header.has_state_column = false;
  for (const auto& f : delivered) {
    core::recorded_sample s;
    s.t_s = f.t_ms * 1e-3;
    s.force_n = cal.to_newtons(f.adc);
    rec.samples.push_back(s);
  }
  return core::classify_recording(m, method, true, rec);
}

}  // namespace insoled::test
