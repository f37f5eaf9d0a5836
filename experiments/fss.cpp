// fss: the crossover from squares to stripes at Gamma = 3 (Bizon et al. 1998,
// "Transitions"): squares below f*_ss = 1/sqrt(8) ~ 0.354, stripes above, and
// "f*_ss has been found to be independent of N". No runs of its own: it reads
// the recorded points at Gamma = 3 of the Figure 2 sweep (data/fig2, by
// Figure 2's rule: recorded with at least 100 cycles) and the settled Figure 1
// panels at Gamma = 3 (data/fig1).
//   crossover  per depth: the squares must all lie below the stripes; the
//              crossover is bracketed by the highest f* with squares and the
//              lowest with stripes, and agrees when 1/sqrt(8) lies in that
//              bracket. The bracket decides only once it is at most
//              kMaxBracket wide, twice the sweep's spacing of f* over 0.25 to
//              0.5 (configs/sweeps/fig2.toml): a wider one is "not yet decided";
//   depth      "independent of N": the two depths' brackets overlap.
// Points of other classes (flat, disordered, hexagons) bracket nothing and are
// listed. The one-ball model's f*_ss is in data/one_ball (make one-ball).
//
//   fss [--root data]
// Writes ROOT/fss/summary.csv (the points used) and ROOT/fss/verdict.csv.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>

#include "model/engine/scene.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"

using namespace granular;

namespace {

const double kPaperCrossover = 1.0 / std::sqrt(8.0);
constexpr double kGamma = 3.0;
constexpr double kMinCycles = 100;  // Figure 2's rule (experiments/fig2.cpp)
constexpr double kMaxBracket = 0.1;  // in f*: twice the Figure 2 sweep's spacing, 0.05

struct Point {
  double depth = 0.0, f_star = 0.0, core_hours = 0.0;
  std::string pattern, source, commit;
};

// The points at Gamma = 3 of one summary: recorded with kMinCycles cycles
// (sweep points) or settled (Figure 1 panels).
void read_points(const std::string& path, const std::string& name_column, std::vector<Point>& points) {
  if (!std::filesystem::exists(path)) return;
  const CsvTable t = CsvTable::read(path);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (std::abs(t.number(r, "gamma") - kGamma) > 1e-9) continue;
    const bool settled = t.cell(r, "settled") == "yes";
    const bool at_cap = t.has("cap") && t.number(r, "cycles") >= t.number(r, "cap");
    if (!(settled || at_cap) || t.number(r, "cycles") < kMinCycles) continue;
    // The depth N = H/D: a sweep's column, or from P in L = 100 D for a panel.
    Scene panel;
    panel.particles = static_cast<std::int64_t>(t.number(r, "particles"));
    panel.box = t.number(r, "box");
    const double depth = t.has("depth") ? t.number(r, "depth") : panel.depth();
    const double hours = t.has("core_hours") ? t.number(r, "core_hours") : t.number(r, "wall_s") / 3600.0;
    points.push_back({std::round(depth * 100.0) / 100.0, t.number(r, "f_star"), hours, t.cell(r, "pattern"),
                      path + ": " + t.cell(r, name_column), t.has("commit") ? t.cell(r, "commit") : ""});
  }
}

struct Bracket {
  double highest_squares = -std::numeric_limits<double>::infinity();
  double lowest_stripes = std::numeric_limits<double>::infinity();
  int squares = 0, stripes = 0;
  [[nodiscard]] bool found() const { return squares > 0 && stripes > 0; }
  [[nodiscard]] bool ordered() const { return highest_squares < lowest_stripes; }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fss: the square-stripe crossover at Gamma = 3 from the recorded points"};
  std::string root = "data";
  app.add_option("--root", root, "the data tree");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<Point> points;
    read_points(root + "/fig2/summary.csv", "point", points);
    read_points(root + "/fig1/summary.csv", "panel", points);
    std::sort(points.begin(), points.end(),
              [](const Point& a, const Point& b) { return std::tie(a.depth, a.f_star) < std::tie(b.depth, b.f_star); });
    std::ostringstream used;
    used << "# the recorded points at Gamma = 3 (experiments/fss.cpp): depth N and f* dimensionless, cost in "
            "core-hours\n"
         << "depth,f_star,pattern,core_hours,source,commit\n";
    std::map<double, Bracket> by_depth;
    double core_hours = 0.0;
    for (const Point& p : points) {
      core_hours += p.core_hours;
      used << p.depth << ',' << p.f_star << ',' << p.pattern << ',' << number_or_empty(p.core_hours) << ",\""
           << p.source << "\"," << p.commit << '\n';
      Bracket& b = by_depth[p.depth];
      if (p.pattern == "squares") b.highest_squares = std::max(b.highest_squares, p.f_star), ++b.squares;
      if (p.pattern == "stripes") b.lowest_stripes = std::min(b.lowest_stripes, p.f_star), ++b.stripes;
    }
    std::filesystem::create_directories(root + "/fss");
    write_text_atomically(root + "/fss/summary.csv", used.str());

    std::ostringstream v;
    v << "# the square-stripe crossover at Gamma = 3 (experiments/fss.cpp); f* dimensionless; the tolerance is "
         "the bracket of the data\n"
      << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
    std::vector<std::pair<double, double>> brackets;
    for (const double depth : {2.71, 5.42}) {
      const auto it = by_depth.find(depth);
      const Bracket b = it == by_depth.end() ? Bracket{} : it->second;
      std::string ours, uncertainty, tolerance, verdict = "not yet decided";
      if (b.found() && !b.ordered()) {
        ours = "squares up to f* = " + fixed(b.highest_squares, 3) + "; stripes from " + fixed(b.lowest_stripes, 3);
        verdict = "differs";
      } else if (b.found() && b.lowest_stripes - b.highest_squares > kMaxBracket) {
        ours = "between " + fixed(b.highest_squares, 3) + " and " + fixed(b.lowest_stripes, 3);
        tolerance = "a bracket of at most " + fixed(kMaxBracket, 2);
      } else if (b.found()) {
        const double mid = 0.5 * (b.highest_squares + b.lowest_stripes), half = 0.5 * (b.lowest_stripes - b.highest_squares);
        ours = fixed(mid, 3);
        uncertainty = fixed(half, 3);
        tolerance = fixed(b.highest_squares, 3) + " .. " + fixed(b.lowest_stripes, 3);
        verdict = kPaperCrossover > b.highest_squares && kPaperCrossover < b.lowest_stripes ? "agrees" : "differs";
        brackets.emplace_back(b.highest_squares, b.lowest_stripes);
      } else {
        ours = std::to_string(b.squares) + " points of squares and " + std::to_string(b.stripes) + " of stripes";
      }
      std::printf("N = %.2f: %d squares, %d stripes: crossover %s +- %s (paper %.3f): %s\n", depth, b.squares,
                  b.stripes, ours.c_str(), uncertainty.c_str(), kPaperCrossover, verdict.c_str());
      v << "squares below and stripes above f* = 1/sqrt(8) at N = " << depth << ',' << fixed(kPaperCrossover, 4) << ','
        << ours << ',' << uncertainty << ',' << tolerance << ',' << verdict << ',' << core_hours << '\n';
    }
    const bool both = brackets.size() == 2;
    const bool overlap = both && std::max(brackets[0].first, brackets[1].first) < std::min(brackets[0].second, brackets[1].second);
    v << "f*_ss independent of N,yes," << (both ? (overlap ? "the brackets overlap" : "the brackets are apart") : "")
      << ",,," << (both ? (overlap ? "agrees" : "differs") : "not yet decided") << ',' << core_hours << '\n';
    write_text_atomically(root + "/fss/verdict.csv", v.str());
    std::printf("%s/fss/verdict.csv written (%zu points at Gamma = 3)\n", root.c_str(), points.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fss: %s\n", e.what());
    return 2;
  }
}
