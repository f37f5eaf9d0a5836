// aspect_ratio: the box size (Bizon et al. 1998), Figure 2's shallow points
// (N = 2.71, Gamma = 3) at f* = 0.2 and 0.15 in L = 200 D
// (configs/sweeps/aspect_ratio.toml) beside the same points in L = 100 D
// (ROOT/fig2). The statement, per f*, fixed before the runs: lambda in the
// larger box within kLambdaTolerance of lambda in the smaller, unless lambda
// exceeds half the smaller box (then the paper expects a difference, and it is
// reported, not judged). A point counts once recorded with at least kMinCycles
// cycles; a flat point's wavelength is the peak of a featureless spectrum and
// is shown, not judged.
//
//   aspect_ratio run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/aspect_ratio/summary.csv (one row per point) and verdict.csv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/recorded.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kLambdaTolerance = 0.05;  // relative
constexpr double kMinCycles = 100;         // as Figure 2's points
constexpr double kSmallerBox = 100.0;      // D: Figure 2's, the paper's (its sweep runs some f* in a wider box too)

bool recorded(const CsvTable& t, std::size_t r) {
  return row_recorded(t, r) && t.number(r, "cycles") >= kMinCycles;
}

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  const std::string fig2_path = std::filesystem::path(sweep.out_dir).parent_path().string() + "/fig2/summary.csv";
  const bool have_fig2 = std::filesystem::exists(fig2_path);
  const CsvTable small = have_fig2 ? CsvTable::read(fig2_path) : t;
  std::ostringstream v;
  v << "# the box size at N = 2.71, Gamma = 3 (experiments/aspect_ratio.cpp): lambda in L = 200 D relative to "
       "L = 100 D (data/fig2); cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Scene& scene = sweep.points[find_point(sweep, t.cell(r, "point"))].scene;
    std::size_t s = small.rows();
    for (std::size_t k = 0; have_fig2 && k < small.rows(); ++k)
      if (std::abs(small.number(k, "f_star") - scene.f_star) < 1e-9 &&
          std::abs(small.number(k, "depth") - scene.depth()) < 0.01 && small.number(k, "seed") == scene.seed &&
          small.number(k, "box") == kSmallerBox)
        s = k;
    const bool both = recorded(t, r) && s < small.rows() && recorded(small, s);
    std::string verdict = "not yet decided", change, error;
    double cost = t.number(r, "core_hours");
    if (both) {
      cost += small.number(s, "core_hours");
      const RecordedWavelength a{small.cell(s, "pattern"), small.number(s, "lambda"), small.number(s, "lambda_spread")};
      const RecordedWavelength b{t.cell(r, "pattern"), t.number(r, "lambda"), t.number(r, "lambda_spread")};
      const RelativeChange c = relative_drop(a, b);
      change = fixed(-c.value, 3);
      error = fixed(c.error, 3);
      if (a.pattern == "flat" || b.pattern == "flat") verdict = "not judged (a flat layer)";
      else if (a.lambda > 0.5 * small.number(s, "box")) verdict = "not judged (lambda > L/2 of the smaller box)";
      else verdict = std::abs(c.value) <= kLambdaTolerance ? "agrees" : "differs";
      std::printf("f* = %.3g: lambda %.2f D (%s) in L = %g D against %.2f D (%s) in L = %g D: %+.1f %% +- %.1f: %s\n",
                  scene.f_star, b.lambda, b.pattern.c_str(), scene.box, a.lambda, a.pattern.c_str(),
                  small.number(s, "box"), -100.0 * c.value, 100.0 * c.error, verdict.c_str());
    } else {
      std::printf("f* = %.3g: not yet recorded in both boxes\n", scene.f_star);
    }
    v << "f* = " << scene.f_star << ": lambda in L = " << scene.box << " D as in L = 100 D (relative change),0,"
      << change << ',' << error << ',' << kLambdaTolerance << ',' << verdict << ',' << cost << '\n';
  }
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"aspect_ratio", "aspect_ratio: lambda in L = 200 D against L = 100 D at N = 2.71",
                                 "configs/sweeps/aspect_ratio.toml", verdict});
}
