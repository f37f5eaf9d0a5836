#pragma once
// The ramps of a sweep ([[ramps]] in sweep.hpp: Gamma stepped up and down,
// each step from the final state of the one before, as an experiment ramps its
// drive) read back from its summary, and the Gamma at which a ramp crosses
// into a state: the onsets of the transition claims (gamma_c, phase_diagram).
//
// A ramp's up leg runs from its first step to its highest Gamma, its down leg
// from there to its last. Going up, the onset is where the state first
// appears: the midpoint between the first step with it and the step before
// (uncertainty: half the step), or below the first step if that one has it
// already, or above the top once the leg has run to its top without it. Coming
// down from a top that has the state, the onset is where it first goes: the
// midpoint between the last step with it and the first without, or below the
// last step once the whole ramp has run with it. A state that comes and goes
// within a leg counts at its first crossing, as an experiment reads its ramp.
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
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
  // Whether every planned step is recorded.
  [[nodiscard]] bool complete() const { return !planned.empty() && steps.size() == planned.size(); }
  [[nodiscard]] std::span<const RampStep> up() const;
  [[nodiscard]] std::span<const RampStep> down() const;
};

// The ramp a point belongs to: its name before "_step".
std::string ramp_of(const std::string& point);

// Every ramp the sweep plans, in the sweep's order, each with its f* and depth
// from the sweep and its recorded steps from the summary (columns point,
// gamma, pattern, period, settled, core_hours): those recorded
// (point_recorded) up to the first that is not, as a partial step's class is
// not yet its own. A ramp not begun has no steps.
std::vector<Ramp> read_ramps(const Sweep& sweep, const CsvTable& summary);

// Stripes, squares or hexagons.
bool patterned(const std::string& pattern);

using StepTest = std::function<bool(const RampStep&)>;

struct Onset {
  double at = NAN, half_width = NAN;  // a crossing
  double above = NAN, below = NAN;    // or a bound beyond the leg's steps
  [[nodiscard]] bool found() const { return !std::isnan(at); }
};

// The onset of `has` going up the ramp and coming down it (see above).
Onset onset_going_up(const Ramp& ramp, const StepTest& has);
Onset onset_coming_down(const Ramp& ramp, const StepTest& has);

// Whether the state, once it has appeared going up, lasts coming down to a
// step at or below the last one up without it (yes), or is lost at or above
// the first one up with it (no): nothing while the ramp cannot tell (no
// crossing going up, the down leg not yet past it, or a down leg whose steps
// fall between the up leg's).
std::optional<bool> hysteretic(const Ramp& ramp, const StepTest& has);

// An onset going up against the paper's value, as a verdict's cells: ours (the
// crossing, "above G" or "below G", "not run" or "not crossed yet") and agrees / differs /
// not yet decided. A crossing agrees when its midpoint lies within the
// tolerance and differs when its whole step does not; a step that straddles
// the tolerance's edge decides nothing, nor does a bound that does not lie
// beyond it.
struct OnsetVerdict {
  std::string ours, verdict;
};
OnsetVerdict judge_onset(const Ramp& ramp, const Onset& onset, double paper, double tolerance);

}  // namespace granular
