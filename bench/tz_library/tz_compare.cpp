// One-off measurement of why the project keeps its own TZif code (BENCHMARKS.md): that code
// against Howard Hinnant's date/tz on every zone of /usr/share/zoneinfo: agreement of the UTC
// offset at every hour 1970-2037 plus 2038-2100 every 6 h, load time per zone and lookup time.
#include <chrono>
#include <cstdio>
#include <date/tz.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "db/time_zone_file.hpp"

int main() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  std::ifstream tab("/usr/share/zoneinfo/tzdata.zi");
  for (std::string line; std::getline(tab, line);) {
    if (line.rfind("Z ", 0) == 0) names.push_back(line.substr(2, line.find(' ', 2) - 2));
    if (line.rfind("L ", 0) == 0) {
      const auto a = line.find(' ', 2);
      names.push_back(line.substr(a + 1));
    }
  }
  using clk = std::chrono::steady_clock;
  double ours_load_s = 0, date_load_s = 0, ours_lookup_s = 0, date_lookup_s = 0;
  long before_2038 = 0;
  long checks = 0, disagree = 0, zones = 0, skipped = 0;
  for (const auto& n : names) {
    auto t0 = clk::now();
    std::optional<insoled::core::time_zone> ours;
    try {
      ours = insoled::db::load_time_zone(n);
    } catch (...) {
      ++skipped;
      continue;
    }
    auto t1 = clk::now();
    const date::time_zone* theirs = nullptr;
    try {
      theirs = date::locate_zone(n);
    } catch (...) {
      ++skipped;
      continue;
    }
    auto t2 = clk::now();
    ours_load_s += std::chrono::duration<double>(t1 - t0).count();
    date_load_s += std::chrono::duration<double>(t2 - t1).count();
    ++zones;
    std::vector<std::int64_t> instants;
    for (std::int64_t t = 0; t < 2145916800; t += 3600) instants.push_back(t);
    for (std::int64_t t = 2145916800; t < 4102444800; t += 6 * 3600) instants.push_back(t);
    std::vector<int> a(instants.size()), b(instants.size());
    auto t3 = clk::now();
    for (std::size_t i = 0; i < instants.size(); ++i) a[i] = ours->utc_offset_s(static_cast<double>(instants[i]));
    auto t4 = clk::now();
    for (std::size_t i = 0; i < instants.size(); ++i)
      b[i] = static_cast<int>(theirs->get_info(date::sys_seconds{std::chrono::seconds{instants[i]}}).offset.count());
    auto t5 = clk::now();
    ours_lookup_s += std::chrono::duration<double>(t4 - t3).count();
    date_lookup_s += std::chrono::duration<double>(t5 - t4).count();
    long bad = 0;
    for (std::size_t i = 0; i < instants.size(); ++i) {
      bad += a[i] != b[i];
      if (a[i] != b[i] && instants[i] < 2145916800) ++before_2038;
    }
    checks += static_cast<long>(instants.size());
    if (bad) ++disagree;
  }
  std::printf("before 2038: %ld; zones %ld (skipped %ld), instants %ld, zones disagreeing %ld\n", before_2038, zones,
              skipped, checks, disagree);
  std::printf("load per zone: ours %.1f us, date %.1f us (first locate_zone parses the whole database)\n",
              1e6 * ours_load_s / zones, 1e6 * date_load_s / zones);
  std::printf("lookup: ours %.1f ns, date %.1f ns\n", 1e9 * ours_lookup_s / checks, 1e9 * date_lookup_s / checks);
}
