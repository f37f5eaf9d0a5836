#include "model/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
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
  if (observables.wavelength.found)
    observables.symmetry = symmetry_measures(spectrum, observables.wavelength.wavenumber);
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
