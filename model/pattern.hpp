#pragma once
// Classifiers of the layer's state: the spatial pattern of one height field,
// and the temporal response (f, f/2, f/4) of a sequence of them or of the
// layer's impacts with the plate. Pure functions of their arguments.
//
// classify_pattern(Q, contrast):
//   contrast <  flat_contrast_threshold                       -> flat
//   Q2 >= kStripesMinQ2                                        -> stripes
//   Q4 >= kSquaresMinQ4                                        -> squares
//   Q6 >= kHexagonsMinQ6                                       -> hexagons
//   otherwise                                                  -> disordered
//   The order matters: an ideal stripe has Q2 = Q4 = Q6 = 1 (spectrum.hpp), so
//   Q4 means squares only once Q2 is small, and Q6 hexagons only once Q2 and Q4 are.
//
// Thresholds (in Q, dimensionless), from the synthetic fields of
// tests/test_observables.cpp at L = 100, 20 % noise, lambda in [4.1, 33]:
//   ideal patterns with lambda <= L/4.7: stripes Q2 >= 0.97 (0.93 at L/3),
//   squares Q4 >= 0.89, hexagons Q6 >= 0.76, the other moments <= 0.01
//   (Q_m falls with the angular width of a peak, ~0.6 / |m| rad);
//   disordered rings (12 to 48 plane waves of random direction and phase, 600
//   fields): each Q_m has median 0.2 - 0.3, 95th percentile <= 0.60, maximum 0.66
//   (Q2), 0.79 (Q4), 0.78 (Q6). Each threshold sits between the ideal patterns
//   and the 95th percentile of the disordered ones (a few per cent of disordered
//   fields still pass one by chance); Q2 >= 0.75 is also a rectangle whose weaker direction has amplitude < 0.38 of
//   the stronger (Q2 = (1 - r^2) / (1 + r^2)).
//   They are fixed from these synthetic cases and must not be tuned to simulation runs.
//
// Flat: kFlatContrastThresholdD = 0.1 D. A flat layer's free surface is rough on
// the sphere scale: the top of a random close packing varies by ~0.2 D from cell
// to cell, which the sigma = 1 cell Gaussian reduces by 1 / (2 sqrt(pi) sigma) = 0.28
// to ~0.06 D (the flat noisy test field: 0.2 D white noise -> contrast 0.058 D).
// A standing wave of amplitude A has contrast A / sqrt 2 (stripes) to ~A (squares,
// hexagons); the patterns of Bizon et al. have A of order 1 D, so 0.1 D (A = 0.14 D)
// is well below any pattern and above the roughness. A parameter for other noise levels.
//
// temporal_correlations(fields at the same drive phase on cycles k, k+1, ...):
//   C(a, b) = Pearson correlation over cells of a.heights and b.heights (0 if
//   either field has zero variance), C_j = mean of C(field_i, field_{i+j}) over
//   all available pairs; C1 needs 2 fields, C2 3, C4 5.
// classify_temporal_response, with s = kStrongCorrelation = 0.5, w = kWeakCorrelation = 0.2:
//   f4 if [C2 <= -s, or |C1| <= w and C2 <= -w] and (C4 absent or C4 >= s)
//       (period-4 sequence A, B, -A, -B: C2 = -1, C4 = +1, C1 averages out),
//   f2 if C1 <= -s and C2 >= s   (A, -A, A, ...),
//   f1 if C1 >= s and C2 >= s    (A, A, A, ...),
//   unknown otherwise (including fewer than 3 fields).
//   s = 0.5 is the correlation of a pattern with itself plus independent noise of
//   equal variance (C = 1 / (1 + noise/signal variance)): anything weaker is not
//   a repeated pattern. w = 0.2 accepts a noisy f/4 whose C2 is diluted.
//
// response_from_impacts(impacts per drive cycle):
//   a cycle "has an impact" if its count >= kImpactCycleFraction (= 1/2) of the
//   largest count in the sequence (so per-particle collision counts work too:
//   a strong landing versus a few rattling spheres); the response is the
//   smallest period p in {1, 2, 4} with hit[i] == hit[i + p] for all i, seen over
//   at least two full periods (2p cycles) -> f1, f2, f4; unknown if no cycle has
//   an impact or no such p exists. NOTE: this is the period of the LAYER'S
//   flight; the standing wave alternates at every impact, so a layer landing
//   every cycle (f1 here) carries f/2 waves, and one landing every other cycle
//   (f2 here) carries f/4 waves. Compare it with classify_temporal_response
//   accordingly.
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "model/height_field.hpp"
#include "model/spectrum.hpp"

namespace granular {

enum class Pattern { flat, stripes, squares, hexagons, disordered };
enum class Response { f1, f2, f4, unknown };

std::string_view to_string(Pattern pattern);
std::string_view to_string(Response response);

inline constexpr double kFlatContrastThresholdD = 0.1;
inline constexpr double kStripesMinQ2 = 0.75;
inline constexpr double kSquaresMinQ4 = 0.75;
inline constexpr double kHexagonsMinQ6 = 0.7;

inline constexpr double kStrongCorrelation = 0.5;
inline constexpr double kWeakCorrelation = 0.2;
inline constexpr double kImpactCycleFraction = 0.5;

// Everything the classifier reads from one height field.
struct PatternObservables {
  DominantWavelength wavelength;
  SymmetryMeasures symmetry;
  double contrast = 0.0;  // in D
};

PatternObservables measure_pattern(const HeightField& field);

Pattern classify_pattern(const SymmetryMeasures& symmetry, double contrast,
                         double flat_contrast_threshold = kFlatContrastThresholdD);
Pattern classify_pattern(const PatternObservables& observables,
                         double flat_contrast_threshold = kFlatContrastThresholdD);

// Throws std::invalid_argument if the fields differ in size.
double field_correlation(const HeightField& a, const HeightField& b);

struct TemporalCorrelations {
  std::optional<double> c1, c2, c4;
};

TemporalCorrelations temporal_correlations(std::span<const HeightField> fields_one_per_cycle);

Response classify_temporal_response(const TemporalCorrelations& correlations);

// Counts of impact times t in [first_cycle_start + c T, first_cycle_start + (c+1) T),
// c = 0 .. cycle_count - 1, T = drive_period; times outside are ignored.
std::vector<int> impacts_per_cycle(std::span<const double> impact_times, double first_cycle_start,
                                   double drive_period, int cycle_count);

Response response_from_impacts(std::span<const int> impacts_per_cycle);

}  // namespace granular
