// phase_diagram: a simulated phase diagram in the Gamma - f* plane at N = 5.42
// (Bizon et al. 1998, Figure 3 and "Transitions"), from ramps of Gamma up and
// down at four f* (configs/sweeps/phase_diagram.toml), each step from the
// final state of the one before, and, below them, the onset claim's ramps at
// the same depth (configs/sweeps/gamma_c.toml, ROOT/gamma_c: Gamma 2.2 to 3.2
// at three of the same f*, from 2.0 at 0.44), so that the plane's costliest steps, a dense layer
// at low Gamma, are run once for both claims. Every step's class and wave
// period go into diagram.csv, which figures/fig3.gp draws with the paper's
// heuristic lines.
//
// Its own ramps begin from a fresh layer at their first step, not from the
// onset claim's state at Gamma = 3.2: the two claims' ramps meet in the
// diagram, not in the layer.
//
// The paper's statements, with the tolerances fixed before the runs (its own
// ramps step Gamma by 0.5, so an onset there is known to +- 0.25; the onset
// claim's by 0.2):
//   f/2 onset   going up, the first step with waves at f/2 (not flat: the
//               waves' period, from the kept fields, whatever the class)
//               within kOnsetTolerance of Gamma_c = pi^2/4 ~ 2.47, at every f*
//               (the onsets of model/run/ramps.hpp). By the period, not the
//               class: near an onset the waves are mostly disordered, and
//               where a box holds fewer than 2.5 wavelengths (lambda > 0.4 L)
//               the classifier reads any pattern so. A weaker statement than
//               the onset claim's (patterns, within 0.3 on its 0.2 steps),
//               so the two may differ on the same ramp. Judged on each ramp
//               whose planned steps lie on both sides of the paper's value
//               (those of the two sweeps that reach it).
//   f/4 onset   the same for waves at f/4 against Gamma_c2 = (2 pi)^2/6.8 ~ 5.81
//   f*_ss       among the steps with f/2 squares or stripes, squares below
//               1/sqrt(8) ~ 0.35 and stripes above, in at least kShareToAgree
//               of them, and some on each side (else not yet decided)
//   f*_ss2      the same among f/4 squares and stripes about 1/sqrt(2) ~ 0.71
//
//   phase_diagram run [--jobs J] | point NAME... | list | verdict | rejudge
// Writes data/phase_diagram/summary.csv (a row per step), diagram.csv and verdict.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/ramps.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kGammaC = std::numbers::pi * std::numbers::pi / 4.0;
constexpr double kGammaC2 = 4.0 * std::numbers::pi * std::numbers::pi / 6.8;
const double kFssStar = 1.0 / std::sqrt(8.0);
const double kFss2Star = 1.0 / std::sqrt(2.0);
constexpr double kOnsetTolerance = 0.5;  // a step of its own ramps
constexpr double kShareToAgree = 0.8;
constexpr double kDepth = 5.42;  // the phase diagram's, and of the onset claim's ramps drawn with it

struct DrawnRamp {
  Ramp ramp;
  std::string claim;  // whose sweep ran it
};

// The planned ramps of a sweep at kDepth, with their recorded steps (none before its summary is written).
void add_ramps(const Sweep& sweep, std::vector<DrawnRamp>& to) {
  const std::string summary = sweep.out_dir + "/summary.csv";
  const CsvTable rows = std::filesystem::exists(summary) ? CsvTable::read(summary) : CsvTable();
  for (Ramp& r : read_ramps(sweep, rows))
    if (std::abs(r.depth - kDepth) < 0.01) to.push_back({std::move(r), sweep.claim});
}

int verdict(const Sweep& sweep) {
  std::vector<DrawnRamp> ramps;
  add_ramps(sweep, ramps);
  add_ramps(load_sibling_sweep(sweep, "gamma_c"), ramps);
  double core_hours = 0.0, borrowed = 0.0;  // all drawn; of them, run by the onset claim
  for (const DrawnRamp& d : ramps) {
    core_hours += d.ramp.core_hours;
    if (d.claim != sweep.claim) borrowed += d.ramp.core_hours;
  }

  std::ostringstream diagram, v;
  diagram << "# the phase diagram's steps (experiments/phase_diagram.cpp): gamma and f_star dimensionless; leg up "
             "or down; pattern and period of the step's last window; settled yes or no; claim: the sweep that ran "
             "the ramp\n"
          << "ramp,f_star,gamma,leg,pattern,period,settled,claim\n";
  v << "# the phase diagram's statements (experiments/phase_diagram.cpp); cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  // Squares below the crossover and stripes above, among the steps of one wave period.
  struct Crossover {
    double f_star;
    int consistent = 0, counted = 0, below = 0, above = 0;  // below, above: steps on each side of f_star
  } ss{kFssStar}, ss2{kFss2Star};
  for (const auto& [ramp, claim] : ramps) {
    const std::size_t top = ramp.up().empty() ? 0 : ramp.up().size() - 1;
    std::printf("ramp %s of %s (f* = %.3f):", ramp.name.c_str(), claim.c_str(), ramp.f_star);
    for (std::size_t k = 0; k < ramp.steps.size(); ++k) {
      const RampStep& s = ramp.steps[k];
      diagram << ramp.name << ',' << ramp.f_star << ',' << s.gamma << ',' << (k <= top ? "up" : "down") << ','
              << s.pattern << ',' << s.period << ',' << (s.settled ? "yes" : "no") << ',' << claim << '\n';
      std::printf(" %.1f:%s@%s%s", s.gamma, s.pattern.c_str(), s.period.c_str(), s.settled ? "" : "?");
      Crossover* c = s.period == "f/2" ? &ss : s.period == "f/4" ? &ss2 : nullptr;
      if (c && (s.pattern == "squares" || s.pattern == "stripes")) {
        ++c->counted;
        c->consistent += (s.pattern == "squares") == (ramp.f_star < c->f_star);
        ++(ramp.f_star < c->f_star ? c->below : c->above);
      }
    }
    std::printf("\n");
    const auto [lowest, highest] = std::minmax_element(ramp.planned.begin(), ramp.planned.end());
    for (const auto& [period, paper] : {std::pair{"f/2", kGammaC}, std::pair{"f/4", kGammaC2}}) {
      if (!(*lowest < paper && paper < *highest)) continue;  // a ramp that does not reach it has nothing to say
      const std::string p = period;
      const Onset u = onset_going_up(ramp, [&](const RampStep& s) { return s.pattern != "flat" && s.period == p; });
      const auto [ours, judged] = judge_onset(ramp, u, paper, kOnsetTolerance);
      v << p << " waves going up at f* = " << ramp.f_star << " (" << claim << "'s ramp)," << paper << ',' << ours << ','
        << number_or_empty(u.half_width) << ',' << kOnsetTolerance << ',' << judged << ',' << core_hours << '\n';
      std::printf("  %s onset going up: %s (%s)\n", p.c_str(), ours.empty() ? "not found yet" : ours.c_str(),
                  judged.c_str());
    }
  }
  for (const auto& [name, c] : {std::pair{"f*_ss", ss}, std::pair{"f*_ss2", ss2}}) {
    const double share = c.counted ? static_cast<double>(c.consistent) / c.counted : NAN;
    const std::string judged = c.below == 0 || c.above == 0 ? "not yet decided"  // one side alone says nothing
                               : share >= kShareToAgree            ? "agrees"
                                                                   : "differs";
    v << "squares below " << name << " and stripes above (" << (c.f_star == kFssStar ? "f/2" : "f/4")
      << " steps)," << c.f_star << ',' << c.consistent << " of " << c.counted << " steps,," << kShareToAgree
      << " of them," << judged << ',' << core_hours << '\n';
    std::printf("%s %.3f: %d of %d squares or stripes steps on the paper's side (%s)\n", name, c.f_star,
                c.consistent, c.counted, judged.c_str());
  }
  std::printf("cost so far %.2f core-hours, %.2f of them the onset claim's ramps\n", core_hours, borrowed);
  write_text_atomically(sweep.out_dir + "/diagram.csv", diagram.str());
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"phase_diagram", "phase_diagram: the Gamma - f* plane at N = 5.42, ramped up and down",
                                 "configs/sweeps/phase_diagram.toml", verdict});
}
