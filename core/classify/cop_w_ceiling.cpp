#include "core/classify/cop_w_ceiling.hpp"

#include <cassert>

#include "core/classify/make_classifier.hpp"

namespace insoled::core {

namespace {

evaluation_summary score(const model& m, std::span<const recording> recs,
                         const std::vector<std::vector<factor_values>>& f) {
  evaluation e;
  for (std::size_t k = 0; k < recs.size(); ++k)
    e.add(recs[k], classify_recording(m, classifier_method::cop_w, true, recs[k], f[k]));
  return e.summary();
}

}  // namespace

std::vector<cop_w_ceiling_point> cop_w_ceiling(const model& base, std::span<const recording> recs,
                                               const cop_w_ceiling_options& o) {
  assert(!o.factor_grid.empty() && !o.filter_grid.empty());
  assert(o.lo_deg_s > 0 && o.hi_deg_s > o.lo_deg_s && o.coarse_ratio > 1 && o.fine_ratio > 1);
  std::vector<cop_w_ceiling_point> out;
  for (const factor_params& fp : o.factor_grid) {
    std::vector<std::vector<factor_values>> f;
    f.reserve(recs.size());
    for (const auto& r : recs) f.push_back(compute_factors(r, fp));
    model m = base;
    m.cop_w_factors = fp;
    cop_w_ceiling_point best{fp, 0, {}, {}};
    bool have = false;
    const auto consider = [&](double th) {
      m.cop_w_threshold_deg_s = th;
      for (const auto& pf : o.filter_grid) {
        m.cop_w_filter = pf;
        const evaluation_summary s = score(m, recs, f);
        if (!have || s.mean > best.result.mean) best = {fp, th, pf, s};
        have = true;
      }
    };
    const double scale = static_cast<double>(fp.window_n) / 10.0;
    for (double th = o.lo_deg_s * scale; th <= o.hi_deg_s * scale; th *= o.coarse_ratio) consider(th);
    const double centre = best.threshold_deg_s;
    for (double th = centre / o.coarse_ratio; th <= centre * o.coarse_ratio; th *= o.fine_ratio) consider(th);
    out.push_back(best);
  }
  return out;
}

}  // namespace insoled::core
