// fig2: Figure 2 of Bizon et al. (1998), lambda* = lambda/H against f* at
// Gamma = 3 for N = 2.71 and 5.42 in L = 100 D (configs/sweeps/fig2.toml), and
// the paper's two statements about it:
//   collapse  "Scaling in this way collapses these data": at every f* run at both
//             depths, lambda* agrees within kCollapseTolerance of their mean
//             (relative RMS over those f*), fixed before the runs;
//   kink      "the same change in behavior at f* ~ 0.5": a continuous two-piece
//             line in log lambda* against log f* (broken_line_fit.hpp) through
//             both depths has its break within kKinkWindow of 0.5 and slopes that
//             differ by more than kSlopeSigmas standard errors.
// Points with lambda > L/2 are flagged and left out of both (the paper: the
// wavelength differs with the box only there); so are points whose box holds
// fewer than kMinWavelengthsPerBox wavelengths (box-bound: drawn, open, but not
// judged), because our own boxes move lambda well before L/2 (data/box_size:
// at 2.3 to 2.6 wavelengths per box, lambda is 19 to 46 % off its L = 100 D
// value) and the spectrum reads such waves short (spectrum.hpp: -12 % at L/2).
// Where a depth and f* were run in more than one box, the widest box's rows
// stand for it and the narrower ones are superseded (counted, not drawn):
// the wider box is the one whose lambda the box does not set. Flat points are
// left out and counted. The wavelength settles long
// before the class does: in the paper-scale Figure 1 panels lambda* is within
// 5 % of its settled value from cycle 40 to 70 while the class takes 270 to
// 640 cycles (data/cost_error/converged.csv, `make cost-error`). So a point
// counts once it is recorded (settled, or run to its cap) with at least
// kMinCycles cycles, whatever its class; summary.csv names the class of each
// point, and the verdict counts the disordered ones.
//
//   fig2 run [--jobs J] | point NAME | list | verdict   (model/run/sweep_cli.hpp)
//
// Writes data/fig2/summary.csv (one row per point), data/fig2/curve.csv (the
// points drawn, by depth and f*, with their error bars, whether box-bound and
// their box: gnuplot's input) and data/fig2/verdict.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/observe/broken_line_fit.hpp"
#include "model/run/recorded.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kCollapseTolerance = 0.15;  // relative RMS difference of lambda* between the depths
constexpr int kMinSharedFStar = 3;           // f* judged at both depths before the collapse is decided
constexpr double kPaperKink = 0.5;
constexpr double kKinkWindow = 0.1;   // "near f* ~ 0.5": the break within [0.4, 0.6]
constexpr double kSlopeSigmas = 2.0;  // the slopes differ by more than this many standard errors
constexpr double kMinCycles = 100;    // twice the cycles lambda* needed in data/cost_error/converged.csv
constexpr double kMinWavelengthsPerBox = 3.0;  // fewer: box-bound (above), drawn but left out of both statements

struct CurvePoint {
  double f_star = 0.0, lambda_star = 0.0, sigma = 0.0, box = 0.0;
  int seeds = 0;
  bool box_bound = false;  // a seed's box holds fewer than kMinWavelengthsPerBox wavelengths
};

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  const auto depth_of = [&](std::size_t r) { return std::round(t.number(r, "depth") * 100.0) / 100.0; };
  const auto box_of = [&](std::size_t r) { return t.has("box") ? t.number(r, "box") : 0.0; };
  const auto usable = [&](std::size_t r) { return row_recorded(t, r) && t.number(r, "cycles") >= kMinCycles; };
  std::map<std::pair<double, double>, double> widest_box;  // per depth and f*, over the usable rows
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (usable(r)) {
      double& w = widest_box[{depth_of(r), t.number(r, "f_star")}];
      w = std::max(w, box_of(r));
    }
  // Per depth and f*: the settled patterned points' lambda* over seeds.
  struct Acc {
    std::vector<double> values, window_spreads;
    double box = 0.0;
    bool box_bound = false;
  };
  std::map<double, std::map<double, Acc>> by_depth;
  std::map<double, std::pair<int, int>> flat_of;  // per depth: flat points, recorded points
  std::map<double, std::set<double>> f_star_recorded;  // per depth, of the recorded points
  int not_settled = 0, superseded = 0, unpatterned = 0, too_long = 0, box_bound = 0, disordered = 0;
  double core_hours = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    core_hours += t.number(r, "core_hours");
    if (!usable(r)) {
      ++not_settled;
      continue;
    }
    if (box_of(r) < widest_box.at({depth_of(r), t.number(r, "f_star")})) {
      ++superseded;
      continue;
    }
    const std::string pattern = t.cell(r, "pattern");
    auto& [flat, recorded_here] = flat_of[depth_of(r)];
    ++recorded_here;
    f_star_recorded[depth_of(r)].insert(t.number(r, "f_star"));
    if (pattern == "flat") {
      ++flat;
      ++unpatterned;
      continue;
    }
    disordered += pattern == "disordered";
    if (t.number(r, "lambda_over_box") > 0.5) {
      ++too_long;
      continue;
    }
    Acc& a = by_depth[depth_of(r)][t.number(r, "f_star")];
    a.box = box_of(r);
    if (t.number(r, "lambda_over_box") * kMinWavelengthsPerBox > 1.0) {
      ++box_bound;
      a.box_bound = true;
    }
    a.values.push_back(t.number(r, "lambda_star"));
    a.window_spreads.push_back(t.number(r, "lambda_star_spread"));
  }
  // Error bar: the window's cycle-to-cycle spread with the spread over seeds
  // (where replicas exist; elsewhere the depth's median replica spread).
  std::map<double, std::vector<CurvePoint>> curves;
  for (const auto& [depth, points] : by_depth) {
    std::vector<double> seed_spreads;
    for (const auto& [f, a] : points) {
      if (a.values.size() < 2) continue;
      double m = 0.0, v = 0.0;
      for (double x : a.values) m += x / static_cast<double>(a.values.size());
      for (double x : a.values) v += (x - m) * (x - m) / static_cast<double>(a.values.size() - 1);
      seed_spreads.push_back(std::sqrt(v));
    }
    std::sort(seed_spreads.begin(), seed_spreads.end());
    const double typical_seed = seed_spreads.empty() ? 0.0 : seed_spreads[seed_spreads.size() / 2];
    for (const auto& [f, a] : points) {
      CurvePoint c{f, 0.0, 0.0, a.box, static_cast<int>(a.values.size()), a.box_bound};
      double window = 0.0, v = 0.0;
      for (double x : a.values) c.lambda_star += x / static_cast<double>(a.values.size());
      for (double s : a.window_spreads) window += s * s / static_cast<double>(a.window_spreads.size());
      for (double x : a.values) v += (x - c.lambda_star) * (x - c.lambda_star);
      const double seed = a.values.size() > 1 ? std::sqrt(v / static_cast<double>(a.values.size() - 1)) : typical_seed;
      c.sigma = std::sqrt(window + seed * seed);
      curves[depth].push_back(c);
    }
  }
  std::ostringstream curve;
  curve << "# Figure 2: lambda* = lambda/H (dimensionless) against f* at Gamma = 3, recorded points that are not "
           "flat, with lambda <= L/2; sigma combines the window's spread and the seeds'; box_bound 1 where a box "
           "holds fewer than " << kMinWavelengthsPerBox << " wavelengths (not judged); box (D) the widest run there\n"
        << "depth,f_star,lambda_star,sigma,seeds,box_bound,box\n";
  for (const auto& [depth, points] : curves)
    for (const CurvePoint& c : points)
      curve << depth << ',' << c.f_star << ',' << c.lambda_star << ',' << c.sigma << ',' << c.seeds << ','
            << (c.box_bound ? 1 : 0) << ',' << c.box << '\n';
  write_text_atomically(sweep.out_dir + "/curve.csv", curve.str());

  std::printf("Figure 2 (%s): %zu rows; left out: %d not recorded or under %.0f cycles, %d superseded by a wider "
              "box, %d flat, %d with lambda > L/2, %d box-bound (fewer than %.0f wavelengths in the box; drawn, not "
              "judged); %d of those drawn are disordered; %.2f core-hours in all\n",
              sweep.preset.c_str(), t.rows(), not_settled, kMinCycles, superseded, unpatterned, too_long, box_bound,
              kMinWavelengthsPerBox, disordered, core_hours);
  std::ostringstream verdicts;
  verdicts << "# the statements of Figure 2 and their verdicts (experiments/fig2.cpp); cost in core-hours\n"
           << "statement,paper,ours,uncertainty,tolerance,verdict,points,cost_core_hours\n";

  // The paper's Figure 2 has a wavelength at every f* of both depths: a flat
  // point contradicts it, and it agrees once every f* the sweep plans at the
  // depth has a recorded point, none flat (a depth not yet run has a row too).
  std::map<double, std::set<double>> f_star_planned;
  for (const SweepPoint& pt : sweep.points)
    f_star_planned[std::round(pt.scene.depth() * 100.0) / 100.0].insert(pt.scene.f_star);
  for (const auto& [depth, planned] : f_star_planned) {
    const auto [flat, recorded_here] = flat_of[depth];
    const std::set<double>& recorded = f_star_recorded[depth];
    const auto missing = static_cast<std::size_t>(std::count_if(planned.begin(), planned.end(), [&](double f) {
      return std::none_of(recorded.begin(), recorded.end(), [&](double r) { return std::abs(r - f) < 1e-9; });
    }));
    std::printf("N = %.2f: %d of %d recorded points flat; %zu of its f* not yet recorded\n", depth, flat,
                recorded_here, missing);
    verdicts << "a pattern at every f* at N = " << depth << ",yes," << flat << " of " << recorded_here
             << " recorded points flat" << (missing ? "; " + std::to_string(missing) + " f* not yet recorded" : "")
             << ",,none,"
             << (flat ? "differs" : missing ? "not yet decided" : "agrees") << ',' << recorded_here << ','
             << core_hours << '\n';
  }

  // Collapse: the f* run at both depths.
  std::string collapse = "not yet decided";
  double rms = NAN;
  int shared = 0, shared_box_bound = 0;
  if (curves.size() == 2) {
    const auto& lo = curves.begin()->second;
    const auto& hi = std::next(curves.begin())->second;
    double sum = 0.0;
    for (const CurvePoint& a : lo)
      for (const CurvePoint& b : hi)
        if (std::abs(a.f_star - b.f_star) < 1e-9) {
          if (a.box_bound || b.box_bound) {
            std::printf("  f* = %.3f: lambda* %.3f (N = %.2f) and %.3f (N = %.2f): box-bound, not judged\n", a.f_star,
                        a.lambda_star, curves.begin()->first, b.lambda_star, std::next(curves.begin())->first);
            ++shared_box_bound;
            continue;
          }
          const double rel = (a.lambda_star - b.lambda_star) / (0.5 * (a.lambda_star + b.lambda_star));
          sum += rel * rel;
          ++shared;
          std::printf("  f* = %.3f: lambda* %.3f +- %.3f (N = %.2f) and %.3f +- %.3f (N = %.2f): %+.1f %%\n",
                      a.f_star, a.lambda_star, a.sigma, curves.begin()->first, b.lambda_star, b.sigma,
                      std::next(curves.begin())->first, 100.0 * rel);
        }
    if (shared >= kMinSharedFStar) {
      rms = std::sqrt(sum / shared);
      collapse = rms <= kCollapseTolerance ? "agrees" : "differs";
    }
  }
  std::printf("collapse: relative RMS difference of lambda* between the depths %.3f over %d f* (tolerance %.2f): %s\n",
              rms, shared, kCollapseTolerance, collapse.c_str());
  // Undecided, "ours" says why: how many f* were run at both depths, and how many of them were box-bound.
  const std::string collapse_ours =
      std::isnan(rms) ? std::to_string(shared) + " of " + std::to_string(shared + shared_box_bound) +
                            " f* at both depths judged (the rest box-bound); " +
                            std::to_string(kMinSharedFStar) + " needed"
                      : number_or_empty(rms);
  verdicts << "lambda* collapses over depth,collapse," << collapse_ours << ",," << kCollapseTolerance << ','
           << collapse << ',' << shared << ',' << core_hours << '\n';

  // Kink: both depths together.
  std::vector<CurvePoint> all;
  for (const auto& [_, points] : curves)
    std::copy_if(points.begin(), points.end(), std::back_inserter(all), [](const CurvePoint& c) { return !c.box_bound; });
  std::sort(all.begin(), all.end(), [](const CurvePoint& a, const CurvePoint& b) { return a.f_star < b.f_star; });
  // Equal f* at the two depths: nudge the second by a hair so x stays increasing
  // (the fit weighs each point; the order of equal x does not matter).
  std::vector<double> x, y, s;
  for (const CurvePoint& c : all) {
    double lx = std::log(c.f_star);
    if (!x.empty() && lx <= x.back()) lx = x.back() + 1e-9;
    x.push_back(lx);
    y.push_back(std::log(c.lambda_star));
    s.push_back(std::max(c.sigma, 0.01 * c.lambda_star) / c.lambda_star);  // sigma of log: at least 1 %
  }
  std::string kink = "not yet decided";
  if (x.size() >= 7) {
    const BrokenLineFit fit = fit_broken_line(x, y, s, 3);
    const double at = std::exp(fit.break_x), lo = std::exp(fit.break_low), hi = std::exp(fit.break_high);
    const double dslope = fit.slope_above - fit.slope_below;
    const double dslope_err = std::hypot(fit.slope_above_error, fit.slope_below_error);
    const bool near = std::abs(at - kPaperKink) <= kKinkWindow;
    const bool bends = std::abs(dslope) > kSlopeSigmas * dslope_err;
    kink = near && bends ? "agrees" : "differs";
    std::printf("kink: break at f* = %.3f (%.3f .. %.3f), slopes %.3f +- %.3f below and %.3f +- %.3f above "
                "(log-log, %d points); paper %.2f +- %.2f: %s\n",
                at, lo, hi, fit.slope_below, fit.slope_below_error, fit.slope_above, fit.slope_above_error,
                fit.points, kPaperKink, kKinkWindow, kink.c_str());
    verdicts << "slope of lambda*(f*) changes near f* = 0.5,0.5," << at << ',' << lo << " .. " << hi << ','
             << kKinkWindow << ',' << kink << ',' << fit.points << ',' << core_hours << '\n';
    verdicts << "slopes below and above the break (log-log),," << fit.slope_below << " / " << fit.slope_above << ','
             << fit.slope_below_error << " / " << fit.slope_above_error << ",differ by > " << kSlopeSigmas
             << " sigma," << (bends ? "yes" : "no") << ',' << fit.points << ',' << core_hours << '\n';
  } else {
    std::printf("kink: %zu usable points, fewer than 7: not yet decided\n", x.size());
    verdicts << "slope of lambda*(f*) changes near f* = 0.5,0.5,,," << kKinkWindow << ",not yet decided," << x.size()
             << ',' << core_hours << '\n';
  }
  write_text_atomically(sweep.out_dir + "/verdict.csv", verdicts.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"fig2", "fig2: Figure 2, lambda* against f* at two depths (Bizon et al. 1998)",
                                 "configs/sweeps/fig2.toml", verdict});
}
