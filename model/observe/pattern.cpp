#include "model/observe/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace granular {

std::string_view to_string(Pattern pattern) {
  switch (pattern) {
    case Pattern::flat: return "flat";
    case Pattern::stripes: return "stripes";
    case Pattern::squares: return "squares";
    case Pattern::hexagons: return "hexagons";
    case Pattern::disordered: return "disordered";
  }
  return "invalid";
}

Pattern pattern_from_string(std::string_view text) {
  for (const Pattern p : {Pattern::flat, Pattern::stripes, Pattern::squares, Pattern::hexagons, Pattern::disordered})
    if (to_string(p) == text) return p;
  throw std::invalid_argument("'" + std::string(text) + "' is not a pattern class (flat, stripes, squares, hexagons, disordered)");
}

std::string_view to_string(Response response) {
  switch (response) {
    case Response::f1: return "f";
    case Response::f2: return "f/2";
    case Response::f4: return "f/4";
    case Response::unknown: return "unknown";
  }
  return "invalid";
}

PatternObservables measure_pattern(const HeightField& field) {
  PatternObservables observables;
  const PowerSpectrum spectrum = power_spectrum(field);
  observables.wavelength = dominant_wavelength(spectrum);
  if (observables.wavelength.found) {
    observables.symmetry = symmetry_measures(spectrum, observables.wavelength.wavenumber);
    observables.peak_fraction = peak_power_fraction(spectrum, observables.wavelength.wavenumber);
  }
  observables.contrast = contrast(field);
  return observables;
}

Pattern classify_pattern(const SymmetryMeasures& symmetry, double contrast, double flat_contrast_threshold) {
  if (contrast < flat_contrast_threshold) return Pattern::flat;
  if (symmetry.q2 >= kStripesMinQ2) return Pattern::stripes;
  if (symmetry.q4 >= kSquaresMinQ4) return Pattern::squares;
  if (symmetry.q6 >= kHexagonsMinQ6) return Pattern::hexagons;
  return Pattern::disordered;
}

Pattern classify_pattern(const PatternObservables& observables, double flat_contrast_threshold) {
  return classify_pattern(observables.symmetry, observables.contrast, flat_contrast_threshold);
}

std::vector<double> plane_wave_grid(int cells_per_side, double cell_side, double wavelength,
                                    std::span<const double> directions, std::span<const double> phases,
                                    double amplitude) {
  if (cells_per_side < 1 || !(cell_side > 0.0) || !(wavelength > 0.0) || !std::isfinite(wavelength))
    throw std::invalid_argument("plane_wave_grid: needs cells_per_side >= 1, cell_side > 0, finite wavelength > 0");
  if (phases.size() != directions.size()) throw std::invalid_argument("plane_wave_grid: one phase per direction");
  const int n = cells_per_side;
  const std::size_t un = static_cast<std::size_t>(n);
  const double k = 2.0 * std::numbers::pi / wavelength;
  const double centre = 0.5 * n * cell_side;
  std::vector<double> grid(un * un, 0.0);
  // cos(a_x + b_y) = cos a_x cos b_y - sin a_x sin b_y: 4n sines and cosines per
  // wave instead of n^2.
  std::vector<double> cos_x(un), sin_x(un), cos_y(un), sin_y(un);
  for (std::size_t j = 0; j < directions.size(); ++j) {
    const double kx = k * std::cos(directions[j]), ky = k * std::sin(directions[j]);
    for (int i = 0; i < n; ++i) {
      const double r = (i + 0.5) * cell_side - centre;
      const double a = kx * r + phases[j], b = ky * r;
      cos_x[static_cast<std::size_t>(i)] = std::cos(a);
      sin_x[static_cast<std::size_t>(i)] = std::sin(a);
      cos_y[static_cast<std::size_t>(i)] = std::cos(b);
      sin_y[static_cast<std::size_t>(i)] = std::sin(b);
    }
    for (std::size_t iy = 0; iy < un; ++iy)
      for (std::size_t ix = 0; ix < un; ++ix)
        grid[iy * un + ix] += amplitude * (cos_x[ix] * cos_y[iy] - sin_x[ix] * sin_y[iy]);
  }
  return grid;
}

SymmetryMeasures ideal_symmetry(double wavelength, int cells_per_side, double cell_side) {
  if (cells_per_side < 4 || !(cell_side > 0.0) || !(wavelength > 0.0) || !std::isfinite(wavelength))
    throw std::invalid_argument("ideal_symmetry: needs cells_per_side >= 4, cell_side > 0, finite wavelength > 0");
  constexpr double pi = std::numbers::pi;
  const auto measured = [&](std::initializer_list<double> directions) {
    const std::vector<double> d(directions), zero_phases(d.size(), 0.0);
    std::vector<double> grid = plane_wave_grid(cells_per_side, cell_side, wavelength, d, zero_phases, 1.0);
    return measure_pattern(height_field_from_grid(std::move(grid), cells_per_side, cell_side)).symmetry;
  };
  SymmetryMeasures ideal;
  for (int j = 0; j < kIdealOrientationCount; ++j) {
    // Midpoints of kIdealOrientationCount equal parts of each pattern's
    // fundamental range of orientations on the square grid (header comment).
    const double fraction = (j + 0.5) / kIdealOrientationCount;
    const double square_grid_angle = fraction * pi / 4.0, hexagon_angle = fraction * pi / 12.0;
    ideal.q2 += measured({square_grid_angle}).q2;
    ideal.q4 += measured({square_grid_angle, square_grid_angle + pi / 2.0}).q4;
    ideal.q6 += measured({hexagon_angle, hexagon_angle + 2.0 * pi / 3.0, hexagon_angle + 4.0 * pi / 3.0}).q6;
  }
  ideal.q2 /= kIdealOrientationCount;
  ideal.q4 /= kIdealOrientationCount;
  ideal.q6 /= kIdealOrientationCount;
  return ideal;
}

SymmetryMeasures symmetry_ratios(const SymmetryMeasures& measured, const SymmetryMeasures& ideal) {
  const auto ratio = [](double q, double q_ideal) { return q_ideal > 0.0 ? q / q_ideal : 0.0; };
  return SymmetryMeasures{ratio(measured.q2, ideal.q2), ratio(measured.q4, ideal.q4), ratio(measured.q6, ideal.q6)};
}

namespace {

// The part of the rule that needs no ideal: flat, or outside the calibrated range.
std::optional<Pattern> classify_without_ideal(const PatternObservables& observables, double box_side,
                                              double flat_contrast_threshold, double layer_depth) {
  if (observables.contrast < flat_contrast_threshold) return Pattern::flat;
  // A rough top, unless the surface departs by so much that the layer is deformed
  // (false for a NaN peak fraction: not measured, or no peak).
  if (observables.peak_fraction < kMinPeakFraction &&
      observables.contrast < kMaxRoughTopContrastFraction * layer_depth)
    return Pattern::flat;
  if (!observables.wavelength.found || !(box_side > 0.0)) return Pattern::disordered;
  if (!(observables.wavelength.wavelength <= kMaxWavelengthFraction * box_side)) return Pattern::disordered;
  return std::nullopt;
}

}  // namespace

Pattern classify_pattern_at(const PatternObservables& observables, const SymmetryMeasures& ideal, double box_side,
                            double flat_contrast_threshold, double layer_depth) {
  if (const auto early = classify_without_ideal(observables, box_side, flat_contrast_threshold, layer_depth))
    return *early;
  const SymmetryMeasures rho = symmetry_ratios(observables.symmetry, ideal);
  if (rho.q2 >= kStripesMinRho2) return Pattern::stripes;
  if (rho.q4 >= kSquaresMinRho4) return Pattern::squares;
  if (observables.wavelength.wavelength <= kMaxHexagonWavelengthFraction * box_side && rho.q6 >= kHexagonsMinRho6)
    return Pattern::hexagons;
  return Pattern::disordered;
}

Pattern classify_pattern_at(const PatternObservables& observables, int cells_per_side, double cell_side,
                            double flat_contrast_threshold, double layer_depth) {
  const double box_side = cells_per_side * cell_side;
  if (const auto early = classify_without_ideal(observables, box_side, flat_contrast_threshold, layer_depth))
    return *early;
  return classify_pattern_at(observables, ideal_symmetry(observables.wavelength.wavelength, cells_per_side, cell_side),
                             box_side, flat_contrast_threshold, layer_depth);
}

double field_correlation(const HeightField& a, const HeightField& b) {
  if (a.heights.size() != b.heights.size()) throw std::invalid_argument("field_correlation: fields differ in size");
  const std::size_t count = a.heights.size();
  if (count == 0) return 0.0;
  double mean_a = 0.0, mean_b = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    mean_a += a.heights[i];
    mean_b += b.heights[i];
  }
  mean_a /= static_cast<double>(count);
  mean_b /= static_cast<double>(count);
  double cross = 0.0, var_a = 0.0, var_b = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double da = a.heights[i] - mean_a, db = b.heights[i] - mean_b;
    cross += da * db;
    var_a += da * da;
    var_b += db * db;
  }
  // A flat field has no pattern to correlate: report "no correlation" rather than NaN.
  if (!(var_a > 0.0) || !(var_b > 0.0)) return 0.0;
  return cross / std::sqrt(var_a * var_b);
}

TemporalCorrelations temporal_correlations(std::span<const HeightField> fields_one_per_cycle) {
  auto mean_lag_correlation = [&](std::size_t lag) -> std::optional<double> {
    if (fields_one_per_cycle.size() <= lag) return std::nullopt;
    double sum = 0.0;
    const std::size_t pairs = fields_one_per_cycle.size() - lag;
    for (std::size_t i = 0; i < pairs; ++i) sum += field_correlation(fields_one_per_cycle[i], fields_one_per_cycle[i + lag]);
    return sum / static_cast<double>(pairs);
  };
  return TemporalCorrelations{mean_lag_correlation(1), mean_lag_correlation(2), mean_lag_correlation(4)};
}

Response classify_temporal_response(const TemporalCorrelations& correlations) {
  if (!correlations.c1 || !correlations.c2) return Response::unknown;
  const double c1 = *correlations.c1, c2 = *correlations.c2;
  const bool anti_correlated_two_apart =
      c2 <= -kStrongCorrelation || (std::abs(c1) <= kWeakCorrelation && c2 <= -kWeakCorrelation);
  if (anti_correlated_two_apart) {
    const bool repeats_four_apart = !correlations.c4 || *correlations.c4 >= kStrongCorrelation;
    return repeats_four_apart ? Response::f4 : Response::unknown;
  }
  if (c2 >= kStrongCorrelation && c1 <= -kStrongCorrelation) return Response::f2;
  if (c2 >= kStrongCorrelation && c1 >= kStrongCorrelation) return Response::f1;
  return Response::unknown;
}

std::vector<int> impacts_per_cycle(std::span<const double> impact_times, double first_cycle_start,
                                   double drive_period, int cycle_count) {
  if (!(drive_period > 0.0) || cycle_count < 0) throw std::invalid_argument("impacts_per_cycle: bad period or count");
  std::vector<int> counts(static_cast<std::size_t>(cycle_count), 0);
  for (double t : impact_times) {
    const double cycle = std::floor((t - first_cycle_start) / drive_period);
    if (cycle >= 0.0 && cycle < static_cast<double>(cycle_count)) ++counts[static_cast<std::size_t>(cycle)];
  }
  return counts;
}

Response response_from_impacts(std::span<const int> impacts_per_cycle) {
  if (impacts_per_cycle.empty()) return Response::unknown;
  const int most = *std::max_element(impacts_per_cycle.begin(), impacts_per_cycle.end());
  if (most <= 0) return Response::unknown;
  std::vector<bool> hit(impacts_per_cycle.size());
  for (std::size_t i = 0; i < hit.size(); ++i) hit[i] = impacts_per_cycle[i] >= kImpactCycleFraction * most;

  for (const auto& [period, response] : {std::pair{1u, Response::f1}, std::pair{2u, Response::f2}, std::pair{4u, Response::f4}}) {
    if (hit.size() < 2 * static_cast<std::size_t>(period)) break;  // longer periods need even more cycles
    bool periodic = true;
    for (std::size_t i = 0; i + period < hit.size() && periodic; ++i) periodic = hit[i] == hit[i + period];
    if (periodic) return response;
  }
  return Response::unknown;
}

}  // namespace granular
