#include "server/cli/report_table.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace insoled::server::cli {

namespace {

std::string percent(double v) {
  if (std::isnan(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100 * v);
  return b;
}

std::string delay(const core::delay_summary& d) {
  if (d.count == 0) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.1f +- %.1f", d.mean_ms, d.sd_ms);
  return b;
}

}  // namespace

void print_report_table(std::ostream& out, const std::vector<config::method_result>& rows) {
  char line[256];
  std::snprintf(line, sizeof line, "%-6s %-12s %9s %9s %9s %9s %18s %18s %7s\n", "method", "filter", "standing",
                "walking", "mean", "off feet", "delay start (ms)", "delay stop (ms)", "missed");
  out << line;
  for (const auto& r : rows) {
    const auto& s = r.result;
    std::snprintf(line, sizeof line, "%-6s %-12s %9s %9s %9s %9s %18s %18s %7zu\n", r.method.c_str(),
                  r.filtered ? "post" : "none (paper)", percent(s.standing).c_str(), percent(s.walking).c_str(),
                  percent(s.mean).c_str(), percent(s.off_feet).c_str(), delay(s.delay_start_ms).c_str(),
                  delay(s.delay_stop_ms).c_str(), s.missed());
    out << line;
  }
  if (!rows.empty()) {
    const auto& s = rows.front().result;
    out << "samples " << s.samples << " (standing " << s.standing_samples << ", walking " << s.walking_samples
        << ", off feet " << s.off_feet_samples << ", the rest unlabelled), recordings " << s.recordings << "\n";
  }
}

}  // namespace insoled::server::cli
