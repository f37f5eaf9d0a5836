// mu: the sensitivity of the wavelength to friction in Bizon et al. (1998), at
// Gamma = 3, f* = 0.534, N = 5.42 in L = 100 D with mu from 0 to 0.75
// (configs/sweeps/mu.toml). The statements:
//   constant  "lambda is nearly constant for mu equal to 0.25, 0.5, and 0.75":
//             (max - min)/mean of those three within kConstantTolerance;
//   drop      "for mu = 0, lambda is decreased by nearly 25%": 1 - lambda(0)/lambda(0.5)
//             within kDropTolerance of 0.25.
// Both fixed before the runs. A point counts once it is recorded with at least
// kMinCycles cycles, as in Figure 2 (experiments/fig2.cpp); a flat point has no
// wavelength, which contradicts the statement it enters.
//
//   mu run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/mu/summary.csv (one row per mu) and verdict.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/recorded.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kPaperDrop = 0.25;
constexpr double kDropTolerance = 0.10;      // absolute, on the relative drop
constexpr double kConstantTolerance = 0.10;  // (max - min)/mean over mu = 0.25, 0.5, 0.75
constexpr double kMinCycles = 100;           // as Figure 2's points

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  double core_hours = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) core_hours += t.number(r, "core_hours");
  const auto by_mu = recorded_wavelengths(sweep, t, kMinCycles, [](const Scene& s) { return s.contact.mu; });
  std::ostringstream v;
  v << "# the friction sensitivity at Gamma = 3, f* = 0.534, N = 5.42 (experiments/mu.cpp); cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";

  // Constant over mu = 0.25, 0.5, 0.75.
  std::vector<double> lambdas;
  bool flat = false;
  for (const double mu : {0.25, 0.5, 0.75})
    if (const auto it = by_mu.find(mu); it != by_mu.end()) {
      flat = flat || it->second.pattern == "flat";
      lambdas.push_back(it->second.lambda);
    }
  std::string constant = "not yet decided", spread_text;
  if (lambdas.size() == 3 && flat) {
    constant = "differs";
    spread_text = "a flat layer";
  } else if (lambdas.size() == 3) {
    double mean = 0.0;
    for (double l : lambdas) mean += l / 3.0;
    const auto [lo, hi] = std::minmax_element(lambdas.begin(), lambdas.end());
    const double spread = (*hi - *lo) / mean;
    spread_text = fixed(spread, 3);
    constant = spread <= kConstantTolerance ? "agrees" : "differs";
  }
  std::printf("mu = 0.25, 0.5, 0.75: (max - min)/mean of lambda %s (tolerance %.2f): %s\n", spread_text.c_str(),
              kConstantTolerance, constant.c_str());
  v << "lambda nearly constant for mu = 0.25 0.5 0.75 ((max - min)/mean),0," << spread_text << ",,"
    << kConstantTolerance << ',' << constant << ',' << core_hours << '\n';

  // The drop at mu = 0.
  const auto none = by_mu.find(0.0), paper = by_mu.find(0.5);
  std::string drop_verdict = "not yet decided", drop, drop_error;
  if (none != by_mu.end() && paper != by_mu.end()) {
    if (none->second.pattern == "flat" || paper->second.pattern == "flat") {
      drop = "no wavelength (a flat layer)";
      drop_verdict = "differs";
    } else {
      const RelativeChange change = relative_drop(paper->second, none->second);
      drop = fixed(change.value, 3);
      drop_error = fixed(change.error, 3);
      drop_verdict = std::abs(change.value - kPaperDrop) <= kDropTolerance ? "agrees" : "differs";
    }
  }
  std::printf("mu 0.5 -> 0: relative drop of lambda %s +- %s (paper %.2f, tolerance %.2f): %s\n", drop.c_str(),
              drop_error.c_str(), kPaperDrop, kDropTolerance, drop_verdict.c_str());
  v << "lambda 25 % smaller at mu = 0 than at 0.5," << kPaperDrop << ',' << drop << ',' << drop_error << ','
    << kDropTolerance << ',' << drop_verdict << ',' << core_hours << '\n';
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"mu", "mu: the wavelength against friction at Gamma = 3, f* = 0.534, N = 5.42",
                                 "configs/sweeps/mu.toml", verdict});
}
