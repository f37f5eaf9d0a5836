#pragma once
// The layer's flights between its collisions with the plate, read from a
// sampled trajectory of the layer bottom beside the plate: the t_d / t_g split
// of Bizon et al. (1998) and their Figure 4. Pure functions of their arguments.
//
// Input: sample times t_i (strictly increasing, sqrt(D/g)), the layer bottom b_i
// and the plate height p_i at those times (D, absolute, the same frame: the
// plate z_p = A sin(omega t) has mean position 0). In this code b_i is the
// 1st percentile of sphere bottoms (layer_record.hpp), 64 samples per cycle.
// The gap is h_i = b_i - p_i.
//
// The rule, with contact gap delta, flight gap h_f and rest gap h_r (LayerFlightRule):
//   Collision. The series is "in flight" once some sample has h_i > h_f; a
//     collision is the first later sample i with h_i <= delta after which the
//     gap falls to h_r or below before it exceeds h_f again (the layer comes
//     to rest on the plate; a falling layer that grazes the plate's crest and
//     flies on is a near miss, not a landing: at Gamma = 6 it passes within
//     0.03 D). Its time is the
//     linear interpolation of the gap between samples i-1 and i:
//         t_c = t_{i-1} + (h_{i-1} - delta) / (h_{i-1} - h_i) (t_i - t_{i-1}),
//     and the series is "on the plate" again until the gap next exceeds h_f.
//     The flight gap is a hysteresis: the percentile's noise near the plate,
//     or a hop lower than h_f, is not a flight; a series that starts on the
//     plate has no collision before its first flight.
//   Apogee. Between consecutive collisions t_c < t_c', the sample m of largest
//     b among those with t_c < t_m < t_c' (there is one: the sample that armed
//     the flight), refined by the parabola through samples m-1, m, m+1: its
//     vertex, if the parabola is concave and the vertex lies within
//     [t_{m-1}, t_{m+1}]; otherwise the sample m itself (also when m is the
//     first or last sample of the series). For a ballistic flight sampled
//     three times around its top, the vertex is exact.
//   Flight (t_c, t_a, t_c'): t_d = t_a - t_c (the pattern decays),
//     t_g = t_c' - t_a (it grows). Only complete flights, between two
//     collisions inside the series, are returned.
//
// Defaults and why:
//   delta = kLayerContactGapD = 0.05 D. A 1st-percentile bottom resting on the
//     plate lies within 0.002 D of it (data/quick/fig1/panel_a.trace.csv, from
//     the end of each landing to take-off; the rebound floor of 1e-4 sqrt(gD)
//     lifts a sphere by v^2 / 2g ~ 5e-9 D), while in flight the gap grows to
//     several D. 5 % of a diameter is far above the first and far below the
//     second. For a ballistic body it finds the landing delta / |dh/dt| early,
//     under 0.05 sqrt(D/g) at any landing faster than 1 sqrt(gD), i.e. under
//     the sample interval T/64 (0.04 .. 0.14 sqrt(D/g) for the Figure 1 scenes).
//     A layer of many spheres, though, lands over several samples: its bottom
//     decelerates as it compacts (gap 0.1 -> 0.03 -> 0.005 D over ~4 samples
//     in that trace), so there delta is a definition, not a detail, worth a few
//     hundredths of T in t_d: experiments/fig4 reports t_d / T at 0.01 and 0.1 D
//     beside it.
//   h_f = kLayerFlightGapD = 0.25 D: 5 delta, far above the resting gap; the
//     layers of the paper (Gamma >= 3) rise several D above the plate.
//   h_r = kLayerRestGapD = 0.01 D: five times the resting gap of a 1st-percentile
//     bottom, and below the closest near miss seen (0.03 D).
//   With linear interpolation, a collision is located to within one sample
//     interval: the true landing (gap 0) lies in [t_c - dt, t_c + (delta +
//     dt^2 g (1 + Gamma) / 8) / |dh/dt|] (tests/test_layer_flight.cpp).
//
// Contract: layer_collisions and layer_flights throw std::invalid_argument if
// the three series differ in length, any value is not finite, the times do not
// increase strictly, or the rule is not 0 <= h_r <= delta < h_f (all finite). Fewer
// than two samples, or no collision, give no collisions and no flights.
#include <cstddef>
#include <span>
#include <vector>

namespace granular {

inline constexpr double kLayerContactGapD = 0.05;
inline constexpr double kLayerFlightGapD = 0.25;
inline constexpr double kLayerRestGapD = 0.01;

struct LayerFlightRule {
  double contact_gap = kLayerContactGapD;  // delta, D
  double flight_gap = kLayerFlightGapD;    // h_f, D
  double rest_gap = kLayerRestGapD;        // h_r, D
};

struct LayerCollision {
  double time = 0.0;          // t_c, sqrt(D/g)
  double plate_height = 0.0;  // D, the plate interpolated linearly at t_c
  std::size_t sample = 0;     // i, the first sample at or below the contact gap
};

struct LayerFlight {
  double t_collision = 0.0;       // t_c, sqrt(D/g)
  double t_apogee = 0.0;          // t_a
  double t_next_collision = 0.0;  // t_c'
  double t_d = 0.0;               // t_a - t_c
  double t_g = 0.0;               // t_c' - t_a
  double apogee_height = 0.0;     // D, absolute: above the plate's mean position 0
  double apogee_above_plate = 0.0;       // D, above the plate at t_a (plate interpolated linearly)
  double collision_height = 0.0;         // D, the plate at t_c
  double next_collision_height = 0.0;    // D, the plate at t_c'
  double fall = 0.0;                     // D, apogee_height - next_collision_height
};

// The collisions, in time order.
std::vector<LayerCollision> layer_collisions(std::span<const double> times, std::span<const double> layer_bottom,
                                             std::span<const double> plate_height,
                                             const LayerFlightRule& rule = {});

// One flight per pair of consecutive collisions.
std::vector<LayerFlight> layer_flights(std::span<const double> times, std::span<const double> layer_bottom,
                                       std::span<const double> plate_height, const LayerFlightRule& rule = {});

// Over the flights, in units of the drive period T: means and sample standard
// deviations (n - 1 in the denominator; 0 for one flight) of t_d / T and
// t_g / T; the mean number of drive periods between collisions,
// mean (t_c' - t_c) / T (1 for a layer landing every cycle, the f/2 states;
// 2 for every other cycle, the f/4 states); the mean of (t_d - t_g) / T over
// the flights and its standard error (the paper's test of a pattern's
// stability: t_d > t_g in a flat layer, t_d = t_g in the patterns); means of
// the apogee height and the fall, in D. No flights: flights = 0 and every
// other field 0.
// Throws std::invalid_argument unless drive_period > 0 and finite.
struct FlightSummary {
  std::size_t flights = 0;
  double td_mean = 0.0, td_std = 0.0;  // t_d / T
  double tg_mean = 0.0, tg_std = 0.0;  // t_g / T
  double td_minus_tg = 0.0, td_minus_tg_error = 0.0;  // (t_d - t_g) / T
  double periods_between_collisions = 0.0, periods_std = 0.0;
  double apogee_height = 0.0, fall = 0.0;  // D
};

FlightSummary summarize_flights(std::span<const LayerFlight> flights, double drive_period);

// A layer landing every other cycle, the f/4 states: some flights, and a mean
// number of drive periods between collisions within 1/4 of 2 (a layer landing
// every cycle has 1; one alternating flights of unequal height, as panel (h)
// at Gamma = 7, has about 1 too).
inline bool lands_every_other_cycle(const FlightSummary& s) {
  return s.flights > 0 && s.periods_between_collisions >= 1.75 && s.periods_between_collisions <= 2.25;
}

// A layer landing every cycle, the f/2 states (and panel (h)'s unequal pair):
// a mean within 1/4 of 1 drive period between collisions.
inline bool lands_every_cycle(const FlightSummary& s) {
  return s.flights > 0 && s.periods_between_collisions >= 0.75 && s.periods_between_collisions <= 1.25;
}

// Each flight's apogee against the plate's cycle, z_p = A sin(2 pi phase):
// the paper's f/4 marginal trajectory is the one whose apogee comes at the
// plate's lowest point, phase 3/4 ("Transitions"; experiments/gamma_c2.cpp).
//   offset  the plate's phase at t_a less 3/4, wrapped to [-1/2, 1/2) drive
//           cycles: negative when the apogee comes before the lowest point;
//   height  the apogee above the plate's lowest position, (b_a + A) / A.
// The plate's phase at t_a is that of the last sample at or before it (the
// first sample if none is) advanced by (t_a - t_m) / T, so `plate_phase` is
// the series' own phase column (t/T mod 1 in the runs' layer traces).
// Throws std::invalid_argument if times and plate_phase differ in length or
// are empty, or unless drive_period and amplitude are > 0 and finite.
struct ApogeeAgainstPlate {
  double offset = 0.0;  // drive cycles
  double height = 0.0;  // A
};

std::vector<ApogeeAgainstPlate> apogees_against_plate(std::span<const LayerFlight> flights,
                                                      std::span<const double> times,
                                                      std::span<const double> plate_phase, double drive_period,
                                                      double amplitude);

// Their means and the standard errors of the means (sample standard
// deviation over sqrt(n); 0 for one apogee; every field 0 for none).
struct ApogeeSummary {
  std::size_t apogees = 0;
  double offset = 0.0, offset_error = 0.0;  // drive cycles
  double height = 0.0, height_error = 0.0;  // A
};

ApogeeSummary summarize_apogees(std::span<const ApogeeAgainstPlate> apogees);

}  // namespace granular
