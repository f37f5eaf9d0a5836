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
// classify_pattern_at(observables, n, a): the same tests with thresholds that
// follow the wavelength. Why: the fixed thresholds above hold for lambda <= L/4.7;
// the finite box widens every spectral peak in angle (by ~1/m rad, m = L/lambda
// bins), so even ideal, noise-free patterns fall below them at longer lambda
// (squares Q4 = 0.78 at L/3.3, 0.65 at L/2.5; hexagons Q6 = 0.57 at L/3.3, 0.44
// at L/2.9; table below): classify_pattern cannot call the squares of Figure 1(a)
// (lambda ~ 33 D at L = 100) or the hexagons of 1(c) (~27 D), whatever the layer does.
// Rule, with lambda the MEASURED wavelength (observables.wavelength), L = n a,
// ideal = ideal_symmetry(lambda, n, a) and rho_m = Q_m / ideal_m:
//   contrast < flat_contrast_threshold                          -> flat (as classify_pattern)
//   peak_fraction < kMinPeakFraction (skipped if not measured)
//     and contrast < kMaxRoughTopContrastFraction H             -> flat (no wavelength)
//   no wavelength found, or lambda > kMaxWavelengthFraction L   -> disordered (not calibrated)
//   rho2 >= kStripesMinRho2                                     -> stripes
//   rho4 >= kSquaresMinRho4                                     -> squares
//   lambda <= kMaxHexagonWavelengthFraction L and rho6 >= kHexagonsMinRho6 -> hexagons
//   otherwise                                                   -> disordered
// with every rho threshold 0.8 (a field's Q_m is at least 80 % of what an ideal
// pattern of its wavelength reaches in its box), kMaxWavelengthFraction = 0.4
// (L/2.5) and kMaxHexagonWavelengthFraction = 0.32 (L/3.1). Same order and flat
// rule as classify_pattern. Calibrated on synthetic fields only, never on a run.
//
// ideal_symmetry(lambda, n, a): Q2 of ideal stripes, Q4 of ideal squares, Q6 of
// ideal hexagons (plane_wave_grid: amplitude 1, phases 0 about the box centre, no
// noise) through height_field_from_grid (default smoothing) and measure_pattern,
// each the mean over kIdealOrientationCount = 3 orientations: the midpoints of
// three equal parts of the pattern's range of distinct orientations on a square
// grid, stripes and squares theta = 7.5, 22.5, 37.5 deg (range [0, 45] deg),
// hexagons theta = 2.5, 7.5, 12.5 deg (range [0, 15] deg). Nine fields: about
// 8 ms at n = 100, 1.3 ms at n = 40 (one core of a shared machine); no cache, no state.
// It depends on lambda / L: equal at L = 40 and 100 to the two decimals below.
// At lambda >~ 0.3 L the Q6 of a single ideal hexagon field spreads with its
// orientation and position (0.45 - 0.53 at lambda = 0.336 L over orientations 0,
// 0.3, pi/4 rad with phases 0 at the corner: the reference values of
// tests/test_pattern_calibration.cpp), one reason hexagons stop at 0.32 L.
//
// Calibration (model/observe/pattern_calibration.hpp has the recipe; the table is the
// output of `bench/pattern_calibration` at its defaults: --sizes 100 40 --fields
// 100 --disordered 600 --seed 1 --jitter 0.05, about 3 minutes): per row of
// lambda / L, 100 noisy ideal stripes, squares and hexagons (random orientation
// and phases, 20 % white noise) and 600 disordered rings (12 to 48 plane waves of
// random direction and phase, the recipe of tests/test_observables.cpp), each
// field at lambda (1 +- 5 %) so incommensurate with the box, each read against
// the ideal at its measured wavelength. Columns: ideal Q_m at lambda; smallest
// rho_m of each noisy family (its own m); noisy fields the rule classifies
// correctly (of 100); disordered: 95th percentile of rho_m, % with rho_m >= 0.8
// (threshold alone), % the rule calls stripes / squares / hexagons (the
// false-positive rates; "any" = their sum).
//   L = 100 D, n = 100:
//   lam/L  lam | ideal Q2   Q4   Q6 | noisy min s    q    h | correct s/q/h | dis. p95 rho2 rho4 rho6 | rho>=0.8 % 2    4    6 | called % s    q    h  any
//   0.05   5.0 |      1.00 0.99 0.99 |          0.99 1.00 1.00 | 100/100/100 |           0.45 0.46 0.45 |          0.0  0.0  0.0 |      0.0  0.0  0.0  0.0
//   0.10  10.0 |      0.99 0.97 0.94 |          1.00 1.00 1.00 | 100/100/100 |           0.51 0.48 0.51 |          0.0  0.0  0.0 |      0.0  0.0  0.0  0.0
//   0.14  14.0 |      0.99 0.95 0.89 |          1.00 1.00 1.00 | 100/100/100 |           0.57 0.53 0.54 |          0.0  0.0  0.0 |      0.0  0.0  0.0  0.0
//   0.20  20.0 |      0.97 0.90 0.78 |          1.00 1.00 0.99 | 100/100/100 |           0.57 0.57 0.62 |          0.2  0.2  0.2 |      0.2  0.0  0.0  0.2
//   0.25  25.0 |      0.96 0.84 0.69 |          1.00 0.99 0.97 | 100/100/100 |           0.64 0.64 0.66 |          0.5  0.2  0.0 |      0.5  0.2  0.0  0.7
//   0.30  30.0 |      0.94 0.78 0.57 |          1.00 0.98 0.96 | 100/100/100 |           0.66 0.69 0.73 |          0.3  1.2  1.3 |      0.3  1.0  1.0  2.3
//   0.32  32.0 |      0.93 0.75 0.50 |          0.99 0.97 0.97 | 100/100/ 64 |           0.67 0.69 0.77 |          0.7  1.0  3.0 |      0.7  0.8  2.0  3.5
//   0.34  34.0 |      0.92 0.73 0.44 |          0.99 0.96 0.95 | 100/100/  8 |           0.69 0.70 0.87 |          1.0  1.5  9.0 |      1.0  1.2  0.8  3.0
//   0.40  40.0 |      0.90 0.65 0.26 |          0.97 0.85 0.86 | 100/100/  0 |           0.73 0.74 1.15 |          1.7  0.8 28.2 |      1.7  0.8  0.0  2.5
//   L = 40 D, n = 40 (no row with lambda < 4 cells):
//   0.10   4.0 |      0.99 0.97 0.94 |          0.98 0.99 0.99 | 100/100/100 |           0.48 0.47 0.49 |          0.0  0.0  0.0 |      0.0  0.0  0.0  0.0
//   0.14   5.6 |      0.99 0.95 0.89 |          0.98 0.99 0.99 | 100/100/100 |           0.53 0.54 0.51 |          0.0  0.2  0.2 |      0.0  0.2  0.0  0.2
//   0.20   8.0 |      0.97 0.90 0.78 |          0.99 0.99 0.99 | 100/100/100 |           0.58 0.59 0.62 |          0.0  0.0  0.5 |      0.0  0.0  0.5  0.5
//   0.25  10.0 |      0.96 0.84 0.69 |          0.99 0.99 0.97 | 100/100/100 |           0.62 0.63 0.67 |          0.2  0.5  0.3 |      0.2  0.3  0.3  0.8
//   0.30  12.0 |      0.94 0.78 0.57 |          0.99 0.98 0.95 | 100/100/100 |           0.67 0.69 0.75 |          0.7  0.5  2.5 |      0.7  0.5  2.2  3.3
//   0.32  12.8 |      0.93 0.75 0.50 |          0.99 0.97 0.95 | 100/100/ 74 |           0.68 0.71 0.78 |          0.7  1.5  4.7 |      0.7  1.5  3.2  5.3
//   0.34  13.6 |      0.92 0.73 0.44 |          0.99 0.95 0.93 | 100/100/  5 |           0.70 0.69 0.83 |          0.3  0.7  6.3 |      0.3  0.7  1.2  2.2
//   0.40  16.0 |      0.90 0.65 0.26 |          0.96 0.85 0.82 | 100/100/  0 |           0.71 0.72 1.18 |          0.5  2.2 26.0 |      0.5  2.2  0.0  2.7
//   (hexagons "correct" at 0.32 - 0.40 counts the fields called hexagons; those
//   measured beyond 0.32 L are disordered by the rule.)
// Reading it:
//   - Noisy ideal patterns keep rho_m >= 0.93 up to 0.34 L (white noise hardly
//     reaches the annulus); at 0.4 L squares fall to 0.85, hexagons to 0.82.
//   - The disordered 95th percentile of rho_m rises with lambda / L: 0.45 -> 0.73
//     (rho2), 0.46 -> 0.74 (rho4), 0.45 -> 0.77 - 0.78 at 0.32 L, 0.83 - 0.87 at
//     0.34 L, 1.15 - 1.18 at 0.4 L (rho6: a ring of ~2.5 bins radius holds few
//     independent speckles, and the ideal Q6 it is divided by is small).
//   - One threshold per m for all lambda is possible: 0.8 lies above every
//     disordered 95th percentile of rho2 and rho4 up to 0.4 L and of rho6 up to
//     0.32 L, and below the noisy ideals by >= 0.13 up to 0.34 L (squares at
//     0.4 L: 0.05). False positives per pattern <= 2.2 % (stripes, squares, all
//     rows), <= 3.2 % (hexagons, rows up to 0.32 L); all patterns together <= 5.3 %.
//   - Hexagons: at 0.34 L any threshold with <= 5 % false positives is >= 0.83 -
//     0.87, within 0.08 - 0.10 of the noisy hexagons; at 0.4 L the disordered 95th
//     percentile (1.15 - 1.18) is above every noisy hexagon (0.82 - 0.86): no
//     threshold separates. At a single wavelength (`bench/pattern_calibration
//     --fractions 0.3 0.31 0.32 0.33 0.34 --jitter 0 --fields 30 --disordered 1000`)
//     the fraction of disordered rings with rho6 >= 0.8 is 1.2 - 2.6 % at 0.30 L,
//     3.7 % at 0.32 L, 4.6 - 6.4 % at 0.33 L, 7.6 - 7.9 % at 0.34 L: it crosses 5 %
//     near 0.33 L. Hence kMaxHexagonWavelengthFraction = 0.32 on the measured
//     lambda (which runs ~2 % short at L/3: spectrum.hpp), i.e. true lambda up
//     to ~0.327 L. Of the disordered rings at 0.30 - 0.32 L, 2 - 4 % are called
//     hexagons: read such calls with care.
//   - Stripes and squares: separated up to the end of the calibration, 0.4 L
//     (squares with a margin of only 0.05 there: read squares beyond ~0.36 L with
//     care). Beyond 0.4 L nothing is calibrated and the measured lambda runs ~5 %
//     short: every field there is disordered.
//   - Shorter lambda: the table goes down to L/20 (lambda = 5 cells); below that
//     ideal_m -> 1 and the rule tends to fixed thresholds Q_m >= 0.8.
//   Limits of the calibration: "disordered" is one model (random rings); the
//   noisy ideals carry white noise only, not defects, curvature or domains; the
//   thresholds are therefore a statement about these synthetic populations.
//
// Flat without a small contrast: kMinPeakFraction = 0.7. The contrast rule
// assumes the roughness of a resting surface (~0.06 D); a layer thrown high
// lands with a rough, dilute top, whose contrast is that of a pattern (0.5 -
// 1 D) though it has no wavelength. (This clause was added after Figure 1(e),
// which the paper calls flat, was read as disordered by the contrast rule
// alone; its threshold comes from the synthetic fields below, not from e.)
// What tells them apart is where the power is: a pattern puts it in the
// annulus of its wavelength, a rough surface spreads it over every shell (the
// peak power fraction F, spectrum.hpp). Calibration: the last three tables of
// `bench/pattern_calibration --rough 200` (defaults otherwise). Rough surfaces
// are white noise smoothed over a correlation length l (the pipeline's own
// smoothing on top), 200 per l; "F < 0.7" is the share the clause calls flat.
//   Noisy ideals and disordered rings (every lambda / L row, 0.05 - 0.4 L):
//   smallest F 0.97 at L = 100; 0.92 at L = 40 (0.97 from lambda = 5.6 D).
//   Rough surfaces, l in D:      0            0.5          1            1.5          2            3
//     L = 100: F med/p95/max   .20/.31/.39  .23/.35/.39  .33/.44/.47  .46/.56/.65  .58/.67/.72  .77/.85/.87
//              % with F < 0.7   100          100          100          100          99.5         13.5
//     L = 40:  F med/p95/max   .64/.73/.81  .70/.79/.84  .84/.89/.93  .92/.95/.97  .96/.98/.99  .99/1.0/1.0
//              % with F < 0.7   84.5         49           1.5          0            0            0
// Patterns under a rough top (noisy ideal stripes, squares and hexagons, 20 of
// each, on a rough surface of l = 1 D, the pattern's contrast r times the
// surface's): % called flat.
//   r             0.5    0.7    1.0    1.5    2.0
//   L = 100, lambda/L 0.14 / 0.27 / 0.34:
//                 100    100    47/93/100  0/0/3  0
//   L = 40, the same lambda/L:
//                 53/0/0  73/0/0  33/0/0  2/0/0  0
// Reading it:
//   - At L = 100 the threshold lies above every rough surface correlated over
//     up to 1.5 D (a sphere and a half; largest F 0.65) and 99.5 % of those
//     correlated over 2 D, and 0.27 below the smallest synthetic pattern.
//   - F is a share of the power, so a pattern under a rough top is found only
//     if it stands out: at L = 100 a pattern of 1.5 times the top's contrast is
//     found (at most 3 % called flat), one of equal contrast is called flat
//     half the time or more, a weaker one always. "Flat" at L = 100 thus
//     means: no pattern as strong as 1.5 times the surface's roughness.
//   - Not calibrated: strongly nonlinear patterns, whose harmonics (outside
//     the annulus) carry much of the power. A lattice of sharp bumps can fall
//     below 0.7. The room between 0.7 and the synthetic 0.97 is left for them;
//     as a check, not a calibration, the settled patterns of Figure 1 at
//     L = 100 have F 0.82 - 0.93 at their strongest phase (`fig1 spectrum`).
//   - Roughness correlated over 3 D or more looks like a disordered pattern of
//     long wavelength (F median 0.77), and is mostly not called flat.
//   - At L = 40 the annulus holds a large share of all the modes: white noise
//     reaches F = 0.64 (median); the clause calls 84.5 % of white-noise
//     surfaces flat, 49 % of those correlated over 0.5 D and 1.5 % of those
//     over 1 D. The quick preset cannot call a grain-scale rough top flat;
//     the paper preset can.
//   Like the symmetry thresholds, fixed on synthetic fields, not on a run.
//
// Rough, not deformed: kMaxRoughTopContrastFraction = 1 (times the layer's
// depth at rest H; layer_depth, scene.hpp). A rough top is a flat layer's: its
// surface departs from the mean by a fraction of a sphere to a few spheres,
// more as the layer dilates in flight. A surface whose RMS departure is the
// layer's whole depth is no longer a top over a layer: in places the plate is
// bare and elsewhere the layer stands twice as high, a deformed layer, a
// pattern, however its power is spread. This is where the peak-fraction test
// does not reach: a strongly nonlinear pattern (a network of sharp ridges
// around wide cells, Figure 2's shallow layer at f* = 0.15, contrast 2.2 H)
// puts much of its power into harmonics outside the annulus and can fall
// below 0.7. The bound is set by that geometry, not fitted to fields: the
// committed flat layers with F < 0.7 reach about 0.5 H in single cycles
// (panel (e) in the soak, N = 5.42; N = 2.71 at Gamma = 4.6). With H unknown
// (the default) the clause applies at any contrast, as before it. At the
// paper's depths it is 2.7 D (N = 2.71) and 5.4 D (N = 5.42).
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
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "model/observe/height_field.hpp"
#include "model/observe/spectrum.hpp"

namespace granular {

enum class Pattern { flat, stripes, squares, hexagons, disordered };
enum class Response { f1, f2, f4, unknown };

std::string_view to_string(Pattern pattern);
// The inverse of to_string; throws std::invalid_argument naming the text otherwise.
Pattern pattern_from_string(std::string_view text);
std::string_view to_string(Response response);

inline constexpr double kFlatContrastThresholdD = 0.1;
inline constexpr double kStripesMinQ2 = 0.75;
inline constexpr double kSquaresMinQ4 = 0.75;
inline constexpr double kHexagonsMinQ6 = 0.7;

// classify_pattern_at (the wavelength-aware rule; calibration in the header comment).
inline constexpr double kStripesMinRho2 = 0.8;
inline constexpr double kSquaresMinRho4 = 0.8;
inline constexpr double kHexagonsMinRho6 = 0.8;
inline constexpr double kMaxWavelengthFraction = 0.4;          // lambda / L, every symmetry
inline constexpr double kMaxHexagonWavelengthFraction = 0.32;  // lambda / L, hexagons
inline constexpr int kIdealOrientationCount = 3;
inline constexpr double kMinPeakFraction = 0.7;  // below: no wavelength, a rough surface (flat)
inline constexpr double kMaxRoughTopContrastFraction = 1.0;  // of H: above it, a deformed layer, not a rough top

inline constexpr double kStrongCorrelation = 0.5;
inline constexpr double kWeakCorrelation = 0.2;
inline constexpr double kImpactCycleFraction = 0.5;

// Everything the classifier reads from one height field.
struct PatternObservables {
  DominantWavelength wavelength;
  SymmetryMeasures symmetry;
  double contrast = 0.0;  // in D
  // peak_power_fraction at the dominant wavelength; NaN if no wavelength was
  // found, or not measured (records written before it was): the rule skips it.
  double peak_fraction = std::numeric_limits<double>::quiet_NaN();
};

PatternObservables measure_pattern(const HeightField& field);

Pattern classify_pattern(const SymmetryMeasures& symmetry, double contrast,
                         double flat_contrast_threshold = kFlatContrastThresholdD);
Pattern classify_pattern(const PatternObservables& observables,
                         double flat_contrast_threshold = kFlatContrastThresholdD);

// Synthetic field: amplitude * sum_j cos(k e_j . (r - r_c) + phases[j]) at the
// cell centres r = ((ix + 1/2) a, (iy + 1/2) a), k = 2 pi / wavelength,
// e_j = (cos directions[j], sin directions[j]) (radians), r_c the box centre;
// row-major n x n, ready for height_field_from_grid. Throws
// std::invalid_argument on n < 1, a <= 0, a non-finite or non-positive
// wavelength, or a phase count other than the direction count.
std::vector<double> plane_wave_grid(int cells_per_side, double cell_side, double wavelength,
                                    std::span<const double> directions, std::span<const double> phases,
                                    double amplitude = 1.0);

// Q2 of ideal stripes, Q4 of ideal squares, Q6 of ideal hexagons of this
// wavelength in an n x n box of cells of side a, each through
// plane_wave_grid -> height_field_from_grid (default smoothing) -> measure_pattern,
// averaged over kIdealOrientationCount orientations (header comment). Noise-free,
// deterministic, no state. Throws std::invalid_argument on n < 4, a <= 0, or a
// non-finite or non-positive wavelength.
SymmetryMeasures ideal_symmetry(double wavelength, int cells_per_side, double cell_side);

// rho_m = Q_m / ideal_m, m = 2, 4, 6 (0 where ideal_m <= 0).
SymmetryMeasures symmetry_ratios(const SymmetryMeasures& measured, const SymmetryMeasures& ideal);

// The wavelength-aware rule (header comment). The first form computes
// ideal_symmetry(observables.wavelength.wavelength, n, a) itself, unless the
// field is flat or its wavelength is beyond kMaxWavelengthFraction L (L = n a);
// the second takes that ideal precomputed, with L = box_side. layer_depth is
// H in D (layer_depth, scene.hpp); infinite: not known.
inline constexpr double kUnknownLayerDepth = std::numeric_limits<double>::infinity();
Pattern classify_pattern_at(const PatternObservables& observables, int cells_per_side, double cell_side,
                            double flat_contrast_threshold = kFlatContrastThresholdD,
                            double layer_depth = kUnknownLayerDepth);
Pattern classify_pattern_at(const PatternObservables& observables, const SymmetryMeasures& ideal, double box_side,
                            double flat_contrast_threshold = kFlatContrastThresholdD,
                            double layer_depth = kUnknownLayerDepth);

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
