#include "model/observe/pattern_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace granular {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double gaussian(Random& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]: the log is finite
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

double jittered(double wavelength, double jitter, Random& rng) {
  return wavelength * (1.0 + rng.uniform(-jitter, jitter));
}

HeightField with_noise(std::vector<double> grid, int cells_per_side, double cell_side, Random& rng) {
  for (double& h : grid) h += kCalibrationNoise * gaussian(rng);
  return height_field_from_grid(std::move(grid), cells_per_side, cell_side);
}

std::vector<double> relative_directions(Pattern pattern) {
  constexpr double pi = std::numbers::pi;
  switch (pattern) {
    case Pattern::stripes: return {0.0};
    case Pattern::squares: return {0.0, pi / 2.0};
    case Pattern::hexagons: return {0.0, 2.0 * pi / 3.0, 4.0 * pi / 3.0};
    default: throw std::invalid_argument("noisy_ideal_field: stripes, squares or hexagons only");
  }
}

const std::vector<double>& rho_values(const CalibrationPopulation& population, int m, std::vector<double>& out) {
  if (m != 2 && m != 4 && m != 6) throw std::invalid_argument("CalibrationPopulation: m must be 2, 4 or 6");
  out.clear();
  for (const CalibratedField& f : population.fields) out.push_back(m == 2 ? f.rho.q2 : m == 4 ? f.rho.q4 : f.rho.q6);
  return out;
}

// The q-quantile (q in [0, 1]) of values by rank round(q (n - 1)); 0 if there are none.
double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  return values[static_cast<std::size_t>(std::lround(position))];
}

// Independent stream per (row seed, population).
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t population) {
  return seed * 0x9E3779B97F4A7C15ull + (population + 1) * 0xBF58476D1CE4E5B9ull;
}

}  // namespace

HeightField noisy_ideal_field(Pattern pattern, double wavelength, int cells_per_side, double cell_side, Random& rng,
                              double wavelength_jitter) {
  const std::vector<double> relative = relative_directions(pattern);
  const double lambda = jittered(wavelength, wavelength_jitter, rng);
  const double orientation = rng.uniform(0.0, kTwoPi);
  std::vector<double> directions, phases;
  for (double d : relative) {
    directions.push_back(orientation + d);
    phases.push_back(rng.uniform(0.0, kTwoPi));
  }
  return with_noise(plane_wave_grid(cells_per_side, cell_side, lambda, directions, phases, 1.0), cells_per_side,
                    cell_side, rng);
}

HeightField disordered_ring_field(double wavelength, int cells_per_side, double cell_side, Random& rng,
                                  double wavelength_jitter) {
  const double lambda = jittered(wavelength, wavelength_jitter, rng);
  const int span = kDisorderedMaxWaves - kDisorderedMinWaves + 1;
  const int waves = kDisorderedMinWaves + std::min(span - 1, static_cast<int>(rng.uniform() * span));
  std::vector<double> directions(static_cast<std::size_t>(waves)), phases(static_cast<std::size_t>(waves));
  for (int j = 0; j < waves; ++j) {
    directions[static_cast<std::size_t>(j)] = rng.uniform(0.0, kTwoPi);
    phases[static_cast<std::size_t>(j)] = rng.uniform(0.0, kTwoPi);
  }
  return with_noise(plane_wave_grid(cells_per_side, cell_side, lambda, directions, phases, std::sqrt(2.0 / waves)),
                    cells_per_side, cell_side, rng);
}

HeightField rough_surface_field(double correlation_length, int cells_per_side, double cell_side, Random& rng) {
  if (!(correlation_length >= 0.0) || !(cell_side > 0.0) || cells_per_side < 1)
    throw std::invalid_argument("rough_surface_field: correlation_length >= 0, cell_side > 0 and n >= 1 expected");
  std::vector<double> grid(static_cast<std::size_t>(cells_per_side) * static_cast<std::size_t>(cells_per_side));
  for (double& h : grid) h = gaussian(rng);
  if (correlation_length > 0.0) grid = gaussian_smooth_reflecting(grid, cells_per_side, correlation_length / cell_side);
  return height_field_from_grid(std::move(grid), cells_per_side, cell_side);
}

HeightField pattern_on_rough_surface(Pattern pattern, double wavelength, double contrast_ratio,
                                     double correlation_length, int cells_per_side, double cell_side, Random& rng) {
  if (!(contrast_ratio >= 0.0)) throw std::invalid_argument("pattern_on_rough_surface: contrast_ratio >= 0 expected");
  HeightField sum = noisy_ideal_field(pattern, wavelength, cells_per_side, cell_side, rng);
  const HeightField rough = rough_surface_field(correlation_length, cells_per_side, cell_side, rng);
  // Both are smoothed with zero mean, so their weighted sum is too.
  const double pattern_weight = contrast_ratio / contrast(sum), rough_weight = 1.0 / contrast(rough);
  for (std::size_t i = 0; i < sum.heights.size(); ++i)
    sum.heights[i] = pattern_weight * sum.heights[i] + rough_weight * rough.heights[i];
  sum.unsmoothed.clear();
  return sum;
}

CalibratedField calibrate_field(const HeightField& field) {
  CalibratedField result;
  result.observables = measure_pattern(field);
  if (result.observables.wavelength.found)
    result.ideal = ideal_symmetry(result.observables.wavelength.wavelength, field.cells_per_side, field.cell_side);
  result.rho = symmetry_ratios(result.observables.symmetry, result.ideal);
  result.classified = classify_pattern_at(result.observables, result.ideal, field.box_side());
  return result;
}

int CalibrationPopulation::classified_as(Pattern pattern) const {
  return static_cast<int>(std::count_if(fields.begin(), fields.end(),
                                        [&](const CalibratedField& f) { return f.classified == pattern; }));
}

double CalibrationPopulation::fraction_classified_as(Pattern pattern) const {
  return fields.empty() ? 0.0 : static_cast<double>(classified_as(pattern)) / static_cast<double>(fields.size());
}

double CalibrationPopulation::fraction_passing(int m, double threshold) const {
  std::vector<double> values;
  rho_values(*this, m, values);
  if (values.empty()) return 0.0;
  const auto passing = std::count_if(values.begin(), values.end(), [&](double r) { return r >= threshold; });
  return static_cast<double>(passing) / static_cast<double>(values.size());
}

double CalibrationPopulation::rho_quantile(int m, double q) const {
  std::vector<double> values;
  rho_values(*this, m, values);
  return quantile(std::move(values), q);
}

double CalibrationPopulation::peak_fraction_quantile(double q) const {
  std::vector<double> values;  // of the fields with a wavelength (the others have no peak fraction)
  for (const CalibratedField& f : fields)
    if (std::isfinite(f.observables.peak_fraction)) values.push_back(f.observables.peak_fraction);
  return quantile(std::move(values), q);
}

CalibrationPopulation rough_surface_population(double correlation_length, int cells_per_side, double cell_side,
                                               int fields, std::uint64_t seed) {
  CalibrationPopulation population;
  Random rng(stream_seed(seed, 0));
  for (int i = 0; i < fields; ++i)
    population.fields.push_back(
        calibrate_field(rough_surface_field(correlation_length, cells_per_side, cell_side, rng)));
  return population;
}

CalibrationRow calibration_row(double wavelength_fraction, int cells_per_side, double cell_side, int fields_per_pattern,
                               int disordered_fields, std::uint64_t seed, double wavelength_jitter) {
  CalibrationRow row;
  row.wavelength_fraction = wavelength_fraction;
  row.cells_per_side = cells_per_side;
  row.cell_side = cell_side;
  const double wavelength = row.wavelength();
  row.ideal = ideal_symmetry(wavelength, cells_per_side, cell_side);
  const std::pair<Pattern, CalibrationPopulation*> families[] = {
      {Pattern::stripes, &row.stripes}, {Pattern::squares, &row.squares}, {Pattern::hexagons, &row.hexagons}};
  std::uint64_t population = 0;
  for (const auto& [pattern, target] : families) {
    Random rng(stream_seed(seed, population++));
    for (int i = 0; i < fields_per_pattern; ++i)
      target->fields.push_back(
          calibrate_field(noisy_ideal_field(pattern, wavelength, cells_per_side, cell_side, rng, wavelength_jitter)));
  }
  Random rng(stream_seed(seed, population));
  for (int i = 0; i < disordered_fields; ++i)
    row.disordered.fields.push_back(
        calibrate_field(disordered_ring_field(wavelength, cells_per_side, cell_side, rng, wavelength_jitter)));
  return row;
}

}  // namespace granular
