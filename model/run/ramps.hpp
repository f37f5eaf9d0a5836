#pragma once
// The ramps of a sweep ([[ramps]] in sweep.hpp: Gamma stepped up and down,
// each step from the final state of the one before, as an experiment ramps its
// drive) read back from its summary, and the Gamma at which a ramp crosses
// into a state: the onsets of the transition claims (gamma_c, phase_diagram).
//
// A ramp's up leg runs from its first step to its highest Gamma, its down leg
// from there to its last. The onset going up is the midpoint between the last
// step without the state and the first with it (uncertainty: half the step);
// coming down, between the last with it and the first without. A ramp run to
// its top without a crossing going up bounds the onset beyond its steps: above
// the top if no step had the state, below the first if every one had.
#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "model/io/csv_table.hpp"
#include "model/run/sweep.hpp"

namespace granular {

struct RampStep {
  double gamma = 0.0;
  std::string pattern, period;  // the summary row's class and wave period
  bool settled = false;
  std::string point;  // its point's name (points/POINT.*)
};

struct Ramp {
  std::string name;  // its points' name before "_step"
  double f_star = 0.0, depth = 0.0, core_hours = 0.0;
  std::vector<double> planned;  // the Gamma of each of its steps in the sweep
  std::vector<RampStep> steps;  // those recorded, in order (a run stops at the first it has not recorded)
  // Whether the up leg has run to its top: the sweep's highest step is recorded.
  [[nodiscard]] bool up_complete() const;
  [[nodiscard]] std::span<const RampStep> up() const;
  [[nodiscard]] std::span<const RampStep> down() const;
};

// The ramp a point belongs to: its name before "_step".
std::string ramp_of(const std::string& point);

// The ramps of a sweep in the order of their first recorded step, from its
// summary (columns point, gamma, f_star, depth, pattern, period, settled,
// core_hours): its recorded steps only (point_recorded), up to the first one
// that is not, as a partial step's class is not yet its own.
std::vector<Ramp> read_ramps(const Sweep& sweep, const CsvTable& summary);

// Stripes, squares or hexagons.
bool patterned(const std::string& pattern);

using StepTest = std::function<bool(const RampStep&)>;

struct Onset {
  double at = NAN, half_width = NAN;  // a crossing
  double above = NAN, below = NAN;    // or a bound, on a complete ramp
  [[nodiscard]] bool found() const { return !std::isnan(at); }
};

// The onset of `has` going up the ramp (with its bounds once the up leg is
// complete), and coming down (a crossing only).
Onset onset_going_up(const Ramp& ramp, const StepTest& has);
Onset onset_coming_down(const Ramp& ramp, const StepTest& has);

// An onset going up against the paper's value, as a verdict's cells: ours (the
// crossing, "above G" or "below G", or empty) and agrees / differs / not yet
// decided (a bound decides only when it lies beyond the tolerance).
struct OnsetVerdict {
  std::string ours, verdict;
};
OnsetVerdict judge_onset(const Onset& onset, double paper, double tolerance);

}  // namespace granular
