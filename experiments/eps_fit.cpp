// eps_fit: the fit of the restitution coefficient epsilon in Bizon et al.
// (1998), at Gamma = 3, f* = 0.205, N = 2.71 in L = 100 D with epsilon from 0.5
// to 0.8 (configs/sweeps/eps_fit.toml). The statements:
//   drop     "An increase of epsilon from 0.5 to 0.8 produces a 30% decrease in
//            the wavelength": 1 - lambda(0.8)/lambda(0.5) within kDropTolerance
//            of 0.30 (the paper gives one figure), fixed before the runs;
//   ordered  lambda falls at every step of epsilon (reported beside it);
//   matches  "epsilon = 0.7 ... matches experiment": the experiment's lambda at
//            this point is only drawn in the paper's Figure 2, not given in its
//            text, so ours is reported and the statement is not decided here;
//   selects  which epsilon a measured lambda selects: the inverse of the curve,
//            by the slope of a straight line through the recorded lambda(epsilon),
//            reported as the spread in epsilon of a lambda known to 1 %;
//   friction "lambda does not depend on mu" there: lambda at mu = 0.25 within
//            kFrictionTolerance of lambda at mu = 0.5, both at epsilon = 0.7.
// A point counts once it is recorded (settled, or at its cap) with at least
// kMinCycles cycles, as in Figure 2 (experiments/fig2.cpp); a flat point has no
// wavelength, which contradicts the paper's fit.
//
//   eps_fit run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/eps_fit/summary.csv (one row per epsilon) and verdict.csv.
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

constexpr double kPaperDrop = 0.30;
constexpr double kDropTolerance = 0.10;  // absolute, on the relative drop
constexpr double kMinCycles = 100;       // as Figure 2's points (experiments/fig2.cpp)
constexpr double kFrictionTolerance = 0.05;  // relative, on lambda(mu = 0.25) / lambda(mu = 0.5) - 1
constexpr double kDefaultMu = 0.5;

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  double core_hours = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) core_hours += t.number(r, "core_hours");
  const auto by_epsilon = recorded_wavelengths(
      sweep, t, kMinCycles, [](const Scene& s) { return s.contact.restitution.epsilon; },
      [](const Scene& s) { return s.contact.mu == kDefaultMu; });
  const auto by_mu = recorded_wavelengths(
      sweep, t, kMinCycles, [](const Scene& s) { return s.contact.mu; },
      [](const Scene& s) { return s.contact.mu != kDefaultMu; });

  std::ostringstream v;
  v << "# the epsilon fit at Gamma = 3, f* = 0.205, N = 2.71 (experiments/eps_fit.cpp); lambda in D; cost in "
       "core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";

  const auto low = by_epsilon.find(0.5), high = by_epsilon.find(0.8);
  std::string drop_verdict = "not yet decided", drop = "", drop_error = "";
  if (low != by_epsilon.end() && high != by_epsilon.end()) {
    const RecordedWavelength &a = low->second, &b = high->second;
    if (a.pattern == "flat" || b.pattern == "flat") {
      drop = std::string("no wavelength: ") + (a.pattern == "flat" ? "flat at 0.5" : "") +
             (a.pattern == "flat" && b.pattern == "flat" ? " and " : "") + (b.pattern == "flat" ? "flat at 0.8" : "");
      drop_verdict = "differs";
    } else {
      const RelativeChange change = relative_drop(a, b);
      drop = fixed(change.value, 3);
      drop_error = fixed(change.error, 3);
      drop_verdict = std::abs(change.value - kPaperDrop) <= kDropTolerance ? "agrees" : "differs";
    }
  }
  std::printf("epsilon 0.5 -> 0.8: relative drop of lambda %s +- %s (paper %.2f, tolerance %.2f): %s\n", drop.c_str(),
              drop_error.c_str(), kPaperDrop, kDropTolerance, drop_verdict.c_str());
  v << "lambda falls by 30 % from epsilon 0.5 to 0.8," << kPaperDrop << ',' << drop << ',' << drop_error << ','
    << kDropTolerance << ',' << drop_verdict << ',' << core_hours << '\n';

  // Ordered: lambda falls at every recorded step of epsilon that has a wavelength.
  int steps = 0, falls = 0;
  const RecordedWavelength* previous = nullptr;
  for (const auto& [epsilon, w] : by_epsilon) {
    if (w.pattern == "flat") continue;
    if (previous) {
      ++steps;
      falls += w.lambda < previous->lambda;
    }
    previous = &w;
  }
  v << "lambda falls at every step of epsilon,yes," << falls << " of " << steps << " steps,,,"
    << (steps == 0 ? "not yet decided" : "reported") << ',' << core_hours << '\n';

  const auto fitted = by_epsilon.find(0.7);
  const std::string ours = fitted == by_epsilon.end()   ? std::string("not yet run")
                           : fitted->second.pattern == "flat" ? std::string("flat")
                                                        : fixed(fitted->second.lambda, 2);
  v << "epsilon = 0.7 matches the experiment's lambda,in Figure 2 only," << ours << ','
    << (fitted == by_epsilon.end() || !std::isfinite(fitted->second.spread) ? "" : fixed(fitted->second.spread, 2))
    << ",,not decided (the experiment's value is not in the text)," << core_hours << '\n';
  std::printf("epsilon = 0.7: lambda %s%s; the experiment's value is drawn in Figure 2 only: not decided\n",
              ours.c_str(), fitted == by_epsilon.end() || fitted->second.pattern == "flat" ? "" : " D");

  // Selects: the least-squares slope of lambda against epsilon, and the spread
  // in epsilon of a lambda known to 1 % at the fitted epsilon.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [epsilon, w] : by_epsilon)
    if (w.pattern != "flat") {
      n += 1;
      sx += epsilon;
      sy += w.lambda;
      sxx += epsilon * epsilon;
      sxy += epsilon * w.lambda;
    }
  std::string resolution, slope_text;
  if (n >= 3 && fitted != by_epsilon.end() && fitted->second.pattern != "flat") {
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    slope_text = fixed(slope, 2);
    resolution = fixed(0.01 * fitted->second.lambda / std::abs(slope), 3);
  }
  std::printf("d lambda / d epsilon %s D: a lambda known to 1 %% selects epsilon to +- %s\n", slope_text.c_str(),
              resolution.c_str());
  v << "the epsilon a lambda known to 1 % selects (+- in epsilon; d lambda/d epsilon " << slope_text
    << " D),," << resolution << ",,," << (resolution.empty() ? "not yet decided" : "reported") << ',' << core_hours
    << '\n';

  // Friction: mu = 0.25 against the default at epsilon = 0.7.
  const auto low_mu = by_mu.find(0.25);
  std::string friction_verdict = "not yet decided", friction, friction_error;
  if (low_mu != by_mu.end() && fitted != by_epsilon.end()) {
    if (low_mu->second.pattern == "flat" || fitted->second.pattern == "flat") {
      friction = "no wavelength (a flat layer)";
      friction_verdict = "differs";
    } else {
      const RelativeChange change = relative_drop(fitted->second, low_mu->second);
      friction = fixed(-change.value, 3);
      friction_error = fixed(change.error, 3);
      friction_verdict = std::abs(change.value) <= kFrictionTolerance ? "agrees" : "differs";
    }
  }
  std::printf("epsilon = 0.7, mu 0.5 -> 0.25: relative change of lambda %s +- %s (tolerance %.2f): %s\n",
              friction.c_str(), friction_error.c_str(), kFrictionTolerance, friction_verdict.c_str());
  v << "lambda at mu = 0.25 as at mu = 0.5 (epsilon = 0.7; relative change),0," << friction << ','
    << friction_error << ',' << kFrictionTolerance << ',' << friction_verdict << ',' << core_hours << '\n';
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"eps_fit", "eps_fit: the fit of epsilon at Gamma = 3, f* = 0.205, N = 2.71",
                                 "configs/sweeps/eps_fit.toml", verdict});
}
