#pragma once
// The layer's state cycle by cycle, and the rule that says it has settled.
// Pure functions of a LayerRecord (layer_record.hpp); docs/figures.md, "When a
// scene has settled", states the rule for users.
//
// Cycle k holds the samples k S + 1 .. (k + 1) S (S samples per cycle), so it
// ends at t = (k + 1) T. Of its field phases, the strongest is the one of
// largest contrast: the pattern is read there (a standing wave passes through
// a nearly flat surface twice per oscillation, so a fixed phase can miss it).
//
// The rule (SettleCriterion; its defaults are the values below). After K
// cycles, with window W, compare the windows A = cycles K-2W .. K-W-1 and
// B = cycles K-W .. K-1. The state has settled when
//   1. K >= min_cycles (100 for the paper preset, 40 quick: a floor below which a
//      steady look is more likely the slow transient from the initial lattice,
//      which data/cost_error puts at hundreds of cycles, than a settled state);
//   (Each cycle's class: classify_pattern_at, pattern.hpp, which compares Q_m
//   with the Q_m of ideal patterns of the same wavelength in the same box, so
//   that the few wavelengths of a 100 D box do not hide squares or hexagons.)
//   2. the class of B holds at least `dominance` (70 %) of its cycles, is the
//      class of A too, and is not `disordered` (an unordered state is either
//      still forming or not one of the states the scene is asked about, so it
//      runs on to the cycle cap). A window's class is its most frequent one,
//      counted apart in each phase of the layer's flight: where the landings
//      repeat every p = 2 or 4 cycles (rule 4), the cycles k with the same
//      k mod p are counted together, and the phase whose most frequent class
//      holds the largest share of its cycles gives the class and the share
//      (at an equal share, squares, stripes or hexagons over flat or
//      disordered). An f/4 pattern is read at each cycle's strongest field
//      phase, but the cycles of its two flight phases catch the standing wave
//      at different points of its growth, and they need not classify alike:
//      panel (f)'s record reads squares in 27 of its odd cycles and 2 of its
//      even ones (data/fig1/panel_f.states.csv); counted together, a clean
//      pattern in one phase beside a muddled one in the other never reaches
//      the dominance. For p = 1 this is the plain count;
//   3. the mean contrasts of A and B differ by at most contrast_tolerance (15 %)
//      of B's, and, unless flat, their mean wavelengths by wavelength_tolerance
//      (5 %, about the wavelength's spread from cycle to cycle at L = 100);
//   4. the layer's flight period is known and the same in A and B: from the
//      landings of the layer (layer_collisions, layer_flight.hpp) in the
//      window, the period is the least p cycles (p = 1, 2 or 4) after which
//      the landings repeat: under every shift by a multiple of p, forward and
//      back, each landing whose shifted time lies inside the window (with the
//      tolerance of 1/4 cycle) finds a landing within 1/4 cycle of it, the
//      nearest, and no two landings find the same one. A period p is tried
//      only in a window of at least 2p + 1/2 cycles (every landing then has
//      room for a partner on one side at least); unknown if none repeats.
//      The repeat of times, not a count per cycle, so that a landing close to
//      a cycle boundary (at Gamma = 6 the layer lands near t = kT) cannot flip
//      the verdict; of all the landings, because a periodic flight can land
//      more than once per period (at Gamma = 7 the layer lands three times
//      every four cycles, the landings 0.65, 2.05 and 1.3 cycles apart:
//      data/fig1/panel_h.states.csv); one to one and under every multiple,
//      so that an extra landing next to a regular one, or a phase drifting
//      by a little each period, is not a repeat.
// Each clause names a way a transient can look steady for a while; none is a
// guess at a cycle count.
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "model/observe/layer_record.hpp"

namespace granular {

struct CycleState {
  std::int64_t cycle = 0;
  std::int64_t strongest_phase = 0;  // field phase index 0 .. field_phases - 1
  PatternObservables pattern;        // at the strongest phase
  Pattern pattern_class = Pattern::flat;
  std::uint64_t plate_contacts = 0;  // in the cycle
  std::vector<double> landings;      // times t / T of the layer's landings in the cycle
  double contacts_per_particle = 0.0;  // every contact in the cycle, a pair counting for both spheres, / P
};

// The period of the layer's flight from its landing times t / T in the window
// begin < t <= end (rule 4 above). Throws std::invalid_argument unless they are in order.
Response response_from_landings(std::span<const double> landings, double begin, double end);

// The complete cycles of a record (cycles whose every sample is in it), each
// classified by classify_cycle.
std::vector<CycleState> cycle_states(const LayerRecord& record, std::int64_t particles);

// A cycle's class: classify_pattern_at of its observables in a box of n x n
// cells of side a, above a layer of `particles` spheres (its depth at rest,
// layer_depth in scene.hpp, tells a rough top from a deformed layer). Also
// what judges committed cycle states again under a changed rule.
Pattern classify_cycle(const CycleState& state, int cells_per_side, double cell_side, std::int64_t particles);

struct SettleCriterion {
  std::int64_t window = 20;
  std::int64_t min_cycles = 100;
  double dominance = 0.7;
  double wavelength_tolerance = 0.05;
  double contrast_tolerance = 0.15;
};

// Means over a window of cycles.
struct WindowSummary {
  std::int64_t first_cycle = 0, cycles = 0;
  Pattern pattern_class = Pattern::disordered;  // rule 2: the most frequent, per phase of the layer's
                                                // flight (ties within a phase: the earlier in Pattern's order)
  double class_share = 0.0;                     // its share of the cycles of its phase
  double wavelength = 0.0, q2 = 0.0, q4 = 0.0, q6 = 0.0, contrast = 0.0;  // means
  double peak_fraction = std::numeric_limits<double>::quiet_NaN();  // mean over the cycles where it was measured
  double contacts_per_particle_per_cycle = 0.0;
  Response layer_flight = Response::unknown;  // from the landings in the window (rule 4 above): they
                                              // repeat every cycle (f1), every 2 (f2) or every 4 (f4)
};

// Throws std::invalid_argument unless count >= 1 and first + count <= states.size().
WindowSummary summarize_window(std::span<const CycleState> states, std::size_t first, std::size_t count);

// The field phase of largest mean contrast over cycles first_cycle .. first_cycle + cycles - 1.
std::int64_t strongest_phase(const LayerRecord& record, std::int64_t first_cycle, std::int64_t cycles);

// The correlations of the kept fields at one field phase (oldest first) and the
// period of the waves they show (classify_temporal_response).
struct WavePeriod {
  TemporalCorrelations correlations;
  Response period = Response::unknown;
};
WavePeriod wave_period(const LayerRecord& record, std::int64_t phase);

struct SettleVerdict {
  bool settled = false;
  std::string reason;  // which clause failed, or "settled"
  WindowSummary last;  // window B (or all cycles, if fewer than W)
};

SettleVerdict assess_settling(std::span<const CycleState> states, const SettleCriterion& criterion = {});

}  // namespace granular
