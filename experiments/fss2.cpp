// fss2: the crossover from squares to stripes in the f/4 patterns at Gamma = 6
// (Bizon et al. 1998, "Transitions": f*_ss2 = 1/sqrt(2) ~ 0.71, where the
// layer bottom's fall from apogee to landing over two cycles equals H). Its
// points (configs/sweeps/fss2.toml): f* = 0.55, 0.65, 0.75, 0.85 at Gamma = 6,
// N = 5.42, L = 100 D, each from a fresh start until settled or 300 cycles,
// beside the settled Figure 1 panel (g) (Gamma = 6, f* = 0.84, stripes at f/4;
// ROOT/fig1). A point counts once recorded with at least kMinCycles cycles and
// waves at f/4; the statement, fixed before the runs:
//   crossover  squares all below stripes, the crossover bracketed by the
//              highest f* with squares and the lowest with stripes; it agrees
//              when 1/sqrt(2) lies in the bracket. The bracket decides only
//              once it is at most kMaxBracket wide, twice the sweep's spacing
//              of f* (as fss's); a wider one is "not yet decided". Without
//              both classes it is "not yet decided" until the points cover
//              the band kBand (the 0.5 to 0.9) with no gap wider than
//              kMaxBracket, then "differs": the crossover is not there (a
//              rule added with fss's, before any point of this sweep ran).
// The one-ball model's f*_ss2 is in data/one_ball (make one-ball).
//
//   fss2 run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/fss2/summary.csv (one row per point), crossover.csv (the points
// that bracket, with Figure 1's) and verdict.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/crossover.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

const double kPaperCrossover = 1.0 / std::sqrt(2.0);
constexpr double kGamma = 6.0;
constexpr double kDepth = 5.42;
constexpr double kMinCycles = 100;   // as Figure 2's points
constexpr double kMaxBracket = 0.2;  // in f*: twice the sweep's spacing, 0.1
constexpr double kBand[2] = {0.5, 0.9};  // the f* the statement spans (issue: "across 0.5-0.9")

int verdict(const Sweep& sweep) {
  std::vector<ClassedPoint> points;
  read_classed_points(sweep.out_dir + "/summary.csv", "point", kGamma, kMinCycles, points);
  const std::string fig1 = std::filesystem::path(sweep.out_dir).parent_path().string() + "/fig1/summary.csv";
  read_classed_points(fig1, "panel", kGamma, kMinCycles, points);
  std::sort(points.begin(), points.end(),
            [](const ClassedPoint& a, const ClassedPoint& b) { return a.f_star < b.f_star; });
  double core_hours = 0.0;
  for (const ClassedPoint& p : points) {
    core_hours += p.core_hours;
    std::printf("f* = %.3f: %s at %s (%s)\n", p.f_star, p.pattern.c_str(), p.period.c_str(), p.source.c_str());
  }
  write_text_atomically(sweep.out_dir + "/crossover.csv",
                        classed_points_csv(points, "the recorded points at Gamma = 6 (experiments/fss2.cpp): depth N "
                                                   "and f* dimensionless, cost in core-hours"));

  const CrossoverBracket b = bracket_crossover(points, kDepth, "f/4");
  const CrossoverVerdict j =
      judge_crossover(b, kPaperCrossover, kMaxBracket, widest_gap(points, kDepth, kBand[0], kBand[1]));
  std::printf("N = %.2f: %d squares, %d stripes at f/4: crossover %s +- %s (paper %.3f): %s\n", kDepth, b.squares,
              b.stripes, j.ours.c_str(), j.uncertainty.c_str(), kPaperCrossover, j.verdict.c_str());
  std::ostringstream v;
  v << "# the f/4 square-stripe crossover at Gamma = 6, N = 5.42 (experiments/fss2.cpp); f* dimensionless; the "
       "tolerance is the bracket of the data; cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n"
    << "f/4 squares below and stripes above f* = 1/sqrt(2) at N = 5.42," << fixed(kPaperCrossover, 4) << ','
    << j.ours << ',' << j.uncertainty << ',' << j.tolerance << ',' << j.verdict << ',' << core_hours << '\n';
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv,
                    {"fss2", "fss2: the f/4 square-stripe crossover against f* at Gamma = 6, N = 5.42",
                     "configs/sweeps/fss2.toml", verdict});
}
