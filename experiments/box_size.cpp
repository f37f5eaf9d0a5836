// box_size: what a smaller box and another seed do to the wavelength and the
// class, the part of the cost against error that the committed runs cannot
// give (experiments/cost_error.cpp measures cycles and windows; it calls its
// reference "the converged value, not the truth, which only seeds and boxes
// can give"). Points (configs/sweeps/box_size.toml): N = 5.42, Gamma = 3,
// f* = 0.3, 0.44 and 0.8 in L = 40 and 60 D, seeds 1 and 2, each until settled
// or 300 cycles as Figure 2's points, beside the same f* in L = 100 D: the
// Figure 2 sweep's point (ROOT/fig2, seed 1) or else the Figure 1 panel
// (ROOT/fig1). The statements per point, fixed before the runs:
//   lambda  |lambda / lambda(L = 100 D) - 1| within kLambdaTolerance, the
//           settle rule's tolerance (a flat layer has no wavelength: differs);
//   class   the class of L = 100 D.
// Per f* and box, the two seeds' relative difference of lambda is reported.
// Each row gives L/lambda: the claims use a smaller box only where these
// verdicts agree and it holds three wavelengths or more.
//
//   box_size run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/box_size/summary.csv (one row per point) and verdict.csv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/recorded.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kLambdaTolerance = 0.05;  // relative, as the settle rule's
constexpr double kMinCycles = 100;         // as Figure 2's points
constexpr double kReferenceBox = 100.0;    // D, the paper's

struct Reading {
  bool recorded = false;
  std::string pattern, source;
  double lambda = 0.0, spread = 0.0, core_hours = 0.0;
};

// The point at f* in L = 100 D, seed 1: Figure 2's row, else Figure 1's panel.
Reading reference(const std::string& root, double f_star, double depth) {
  const std::string fig2 = root + "/fig2/summary.csv", fig1 = root + "/fig1/summary.csv";
  if (std::filesystem::exists(fig2)) {
    const CsvTable t = CsvTable::read(fig2);
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (std::abs(t.number(r, "f_star") - f_star) < 1e-9 && std::abs(t.number(r, "depth") - depth) < 0.01 &&
          t.number(r, "box") == kReferenceBox && t.number(r, "seed") == 1 && row_recorded(t, r) &&
          t.number(r, "cycles") >= kMinCycles)
        return {true, t.cell(r, "pattern"), "fig2 " + t.cell(r, "point"), t.number(r, "lambda"),
                t.number(r, "lambda_spread"), t.number(r, "core_hours")};
  }
  if (std::filesystem::exists(fig1)) {
    const CsvTable t = CsvTable::read(fig1);
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (std::abs(t.number(r, "f_star") - f_star) < 1e-9 && std::abs(row_depth(t, r) - depth) < 0.01 &&
          std::abs(t.number(r, "gamma") - 3.0) < 1e-9 && t.cell(r, "settled") == "yes")
        return {true, t.cell(r, "pattern"), "fig1 panel " + t.cell(r, "panel"), t.number(r, "lambda"), 0.0,
                t.number(r, "wall_s") / 3600.0};
    }
  }
  return {};
}

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  const std::string root = std::filesystem::path(sweep.out_dir).parent_path().string();
  std::ostringstream v;
  v << "# the box and the seed at N = 5.42, Gamma = 3 (experiments/box_size.cpp): lambda relative to L = 100 D; "
       "cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  std::map<std::pair<double, double>, std::vector<double>> by_seed;  // (f*, L) -> recorded lambdas
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Scene& scene = sweep.points[find_point(sweep, t.cell(r, "point"))].scene;
    const bool here = row_recorded(t, r) && t.number(r, "cycles") >= kMinCycles;
    const Reading ref = reference(root, scene.f_star, scene.depth());
    const std::string where = "f* = " + fixed(scene.f_star, 2) + " in L = " + fixed(scene.box, 0) + " D seed " +
                              std::to_string(scene.seed);
    std::string lambda_verdict = "not yet decided", class_verdict = "not yet decided", change, error;
    const double lambda = t.number(r, "lambda");
    if (here) by_seed[{scene.f_star, scene.box}].push_back(lambda);
    if (here && ref.recorded) {
      class_verdict = t.cell(r, "pattern") == ref.pattern ? "agrees" : "differs";
      if (t.cell(r, "pattern") == "flat" || ref.pattern == "flat") {
        lambda_verdict = "differs";
        change = "no wavelength (a flat layer)";
      } else {
        const RelativeChange c =
            relative_drop({ref.pattern, ref.lambda, ref.spread}, {t.cell(r, "pattern"), lambda, t.number(r, "lambda_spread")});
        change = fixed(-c.value, 3);
        error = fixed(c.error, 3);
        lambda_verdict = std::abs(c.value) <= kLambdaTolerance ? "agrees" : "differs";
      }
    }
    const double cost = t.number(r, "core_hours") + (ref.recorded ? ref.core_hours : 0.0);
    std::printf("%-34s %s, lambda %s D (L/lambda %s) against %s (%s, %s D): lambda %s, class %s\n", where.c_str(),
                here ? t.cell(r, "pattern").c_str() : "not recorded", fixed(lambda, 2).c_str(),
                here ? fixed(scene.box / lambda, 1).c_str() : "", ref.recorded ? ref.source.c_str() : "no reference",
                ref.pattern.c_str(), fixed(ref.lambda, 2).c_str(), lambda_verdict.c_str(), class_verdict.c_str());
    v << where << ": lambda as in L = 100 D (relative change),0," << change << ',' << error << ','
      << kLambdaTolerance << ',' << lambda_verdict << ',' << cost << '\n'
      << where << ": the class of L = 100 D," << ref.pattern << ',' << (here ? t.cell(r, "pattern") : "") << ",,,"
      << class_verdict << ',' << cost << '\n'
      << where << ": wavelengths in the box (L/lambda),," << (here ? fixed(scene.box / lambda, 1) : "") << ",,,"
      << (here ? "reported" : "not yet decided") << ",\n";
  }
  for (const auto& [key, lambdas] : by_seed) {
    if (lambdas.size() < 2) continue;
    const double spread = std::abs(lambdas[0] - lambdas[1]) / (0.5 * (lambdas[0] + lambdas[1]));
    std::printf("f* = %.2f in L = %.0f D: the two seeds' lambda differ by %.1f %%\n", key.first, key.second,
                100.0 * spread);
    v << "f* = " << fixed(key.first, 2) << " in L = " << fixed(key.second, 0)
      << " D: the two seeds' lambda (relative difference),," << fixed(spread, 3) << ",,,reported,\n";
  }
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv,
                    {"box_size", "box_size: lambda and the class in L = 40 and 60 D against 100 D, two seeds",
                     "configs/sweeps/box_size.toml", verdict});
}
