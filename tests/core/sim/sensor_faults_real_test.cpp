// core/signal/sensor_faults.hpp on the shared real recordings (../shared/data/real, PROTOCOL.md
// section 5): none of them, clean as recorded, raises an alarm at any time (the Moticon heels, two
// large cells under the most loaded site, are noisier in newtons than their neighbours but not for
// the load they carry); with 2 N of noise on a sensor the fault is found within 30 s of labelled
// walking and nothing else is. A channel exchanged with its mirror's on the other insole
// (injected_fault::swapped) changes both feet's readings as the injector says.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/insole/calibration.hpp"
#include "core/recording/recording_reader.hpp"
#include "core/signal/sensor_faults.hpp"
#include "core/sim/sim_sensor_fault.hpp"

using namespace insoled;
using namespace insoled::core;

namespace {

const std::filesystem::path real_root = INSOLED_SHARED_DIR "/data/real";

force_array full_scale() { return calibration{}.full_scale_n(); }

std::vector<std::filesystem::path> real_recordings() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(real_root))
    if (e.path().extension() == ".csv") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

struct outcome {
  std::array<double, sensor_count> walking_s_to_fault{};  // -1: never faulty
  sensor_fault_array first_fault{};
};

outcome run(const recording& rec, const sensor_fault_injection& f) {
  sensor_fault_detector d(full_scale(), rec.header.fs_hz);
  sensor_fault_injector inject(f, 5);
  outcome out;
  out.walking_s_to_fault.fill(-1);
  double walking_s = 0;
  for (const auto& s : rec.samples) {
    auto forces = s.force_n;
    inject.apply(s.t_s, forces);
    walking_s += s.reference == state::walking ? 1 / rec.header.fs_hz : 0;
    d.push(forces);
    for (std::size_t k = 0; k < sensor_count; ++k)
      if (out.first_fault[k] == sensor_fault::none && d.faults()[k] != sensor_fault::none) {
        out.first_fault[k] = d.faults()[k];
        out.walking_s_to_fault[k] = walking_s;
      }
  }
  return out;
}

}  // namespace

TEST(sensor_faults_real, no_shared_real_recording_raises_an_alarm) {
  const auto files = real_recordings();
  ASSERT_EQ(files.size(), 23u) << real_root;
  for (const auto& p : files) {
    const auto o = run(read_recording(p.string()), {});
    for (std::size_t k = 0; k < sensor_count; ++k)
      EXPECT_EQ(o.first_fault[k], sensor_fault::none)
          << p.filename().string() << " " << sensor_names[k] << " after " << o.walking_s_to_fault[k] << " s";
  }
}

TEST(sensor_faults_real, noise_on_a_sensor_of_a_real_insole_is_found_within_30_s) {
  for (const char* name : {"moticon/230927_102137.csv", "gaitpdb-ga/GaCo06_01.csv", "gaitpdb-ga/GaPt09_01.csv"}) {
    const auto rec = read_recording((real_root / name).string());
    for (const std::size_t sensor : {0u, 3u, 6u}) {
      sensor_fault_injection f;
      f.kind = injected_fault::noisy;
      f.sensor = sensor;
      const auto o = run(rec, f);
      for (std::size_t k = 0; k < sensor_count; ++k) {
        if (k == sensor) {
          EXPECT_EQ(o.first_fault[k], sensor_fault::erratic) << name << " " << sensor_names[k];
          EXPECT_LE(o.walking_s_to_fault[k], 30) << name << " " << sensor_names[k];
        } else {
          EXPECT_EQ(o.first_fault[k], sensor_fault::none) << name << " noise on " << sensor << ": " << sensor_names[k];
        }
      }
    }
  }
}

// One channel of each judged pair (the left toe, the right 1st metatarsal, the left 5th metatarsal,
// the right cuboid) exchanged with its mirror's on the other insole, on a real healthy wearer of
// each real insole (a Moticon recording with 19 s of walking, a gaitpdb-ga control) and a
// Parkinson's patient: both sensors of the pair found swapped within 30 s, nothing else flagged.
TEST(sensor_faults_real, a_channel_swapped_between_the_insoles_is_found_on_both_sensors_within_30_s) {
  for (const char* name : {"moticon/230927_102137.csv", "gaitpdb-ga/GaCo06_01.csv", "gaitpdb-ga/GaPt09_01.csv"}) {
    const auto rec = read_recording((real_root / name).string());
    for (const std::size_t sensor : {0u, 6u, 2u, 8u}) {
      sensor_fault_injection f;
      f.kind = injected_fault::swapped;
      f.sensor = sensor;
      const auto o = run(rec, f);
      const std::size_t mirror = (sensor + sensors_per_foot) % sensor_count;
      for (std::size_t k = 0; k < sensor_count; ++k) {
        if (k == sensor || k == mirror) {
          EXPECT_EQ(o.first_fault[k], sensor_fault::swapped) << name << " " << sensor_names[k];
          EXPECT_LE(o.walking_s_to_fault[k], 30) << name << " " << sensor_names[k];
        } else {
          EXPECT_EQ(o.first_fault[k], sensor_fault::none) << name << " swap of " << sensor << ": " << sensor_names[k];
        }
      }
    }
  }
}

TEST(sensor_fault_injector, a_swap_exchanges_a_sensor_with_its_mirror_on_the_other_foot) {
  sensor_fault_injection f;
  f.kind = injected_fault::swapped;
  f.sensor = 4;
  f.start_s = 1;
  sensor_fault_injector inject(f, 1);
  force_array x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  inject.apply(0.5, x);
  EXPECT_EQ(x, (force_array{1, 2, 3, 4, 5, 6, 7, 8, 9, 10})) << "not before start_s";
  inject.apply(1.0, x);
  EXPECT_EQ(x, (force_array{1, 2, 3, 4, 10, 6, 7, 8, 9, 5}));
  EXPECT_EQ(parse_injected_fault("swapped"), injected_fault::swapped);
}
