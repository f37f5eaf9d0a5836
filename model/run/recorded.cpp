#include "model/run/recorded.hpp"

#include <cmath>
#include <cstdio>

namespace granular {

bool row_recorded(const CsvTable& summary, std::size_t row) {
  return summary.cell(row, "settled") == "yes" || summary.number(row, "cycles") >= summary.number(row, "cap");
}

double row_depth(const CsvTable& summary, std::size_t row) {
  if (summary.has("depth")) return summary.number(row, "depth");
  return layer_depth(static_cast<std::int64_t>(summary.number(row, "particles")), summary.number(row, "box"));
}

std::map<double, RecordedWavelength> recorded_wavelengths(const Sweep& sweep, const CsvTable& summary,
                                                          double min_cycles,
                                                          const std::function<double(const Scene&)>& parameter,
                                                          const std::function<bool(const Scene&)>& include) {
  std::map<double, RecordedWavelength> out;
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    const Scene& scene = sweep.points[find_point(sweep, summary.cell(r, "point"))].scene;
    if (include && !include(scene)) continue;
    const bool recorded = row_recorded(summary, r);
    std::printf("%-40s %s cycles: %s, lambda %s D (spread %s)%s\n", summary.cell(r, "point").c_str(),
                summary.cell(r, "cycles").c_str(), summary.cell(r, "pattern").c_str(),
                summary.cell(r, "lambda").c_str(), summary.cell(r, "lambda_spread").c_str(),
                recorded ? "" : " (not recorded yet)");
    if (!recorded || summary.number(r, "cycles") < min_cycles) continue;
    out[parameter(scene)] = {summary.cell(r, "pattern"), summary.number(r, "lambda"),
                             summary.number(r, "lambda_spread")};
  }
  return out;
}

RelativeChange relative_drop(const RecordedWavelength& from, const RecordedWavelength& to) {
  const double ratio = to.lambda / from.lambda;
  return {1.0 - ratio, ratio * std::hypot(from.spread / from.lambda, to.spread / to.lambda)};
}

}  // namespace granular
