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
//              0.5 (configs/sweeps/fig2.toml): a wider one is "not yet decided".
//              A depth without both classes is "not yet decided" until its
//              points cover the band kBand (the 0.25 to 0.5) with no
//              gap wider than kMaxBracket; then "differs": the crossover is
//              not there (this case was given its rule after Figure 2's
//              N = 2.71 points were recorded, flat from f* = 0.3 to 1.0,
//              which the bracket alone could never decide);
//   depth      "independent of N": the two depths' brackets overlap; a depth
//              with no crossover in its covered band differs.
// Points of other classes (flat, disordered, hexagons), or whose waves are not
// at f/2, bracket nothing and are listed (model/run/crossover.hpp, shared with
// fss2). The one-ball model's f*_ss is in data/one_ball (make one-ball).
//
//   fss [--root data]
// Writes ROOT/fss/summary.csv (the points used) and ROOT/fss/verdict.csv.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/crossover.hpp"

using namespace granular;

namespace {

const double kPaperCrossover = 1.0 / std::sqrt(8.0);
constexpr double kGamma = 3.0;
constexpr double kMinCycles = 100;   // Figure 2's rule (experiments/fig2.cpp)
constexpr double kMaxBracket = 0.1;  // in f*: twice the Figure 2 sweep's spacing, 0.05
constexpr double kBand[2] = {0.25, 0.5};  // the f* the statement spans (issue: "across 0.25-0.5")

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fss: the square-stripe crossover at Gamma = 3 from the recorded points"};
  std::string root = "data";
  app.add_option("--root", root, "the data tree");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<ClassedPoint> points;
    read_classed_points(root + "/fig2/summary.csv", "point", kGamma, kMinCycles, points);
    read_classed_points(root + "/fig1/summary.csv", "panel", kGamma, kMinCycles, points);
    std::sort(points.begin(), points.end(), [](const ClassedPoint& a, const ClassedPoint& b) {
      return std::tie(a.depth, a.f_star) < std::tie(b.depth, b.f_star);
    });
    double core_hours = 0.0;
    for (const ClassedPoint& p : points) core_hours += p.core_hours;
    std::filesystem::create_directories(root + "/fss");
    write_text_atomically(root + "/fss/summary.csv",
                          classed_points_csv(points, "the recorded points at Gamma = 3 (experiments/fss.cpp): depth N "
                                                     "and f* dimensionless, cost in core-hours"));

    std::ostringstream v;
    v << "# the square-stripe crossover at Gamma = 3 (experiments/fss.cpp); f* dimensionless; the tolerance is "
         "the bracket of the data\n"
      << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
    std::vector<CrossoverBracket> decided;
    std::string missing;  // the depths whose covered band holds no crossover
    for (const double depth : {2.71, 5.42}) {
      const CrossoverBracket b = bracket_crossover(points, depth, "f/2");
      const double gap = widest_gap(points, depth, kBand[0], kBand[1]);
      const CrossoverVerdict j = judge_crossover(b, kPaperCrossover, kMaxBracket, gap);
      std::printf("N = %.2f: %d squares, %d stripes (widest gap in f* %.2f .. %.2f: %.3f): crossover %s +- %s "
                  "(paper %.3f): %s\n",
                  depth, b.squares, b.stripes, kBand[0], kBand[1], gap, j.ours.c_str(), j.uncertainty.c_str(),
                  kPaperCrossover, j.verdict.c_str());
      v << "squares below and stripes above f* = 1/sqrt(8) at N = " << depth << ',' << fixed(kPaperCrossover, 4) << ','
        << j.ours << ',' << j.uncertainty << ',' << j.tolerance << ',' << j.verdict << ',' << core_hours << '\n';
      if (!j.uncertainty.empty()) decided.push_back(b);
      if (!b.found() && j.verdict == "differs") missing += (missing.empty() ? "" : " and ") + fixed(depth, 2);
    }
    const bool both = decided.size() == 2;
    const bool overlap = both && std::max(decided[0].highest_squares, decided[1].highest_squares) <
                                     std::min(decided[0].lowest_stripes, decided[1].lowest_stripes);
    const std::string ours = !missing.empty() ? "no crossover at N = " + missing
                             : both           ? (overlap ? "the brackets overlap" : "the brackets are apart")
                                              : "";
    const std::string verdict = !missing.empty() ? "differs"
                                : both           ? (overlap ? "agrees" : "differs")
                                                 : "not yet decided";
    v << "f*_ss independent of N,yes," << ours << ",,," << verdict << ',' << core_hours << '\n';
    write_text_atomically(root + "/fss/verdict.csv", v.str());
    std::printf("%s/fss/verdict.csv written (%zu points at Gamma = 3)\n", root.c_str(), points.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fss: %s\n", e.what());
    return 2;
  }
}
