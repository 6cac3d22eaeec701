#include "server/cli/model_summary.hpp"

#include <cstdio>
#include <string>

namespace insoled::server::cli {

namespace {

std::string filter_text(const core::post_filter_params& p) {
  if (!p.enabled()) return "off";
  char b[160];
  std::snprintf(b, sizeof b, "hysteresis %.2f, min duration %zu samples, bridge %zu samples (confirmed by %zu)",
                p.hysteresis, p.min_duration_samples, p.bridge_samples, p.bridge_confirm_samples);
  std::string out = b;
  if (p.stop_advance_samples > 0) out += ", stop advance " + std::to_string(p.stop_advance_samples) + " samples";
  if (p.step_veto_samples > 0) out += ", step veto " + std::to_string(p.step_veto_samples) + " samples";
  if (p.step_gate_back_samples > 0 || p.step_gate_ahead_samples > 0)
    out += ", step gate " + std::to_string(p.step_gate_back_samples) + " + " +
           std::to_string(p.step_gate_ahead_samples) + " samples";
  return out;
}

std::string learn_text(const core::off_feet_params& p) {
  if (p.learn_blocks == 0) return "the cohort's load";
  char b[128];
  std::snprintf(b, sizeof b, "the wearer's load learnt from the last %zu on-feet blocks", p.learn_blocks);
  return b;
}

std::string lowpass_text(double hz) {
  if (hz <= 0) return "off";
  char b[64];
  std::snprintf(b, sizeof b, "%.2g Hz (causal Butterworth)", hz);
  return b;
}

}  // namespace

void print_model_summary(std::ostream& out, const core::model& m) {
  char b[512];
  std::snprintf(b, sizeof b,
                "group %s; factors: COP_W window %zu samples, contact %.1f N, COP low-pass %s\n"
                "TAM GRF_TH (eq. 14): left %.2f N, right %.2f N; COP_W.TH (eq. 15): %.1f deg/s\n"
                "off feet below %.1f N (%.2f x standing load %.1f N, mean over %zu samples; %s)\n",
                m.group.c_str(), m.factors.window_n, m.factors.contact_n, lowpass_text(m.factors.lowpass_hz).c_str(),
                m.tam.left_th_n, m.tam.right_th_n, m.cop_w_threshold_deg_s, m.off_feet.threshold_n(),
                m.off_feet.fraction, m.off_feet.standing_load_n, m.off_feet.window_n, learn_text(m.off_feet).c_str());
  out << b;
  if (!(m.cop_w_factors == m.factors)) {
    std::snprintf(
        b, sizeof b, "COP_W threshold's own factors: COP_W window %zu samples, contact %.1f N, COP low-pass %s\n",
        m.cop_w_factors.window_n, m.cop_w_factors.contact_n, lowpass_text(m.cop_w_factors.lowpass_hz).c_str());
    out << b;
  }
  out << "post-filters: tam " << filter_text(m.tam_filter) << "; cop_w " << filter_text(m.cop_w_filter) << "; ann "
      << filter_text(m.ann_filter) << "\n";
}

}  // namespace insoled::server::cli
