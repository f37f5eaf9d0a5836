#pragma once
// The synthetic calibration of classify_pattern_at (pattern.hpp): noisy ideal
// patterns and disordered rings at one wavelength, and rho_m = Q_m / ideal_m
// over them. One recipe shared by bench/pattern_calibration (which prints the
// table in the header comment of pattern.hpp) and tests/test_pattern_calibration.cpp.
// Synthetic fields only: nothing here reads a simulation.
//
// Each field has wavelength lambda_i = lambda (1 + u_i), u_i uniform in
// [-kCalibrationWavelengthJitter, +kCalibrationWavelengthJitter) = +-5 %, so that
// it is generically incommensurate with the box, and goes through
// plane_wave_grid -> height_field_from_grid (default smoothing) -> measure_pattern;
// its ideal is ideal_symmetry at the MEASURED wavelength, as in classify_pattern_at.
//   noisy ideal (stripes, squares, hexagons): the pattern's 1, 2 (90 deg apart)
//     or 3 (120 deg apart) plane waves of amplitude 1, rotated together by a
//     uniform angle in [0, 2 pi), each with a uniform phase in [0, 2 pi), plus
//     white Gaussian noise of std kCalibrationNoise = 0.2 per cell (20 % of the
//     amplitude, as in tests/test_observables.cpp);
//   disordered ring (the recipe of tests/test_observables.cpp): N uniform in
//     {12, ..., 48} plane waves, directions and phases uniform in [0, 2 pi),
//     amplitude sqrt(2 / N) each (the sum has rms 1), plus the same white noise 0.2.
//   rough surface (no pattern: a layer's free surface rough on the grain scale):
//     white Gaussian noise of std 1 per cell, smoothed by a Gaussian of
//     correlation_length (in D; 0: white) with reflecting walls, then through
//     height_field_from_grid like the others. Only scale-free measures (the
//     peak power fraction, Q_m) are read from it; its contrast is arbitrary;
//   pattern on a rough surface: a noisy ideal pattern plus a rough surface,
//     both as smoothed fields, the pattern scaled to contrast_ratio times the
//     surface's contrast: how weak a pattern under a rough top is still found.
// Random numbers: granular::Random (bits independent of the standard library),
// Gaussian by Box-Muller; each population of a row has its own stream, seeded
// from the row's seed and the population, so that counts do not shift each other.
#include <array>
#include <cstdint>
#include <vector>

#include "model/observe/height_field.hpp"
#include "model/observe/pattern.hpp"
#include "model/engine/random.hpp"

namespace granular {

inline constexpr double kCalibrationNoise = 0.2;
inline constexpr double kCalibrationWavelengthJitter = 0.05;
inline constexpr int kDisorderedMinWaves = 12;
inline constexpr int kDisorderedMaxWaves = 48;

// pattern: stripes, squares or hexagons (throws std::invalid_argument otherwise).
// wavelength_jitter: the u_i range above (0: every field at exactly `wavelength`).
HeightField noisy_ideal_field(Pattern pattern, double wavelength, int cells_per_side, double cell_side, Random& rng,
                              double wavelength_jitter = kCalibrationWavelengthJitter);
HeightField disordered_ring_field(double wavelength, int cells_per_side, double cell_side, Random& rng,
                                  double wavelength_jitter = kCalibrationWavelengthJitter);

HeightField rough_surface_field(double correlation_length, int cells_per_side, double cell_side, Random& rng);
HeightField pattern_on_rough_surface(Pattern pattern, double wavelength, double contrast_ratio,
                                     double correlation_length, int cells_per_side, double cell_side, Random& rng);

struct CalibratedField {
  PatternObservables observables;
  SymmetryMeasures ideal;  // ideal_symmetry at the measured wavelength
  SymmetryMeasures rho;    // symmetry_ratios(observables.symmetry, ideal)
  Pattern classified = Pattern::disordered;  // classify_pattern_at
};

CalibratedField calibrate_field(const HeightField& field);

struct CalibrationPopulation {
  std::vector<CalibratedField> fields;
  int classified_as(Pattern pattern) const;
  double fraction_classified_as(Pattern pattern) const;
  // Fraction with rho_m >= threshold, m = 2, 4 or 6, whatever the rule's order and limits.
  double fraction_passing(int m, double threshold) const;
  double rho_quantile(int m, double q) const;  // q in [0, 1]; nearest rank
  double rho_min(int m) const { return rho_quantile(m, 0.0); }
  double peak_fraction_quantile(double q) const;  // over the fields with a wavelength; same rank rule
};

struct CalibrationRow {
  double wavelength_fraction = 0.0;  // lambda / L of the row (before the jitter)
  int cells_per_side = 0;
  double cell_side = 0.0;
  SymmetryMeasures ideal;  // ideal_symmetry at the row's lambda
  CalibrationPopulation stripes, squares, hexagons, disordered;
  double wavelength() const { return wavelength_fraction * cells_per_side * cell_side; }
};

CalibrationRow calibration_row(double wavelength_fraction, int cells_per_side, double cell_side, int fields_per_pattern,
                               int disordered_fields, std::uint64_t seed,
                               double wavelength_jitter = kCalibrationWavelengthJitter);

// Rough surfaces of one correlation length (the recipe above), each field calibrated like the rows'.
CalibrationPopulation rough_surface_population(double correlation_length, int cells_per_side, double cell_side,
                                               int fields, std::uint64_t seed);

}  // namespace granular
