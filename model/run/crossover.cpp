#include "model/run/crossover.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "model/io/csv_table.hpp"
#include "model/run/recorded.hpp"

namespace granular {

void read_classed_points(const std::string& path, const std::string& name_column, double gamma, double min_cycles,
                         std::vector<ClassedPoint>& points) {
  if (!std::filesystem::exists(path)) return;
  const CsvTable t = CsvTable::read(path);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (std::abs(t.number(r, "gamma") - gamma) > 1e-9) continue;
    const bool settled = t.cell(r, "settled") == "yes";
    const bool at_cap = t.has("cap") && t.number(r, "cycles") >= t.number(r, "cap");
    if (!(settled || at_cap) || t.number(r, "cycles") < min_cycles) continue;
    const double depth = row_depth(t, r);
    const double hours = t.has("core_hours") ? t.number(r, "core_hours") : t.number(r, "wall_s") / 3600.0;
    points.push_back({std::round(depth * 100.0) / 100.0, t.number(r, "f_star"), hours, t.cell(r, "pattern"),
                      t.cell(r, "period"), path + ": " + t.cell(r, name_column),
                      t.has("commit") ? t.cell(r, "commit") : ""});
  }
}

std::string classed_points_csv(const std::vector<ClassedPoint>& points, const std::string& comment) {
  std::ostringstream out;
  out << "# " << comment << "\n"
      << "depth,f_star,pattern,period,core_hours,source,commit\n";
  for (const ClassedPoint& p : points)
    out << p.depth << ',' << p.f_star << ',' << p.pattern << ',' << p.period << ',' << number_or_empty(p.core_hours)
        << ",\"" << p.source << "\"," << p.commit << '\n';
  return out.str();
}

CrossoverBracket bracket_crossover(const std::vector<ClassedPoint>& points, double depth, const std::string& period) {
  CrossoverBracket b;
  for (const ClassedPoint& p : points) {
    if (std::abs(p.depth - depth) > 1e-9 || (!period.empty() && p.period != period)) continue;
    if (p.pattern == "squares") b.highest_squares = std::max(b.highest_squares, p.f_star), ++b.squares;
    if (p.pattern == "stripes") b.lowest_stripes = std::min(b.lowest_stripes, p.f_star), ++b.stripes;
  }
  return b;
}

double widest_gap(const std::vector<ClassedPoint>& points, double depth, double low, double high) {
  std::vector<double> edges{low, high};
  for (const ClassedPoint& p : points)
    if (std::abs(p.depth - depth) <= 1e-9 && p.f_star > low && p.f_star < high) edges.push_back(p.f_star);
  std::sort(edges.begin(), edges.end());
  double widest = 0.0;
  for (std::size_t k = 1; k < edges.size(); ++k) widest = std::max(widest, edges[k] - edges[k - 1]);
  return widest;
}

CrossoverVerdict judge_crossover(const CrossoverBracket& b, double paper, double max_bracket, double band_gap) {
  // The f* are decimals, and their differences carry a rounding of ~1e-16
  // (0.45 - 0.35 > 0.1): a gap or bracket as wide as the bound is within it.
  const double bound = max_bracket + 1e-9;
  CrossoverVerdict v;
  v.verdict = "not yet decided";
  if (!b.found()) {
    v.ours = count_of(b.squares, "point") + " of squares and " + std::to_string(b.stripes) + " of stripes";
    if (band_gap <= bound) {
      v.tolerance = "the band covered: no gap over " + fixed(max_bracket, 2);
      v.verdict = "differs";
    }
  } else if (!b.ordered()) {
    v.ours = "squares up to f* = " + fixed(b.highest_squares, 3) + "; stripes from " + fixed(b.lowest_stripes, 3);
    v.verdict = "differs";
  } else if (b.lowest_stripes - b.highest_squares > bound) {
    v.ours = "between " + fixed(b.highest_squares, 3) + " and " + fixed(b.lowest_stripes, 3);
    v.tolerance = "a bracket of at most " + fixed(max_bracket, 2);
  } else {
    v.ours = fixed(0.5 * (b.highest_squares + b.lowest_stripes), 3);
    v.uncertainty = fixed(0.5 * (b.lowest_stripes - b.highest_squares), 3);
    v.tolerance = fixed(b.highest_squares, 3) + " .. " + fixed(b.lowest_stripes, 3);
    v.verdict = paper > b.highest_squares && paper < b.lowest_stripes ? "agrees" : "differs";
  }
  return v;
}

}  // namespace granular
