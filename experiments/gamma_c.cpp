// gamma_c: the onset of f/2 patterns, Gamma_c (Bizon et al. 1998, Transitions:
// "the marginal trajectory ... Gamma_c = (2 pi)^2/16 ~ 2.47, in accord with
// experiment"; "the transitions from a flat layer to square patterns are
// hysteretic"), from ramps of Gamma up and back down at three f* at the phase
// diagram's depth, N = 5.42, and at one f* at Figure 2's shallow depth, N = 2.71,
// where Gamma = 3 leaves the layer flat from f* = 0.3 on (data/fig2): the
// marginal trajectory, and so Gamma_c, does not depend on N. Beside them the
// one-ball model's marginal Gamma (model/theory/one_ball.hpp), which costs a
// millisecond (configs/sweeps/gamma_c.toml).
//
// A step is patterned when its class is stripes, squares or hexagons; the
// onsets going up and coming down are those of model/run/ramps.hpp (a crossing,
// or a bound beyond a leg's steps). Every ramp the sweep plans is judged, a
// ramp not yet run as not yet decided. Statements, with the tolerance fixed
// before the runs:
//   onset    |Gamma_c(up) - pi^2/4| <= kOnsetTolerance at every f* and N ramped
//   hysteresis  the patterns last below Gamma_c(up) coming down (ramps.hpp's
//            hysteretic) at some f*; differs only once every ramp has run
//   mechanism   ("states without patterns correspond to t_d > t_g"; t_g = t_d =
//            T/2 in the squares and stripes), from the layer trace of each
//            recorded step whose layer lands every cycle (points/NAME.trace.csv,
//            model/observe/layer_flight.hpp; steps recorded before the traces
//            were written have none): t_d - t_g above twice its standard error
//            in every flat step, and |t_d - t_g| <= kCenteredWithin in every
//            patterned one; per step in mechanism.csv
//   marginal trajectory  the paper's Gamma_c is where t_d = t_g: on each
//            ramp's up leg, the Gamma where the layer's t_d - t_g first turns
//            from positive to not (linear between the two steps; its error
//            from their standard errors), within 5 % of pi^2/4
//            (theory::kHeuristicTolerance, as the one-ball model's)
//
//   gamma_c run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/gamma_c/summary.csv (one row per step), onsets.csv, mechanism.csv and verdict.csv.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/observe/layer_flight.hpp"
#include "model/run/point.hpp"
#include "model/run/ramps.hpp"
#include "model/run/sweep_cli.hpp"
#include "model/theory/one_ball.hpp"

using namespace granular;

namespace {

constexpr double kPaperGammaC = std::numbers::pi * std::numbers::pi / 4.0;
constexpr double kOnsetTolerance = 0.3;  // a step and a half of the ramps' 0.2
constexpr double kCenteredWithin = 0.05;  // T: 5 % of the time between collisions (0.1 T of 2T at f/4, gamma_c2)

// A step of a ramp's up leg whose layer trace lands every cycle.
struct TracedStep {
  std::size_t step;        // its place in the ramp
  double gamma, d, error;  // t_d - t_g and its standard error, T
};

// The simulated marginal trajectory's verdict row for one ramp, from its
// traced up-leg steps (in order).
// The first step up where t_d - t_g turns from positive to not, linear between
// it and the step before (adjacent steps of the ramp, both traced); or, with no
// turn, a bound beyond the traced steps as the onsets have.
std::string marginal_trajectory_row(const Ramp& ramp, const std::vector<TracedStep>& up, double core_hours) {
  const double tolerance = theory::kHeuristicTolerance * kPaperGammaC;
  std::string ours = "no sign change yet: t_d - t_g " + fixed(up.front().d, 3) + " to " + fixed(up.back().d, 3) +
                     " T over Gamma = " + fixed(up.front().gamma, 1) + " to " + fixed(up.back().gamma, 1);
  std::string uncertainty, judged = "not yet decided";
  bool turned = false;
  for (std::size_t k = 1; k < up.size(); ++k) {
    const TracedStep &a = up[k - 1], &b = up[k];
    if (!(a.d > 0.0 && b.d <= 0.0)) continue;
    turned = true;
    if (b.step != a.step + 1) {  // a step between them untraced or not landing every cycle
      ours = "turns between Gamma = " + fixed(a.gamma, 1) + " and " + fixed(b.gamma, 1) + " (steps between untraced)";
      break;
    }
    const double span = b.gamma - a.gamma, gap = a.d - b.d, at = a.gamma + span * a.d / gap;
    const double error = span / (gap * gap) * std::hypot(b.d * a.error, a.d * b.error);
    ours = fixed(at, 3), uncertainty = std::isfinite(error) ? fixed(error, 3) : "";
    judged = std::abs(at - kPaperGammaC) <= tolerance ? "agrees" : "differs";
    break;
  }
  if (!turned && up.front().d <= 0.0) {
    ours = "below " + fixed(up.front().gamma, 1) + " (t_d - t_g " + fixed(up.front().d, 3) + " T at the first traced step)";
    judged = up.front().gamma < kPaperGammaC - tolerance ? "differs" : "not yet decided";
  } else if (!turned && ramp.up_complete() && up.back().step + 1 == ramp.up().size()) {
    ours = "above " + fixed(up.back().gamma, 1) + " (" + ours.substr(std::string("no sign change yet: ").size()) + ")";
    judged = up.back().gamma > kPaperGammaC + tolerance ? "differs" : "not yet decided";
  }
  std::printf("t_d = t_g going up at f* = %.2f: %s (%s)\n", ramp.f_star, ours.c_str(), judged.c_str());
  std::ostringstream row;
  row << "t_d = t_g (the marginal trajectory) going up at f* = " << ramp.f_star << " and N = " << fixed(ramp.depth, 2)
      << ',' << kPaperGammaC << ',' << ours << ',' << uncertainty << ',' << fixed(tolerance, 3) << ',' << judged << ','
      << core_hours << '\n';
  return row.str();
}

// t_d against t_g in each recorded step with a layer trace whose layer lands
// every cycle: writes mechanism.csv, each ramp's marginal trajectory row and
// the two statements' rows.
void mechanism(const Sweep& sweep, const std::vector<Ramp>& ramps, double core_hours, std::ostream& verdicts) {
  std::ostringstream m;
  m << "# t_d and t_g of the layer bottom in each recorded step with a layer trace that lands every cycle "
       "(experiments/gamma_c.cpp; model/observe/layer_flight.hpp): in units of T, mean over the trace's flights, "
       "and the standard error of t_d - t_g\n"
    << "point,gamma,pattern,flights,periods_between_collisions,td_over_T,tg_over_T,td_minus_tg,td_minus_tg_error\n";
  int flat = 0, flat_ok = 0, patterns = 0, patterns_ok = 0;
  std::ostringstream marginal;  // the rows of the simulated marginal trajectory, one per ramp traced going up
  for (const Ramp& ramp : ramps) {
    std::vector<TracedStep> up;
    for (std::size_t k = 0; k < ramp.steps.size(); ++k) {
      const RampStep& step = ramp.steps[k];
      const std::string path = point_paths(sweep.out_dir, step.point).trace;
      if (!std::filesystem::exists(path)) continue;
      const LayerTrace tr = read_layer_trace(path);
      const FlightSummary f = summarize_flights(layer_flights(tr.time, tr.bottom, tr.plate), tr.period);
      if (f.flights == 0 || std::abs(f.periods_between_collisions - 1.0) > 0.25) continue;
      m << step.point << ',' << step.gamma << ',' << step.pattern << ',' << f.flights << ','
        << fixed(f.periods_between_collisions, 4) << ',' << fixed(f.td_mean, 5) << ',' << fixed(f.tg_mean, 5) << ','
        << fixed(f.td_minus_tg, 5) << ',' << fixed(f.td_minus_tg_error, 5) << '\n';
      if (step.pattern == "flat") ++flat, flat_ok += f.td_minus_tg > 2.0 * f.td_minus_tg_error;
      if (patterned(step.pattern)) ++patterns, patterns_ok += std::abs(f.td_minus_tg) <= kCenteredWithin;
      if (k < ramp.up().size()) up.push_back({k, step.gamma, f.td_minus_tg, f.td_minus_tg_error});
    }
    if (!up.empty()) marginal << marginal_trajectory_row(ramp, up, core_hours);
  }
  write_text_atomically(sweep.out_dir + "/mechanism.csv", m.str());
  verdicts << marginal.str();
  const auto row = [&](const std::string& statement, int ok, int of, const std::string& tolerance) {
    verdicts << statement << ",yes," << ok << " of " << of << " steps,," << tolerance << ','
             << (of == 0 ? "not yet decided" : ok == of ? "agrees" : "differs") << ',' << core_hours << '\n';
    std::printf("%s: %d of %d steps\n", statement.c_str(), ok, of);
  };
  row("t_d > t_g in the flat steps", flat_ok, flat, "above twice its error");
  row("t_d = t_g in the patterned steps", patterns_ok, patterns, fixed(kCenteredWithin, 2) + " T");
}

int verdict(const Sweep& sweep) {
  const std::vector<Ramp> ramps = read_ramps(sweep, CsvTable::read(sweep.out_dir + "/summary.csv"));
  double core_hours = 0.0;
  for (const Ramp& ramp : ramps) core_hours += ramp.core_hours;
  const StepTest has_pattern = [](const RampStep& s) { return patterned(s.pattern); };

  const auto start = std::chrono::steady_clock::now();
  const theory::MarginalTrajectory model = theory::marginal_gamma_c();
  const double model_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("Gamma_c: paper pi^2/4 = %.4f; one-ball model %.4f (%.2f ms; t_d = t_g on its period-1 orbit, "
              "data/one_ball/summary.csv)\n", kPaperGammaC, model.root.gamma, model_ms);

  std::ostringstream onsets, verdicts;
  onsets << "# onsets of f/2 patterns from the ramps (experiments/gamma_c.cpp); gamma dimensionless; up and down "
            "legs: a crossing with half_width half the step, or a bound beyond the leg's steps (up_above: none up "
            "to the top; up_below: patterned from the first step; down_below: patterned down to the last); "
            "steps_recorded of the ramp's steps\n"
         << "ramp,f_star,depth,gamma_c_up,up_half_width,up_above,up_below,gamma_c_down,down_half_width,down_below,"
            "steps_recorded,steps\n";
  verdicts << "# the statements of claim gamma-c and their verdicts; cost in core-hours\n"
           << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  bool all_agree = true, decided = !ramps.empty(), every_ramp_run = !ramps.empty();
  std::string hysteresis_at;  // the f* where it shows
  int without_hysteresis = 0;
  for (const Ramp& ramp : ramps) {
    const Onset u = onset_going_up(ramp, has_pattern), d = onset_coming_down(ramp, has_pattern);
    std::printf("ramp %s (f* = %.3f, N = %.2f): ", ramp.name.c_str(), ramp.f_star, ramp.depth);
    for (const RampStep& s : ramp.steps) std::printf("%.1f:%s%s ", s.gamma, s.pattern.c_str(), s.settled ? "" : "?");
    const auto [ours, judged] = judge_onset(ramp, u, kPaperGammaC, kOnsetTolerance);
    std::printf("\n  %zu of %zu steps; Gamma_c up %s (%s)", ramp.steps.size(), ramp.planned.size(),
                ours.empty() ? "not found yet" : ours.c_str(), judged.c_str());
    if (d.found()) std::printf(", down %.2f +- %.2f", d.at, d.half_width);
    else if (!std::isnan(d.below)) std::printf(", down below %.1f", d.below);
    std::printf("\n");
    onsets << ramp.name << ',' << ramp.f_star << ',' << fixed(ramp.depth, 2) << ',' << number_or_empty(u.at) << ','
           << number_or_empty(u.half_width) << ',' << number_or_empty(u.above) << ',' << number_or_empty(u.below)
           << ',' << number_or_empty(d.at) << ',' << number_or_empty(d.half_width) << ','
           << number_or_empty(d.below) << ',' << ramp.steps.size() << ',' << ramp.planned.size() << '\n';
    if (judged == "not yet decided") decided = false;
    else all_agree = all_agree && judged == "agrees";
    const std::optional<bool> h = hysteretic(ramp, has_pattern);
    if (h == true && hysteresis_at.empty()) hysteresis_at = fixed(ramp.f_star, 2);
    without_hysteresis += h == false;
    every_ramp_run = every_ramp_run && ramp.complete();
    verdicts << "onset going up at f* = " << ramp.f_star << " and N = " << fixed(ramp.depth, 2) << ','
             << kPaperGammaC << ',' << ours << ',' << number_or_empty(u.half_width) << ',' << kOnsetTolerance << ','
             << judged << ',' << core_hours << '\n';
  }
  const std::string onset = !all_agree ? "differs" : decided ? "agrees" : "not yet decided";  // one ramp off decides
  // Seen on one ramp, it agrees; it differs only when every ramp has run and
  // some crossed both ways without it.
  const std::string hysteresis = !hysteresis_at.empty()                          ? "agrees"
                                 : every_ramp_run && without_hysteresis > 0 ? "differs"
                                                                            : "not yet decided";
  std::printf("onset: %s (tolerance %.2f about %.3f); hysteresis: %s\n", onset.c_str(), kOnsetTolerance,
              kPaperGammaC, hysteresis.c_str());
  // Its cost, a millisecond that differs from run to run, is in the one-ball
  // table (data/one_ball/summary.csv, wall_ms), not here: this file must follow
  // from the data alone (make verify).
  // Judged as the one-ball claims judge it (data/one_ball), with their tolerance.
  const double model_tolerance = theory::kHeuristicTolerance * kPaperGammaC;
  verdicts << "one-ball model's marginal Gamma," << kPaperGammaC << ',' << model.root.gamma << ",," << model_tolerance
           << ',' << (std::abs(model.root.gamma - kPaperGammaC) <= model_tolerance ? "agrees" : "differs") << ",\n";
  verdicts << "onset hysteretic,yes,"
           << (!hysteresis_at.empty()     ? "yes at f* = " + hysteresis_at
               : without_hysteresis > 0 ? "no on " + count_of(without_hysteresis, "ramp")
                                        : std::string())
           << ",,," << hysteresis << ',' << core_hours << '\n';
  mechanism(sweep, ramps, core_hours, verdicts);
  write_text_atomically(sweep.out_dir + "/onsets.csv", onsets.str());
  write_text_atomically(sweep.out_dir + "/verdict.csv", verdicts.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"gamma_c", "gamma_c: the onset of f/2 patterns, ramped up and down (Bizon et al. 1998)",
                                 "configs/sweeps/gamma_c.toml", verdict});
}
