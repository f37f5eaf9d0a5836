// restitution_law: the insensitivity of the pattern to the low-speed branch of
// the restitution law e(v) = 1 - B v^alpha below v0 (Bizon et al. 1998), at
// the friction point Gamma = 3, f* = 0.534, N = 5.42, L = 100 D
// (configs/sweeps/restitution_law.toml): alpha = 0.5 and 1.0 at v0 = 1, and
// v0 = 1/3 and 3 at alpha = 0.75, each beside the paper's law (alpha = 0.75,
// v0 = 1), which is the friction sweep's mu = 0.5 point (ROOT/mu). The
// statements, one per varied point, fixed before the runs:
//   class    the same class as the paper's law;
//   lambda   |lambda / lambda_paper's law - 1| within kLambdaTolerance (a flat
//            layer has no wavelength, which contradicts the statement).
// A point counts once it is recorded with at least kMinCycles cycles, as in
// Figure 2 (experiments/fig2.cpp).
//
//   restitution_law run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/restitution_law/summary.csv (one row per point) and verdict.csv.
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

struct Reading {
  bool recorded = false;
  std::string pattern;
  double lambda = 0.0, spread = 0.0, core_hours = 0.0;
};

Reading reading(const CsvTable& t, std::size_t r) {
  const bool recorded = row_recorded(t, r) && t.number(r, "cycles") >= kMinCycles;
  return {recorded, t.cell(r, "pattern"), t.number(r, "lambda"), t.number(r, "lambda_spread"),
          t.number(r, "core_hours")};
}

// The paper's law: the friction sweep's mu = 0.5 point, beside this sweep's folder.
Reading paper_law(const Sweep& sweep) {
  const std::string path = std::filesystem::path(sweep.out_dir).parent_path().string() + "/mu/summary.csv";
  if (!std::filesystem::exists(path)) return {};
  const CsvTable t = CsvTable::read(path);
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.cell(r, "point").find("_mu0.5_") != std::string::npos) return reading(t, r);
  return {};
}

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  const Reading base = paper_law(sweep);
  std::printf("the paper's law (alpha 0.75, v0 1; the friction sweep's mu = 0.5 point): %s\n",
              base.recorded ? (base.pattern + ", lambda " + fixed(base.lambda, 2) + " D").c_str() : "not recorded yet");
  std::ostringstream v;
  v << "# the low-speed restitution law at Gamma = 3, f* = 0.534, N = 5.42 (experiments/restitution_law.cpp); "
       "lambda relative to the paper's law; cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const Scene& scene = sweep.points[find_point(sweep, t.cell(r, "point"))].scene;
    const std::string law = "alpha " + fixed(scene.contact.restitution.alpha, 2) + " and v0 " +
                            fixed(scene.contact.restitution.v0, 3);
    const Reading here = reading(t, r);
    std::string class_verdict = "not yet decided", lambda_verdict = "not yet decided", change, error;
    if (here.recorded && base.recorded) {
      class_verdict = here.pattern == base.pattern ? "agrees" : "differs";
      if (here.pattern == "flat" || base.pattern == "flat") {
        lambda_verdict = "differs";
        change = "no wavelength (a flat layer)";
      } else {
        const RelativeChange c = relative_drop({base.pattern, base.lambda, base.spread},
                                               {here.pattern, here.lambda, here.spread});
        change = fixed(-c.value, 3);
        error = fixed(c.error, 3);
        lambda_verdict = std::abs(c.value) <= kLambdaTolerance ? "agrees" : "differs";
      }
    }
    const double cost = here.core_hours + base.core_hours;
    std::printf("%-40s %s: %s, lambda %s D%s; class %s, lambda %s\n", t.cell(r, "point").c_str(), law.c_str(),
                here.pattern.c_str(), fixed(here.lambda, 2).c_str(), here.recorded ? "" : " (not recorded yet)",
                class_verdict.c_str(), lambda_verdict.c_str());
    v << law << ": the class of the paper's law,," << here.pattern << ",,," << class_verdict << ',' << cost << '\n'
      << law << ": lambda as with the paper's law (relative change),0," << change << ',' << error << ','
      << kLambdaTolerance << ',' << lambda_verdict << ',' << cost << '\n';
  }
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv,
                    {"restitution_law",
                     "restitution_law: alpha and v0 of the low-speed restitution at Gamma = 3, f* = 0.534, N = 5.42",
                     "configs/sweeps/restitution_law.toml", verdict});
}
