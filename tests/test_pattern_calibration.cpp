// Tests of the wavelength-aware pattern classifier classify_pattern_at and of
// its calibration (header comment of model/observe/pattern.hpp; the recipe in
// model/observe/pattern_calibration.hpp). Synthetic fields only, fixed seeds.
// The calibration table itself comes from bench/pattern_calibration; the
// false-positive test below reruns its recipe on fewer fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "model/observe/height_field.hpp"
#include "model/observe/pattern.hpp"
#include "model/observe/pattern_calibration.hpp"
#include "model/engine/random.hpp"

namespace granular {
namespace {

constexpr double kPi = std::numbers::pi;

// Plane waves at the given directions (rad) and phases, amplitude 1, plus white
// noise of std `noise` per cell, through the pipeline of a simulated layer.
PatternObservables observe(int n, double wavelength, const std::vector<double>& directions, double noise,
                           std::uint64_t seed) {
  const std::vector<double> all_phases{0.4, 1.1, 2.3};
  const std::vector<double> phases(all_phases.begin(), all_phases.begin() + static_cast<long>(directions.size()));
  std::vector<double> grid = plane_wave_grid(n, 1.0, wavelength, directions, phases, 1.0);
  Random rng(seed);
  for (double& h : grid) {  // Box-Muller
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    h += noise * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  return measure_pattern(height_field_from_grid(std::move(grid), n, 1.0));
}

std::vector<double> rotated(const std::vector<double>& relative, double orientation) {
  std::vector<double> d;
  for (double r : relative) d.push_back(orientation + r);
  return d;
}

const std::vector<double> kStripes{0.0}, kSquares{0.0, kPi / 2.0}, kHexagons{0.0, 2.0 * kPi / 3.0, 4.0 * kPi / 3.0};

TEST(IdealSymmetry, ReproducesTheIdealValuesOfThePipelineAtLEquals100) {
  // Reference: ideal noise-free patterns through height_field_from_grid and
  // measure_pattern at n = L = 100, orientations 0, 0.3 and pi/4 rad, phases 0 at
  // the corner (the values that motivated classify_pattern_at); where they spread
  // with orientation the reference is the middle of the range. Tolerance: 0.03,
  // plus half of that spread (ideal_symmetry takes other orientations, phases 0 at
  // the centre).
  struct Reference {
    double wavelength, value, spread;
  };
  const auto check = [](const std::vector<Reference>& references, int m) {
    for (const Reference& r : references) {
      const SymmetryMeasures ideal = ideal_symmetry(r.wavelength, 100, 1.0);
      const double q = m == 2 ? ideal.q2 : m == 4 ? ideal.q4 : ideal.q6;
      EXPECT_NEAR(q, r.value, 0.03 + 0.5 * r.spread) << "Q" << m << " at lambda " << r.wavelength;
    }
  };
  check({{20.0, 0.97, 0.0}, {38.0, 0.90, 0.0}}, 2);
  check({{20.0, 0.90, 0.0}, {25.0, 0.85, 0.0}, {30.0, 0.79, 0.0}, {33.6, 0.73, 0.0}, {38.0, 0.665, 0.05}}, 4);
  check({{20.0, 0.79, 0.0}, {25.0, 0.69, 0.0}, {30.0, 0.58, 0.0}, {33.6, 0.49, 0.08}}, 6);
}

TEST(IdealSymmetry, DependsOnLambdaOverLAndIsInCellUnitsAndDeterministic) {
  const SymmetryMeasures large = ideal_symmetry(20.0, 100, 1.0), small = ideal_symmetry(8.0, 40, 1.0);
  EXPECT_NEAR(large.q2, small.q2, 0.03);  // lambda = L/5 in both
  EXPECT_NEAR(large.q4, small.q4, 0.03);
  EXPECT_NEAR(large.q6, small.q6, 0.03);
  const SymmetryMeasures coarse = ideal_symmetry(20.0, 50, 2.0), fine = ideal_symmetry(10.0, 50, 1.0);
  EXPECT_NEAR(coarse.q2, fine.q2, 1e-9);  // the same field in cells
  EXPECT_NEAR(coarse.q4, fine.q4, 1e-9);
  EXPECT_NEAR(coarse.q6, fine.q6, 1e-9);
  const SymmetryMeasures again = ideal_symmetry(20.0, 100, 1.0);
  EXPECT_EQ(again.q2, large.q2);
  EXPECT_EQ(again.q4, large.q4);
  EXPECT_EQ(again.q6, large.q6);
  EXPECT_THROW(ideal_symmetry(0.0, 100, 1.0), std::invalid_argument);
  EXPECT_THROW(ideal_symmetry(INFINITY, 100, 1.0), std::invalid_argument);
  EXPECT_THROW(ideal_symmetry(10.0, 3, 1.0), std::invalid_argument);
  EXPECT_THROW(ideal_symmetry(10.0, 100, 0.0), std::invalid_argument);
}

TEST(ClassifyPatternAt, NoisyIdealPatternsAtTheFigure1WavelengthsAreClassifiedCorrectly) {
  // Figure 1 at L = 100: (b) stripes ~20 D, (c) hexagons ~27 D, (a) squares ~33.6 D;
  // and the same lambda / L at L = 40. Rotated, incommensurate, 20 % noise.
  std::uint64_t seed = 500;
  for (int n : {100, 40})
    for (double wavelength_at_100 : {20.0, 27.0, 33.6}) {
      const double wavelength = wavelength_at_100 * n / 100.0;
      for (double orientation : {0.3, 1.0}) {
        SCOPED_TRACE(testing::Message() << "n " << n << " lambda " << wavelength << " orientation " << orientation);
        const PatternObservables s = observe(n, wavelength, rotated(kStripes, orientation), 0.2, seed++);
        const PatternObservables q = observe(n, wavelength, rotated(kSquares, orientation), 0.2, seed++);
        const PatternObservables h = observe(n, wavelength, rotated(kHexagons, orientation), 0.2, seed++);
        EXPECT_EQ(classify_pattern_at(s, n, 1.0), Pattern::stripes);
        EXPECT_EQ(classify_pattern_at(q, n, 1.0), Pattern::squares) << "Q4 " << q.symmetry.q4;
        // Hexagons beyond kMaxHexagonWavelengthFraction L are not called: at
        // lambda = 0.336 L no threshold on rho6 keeps disordered rings at <= 5 %.
        const bool hexagons_callable = h.wavelength.wavelength <= kMaxHexagonWavelengthFraction * n;
        EXPECT_EQ(hexagons_callable, wavelength_at_100 < 30.0);
        EXPECT_EQ(classify_pattern_at(h, n, 1.0), hexagons_callable ? Pattern::hexagons : Pattern::disordered)
            << "Q6 " << h.symmetry.q6;
        if (n == 100 && wavelength_at_100 == 27.0) {  // what the fixed thresholds of classify_pattern miss
          EXPECT_EQ(classify_pattern(h), Pattern::disordered) << "Q6 " << h.symmetry.q6;
        }
        // The precomputed-ideal form is the same rule.
        EXPECT_EQ(classify_pattern_at(q, ideal_symmetry(q.wavelength.wavelength, n, 1.0), n * 1.0),
                  classify_pattern_at(q, n, 1.0));
      }
    }
}

TEST(ClassifyPatternAt, DisorderedRingsPassEachThresholdAtMostFivePercentAtEveryCalibratedWavelength) {
  // The recipe of bench/pattern_calibration on fewer fields (the table in
  // pattern.hpp has 600 disordered fields a row): 60 disordered rings a row at
  // L = 100, 150 at L = 40, and a few noisy ideal patterns of each kind.
  constexpr double kBound = 0.05;
  constexpr int kIdealFields = 3;
  std::ostringstream table;
  for (int n : {100, 40}) {
    const int disordered = n == 100 ? 60 : 150;
    std::uint64_t seed = 9000 + static_cast<std::uint64_t>(n);
    for (double fraction : {0.1, 0.14, 0.2, 0.25, 0.3, 0.32, 0.34, 0.4}) {
      const CalibrationRow row = calibration_row(fraction, n, 1.0, kIdealFields, disordered, seed++);
      SCOPED_TRACE(testing::Message() << "n " << n << " lambda/L " << fraction);
      const CalibrationPopulation& d = row.disordered;
      EXPECT_LE(d.fraction_classified_as(Pattern::stripes), kBound);
      EXPECT_LE(d.fraction_classified_as(Pattern::squares), kBound);
      EXPECT_LE(d.fraction_classified_as(Pattern::hexagons), kBound);
      EXPECT_EQ(d.classified_as(Pattern::flat), 0);
      EXPECT_EQ(row.stripes.classified_as(Pattern::stripes), kIdealFields);
      EXPECT_EQ(row.squares.classified_as(Pattern::squares), kIdealFields);
      for (const CalibratedField& h : row.hexagons.fields) {  // hexagons up to the limit, beyond it disordered
        const bool callable = h.observables.wavelength.wavelength <= kMaxHexagonWavelengthFraction * n;
        EXPECT_EQ(h.classified, callable ? Pattern::hexagons : Pattern::disordered);
      }
      table << "n=" << n << " lam/L=" << fraction << " FP% s/q/h " << 100 * d.fraction_classified_as(Pattern::stripes)
            << "/" << 100 * d.fraction_classified_as(Pattern::squares) << "/"
            << 100 * d.fraction_classified_as(Pattern::hexagons) << "; ";
    }
  }
  RecordProperty("false_positive_rates", table.str());
}

TEST(ClassifyPatternAt, DisorderedRingsWithLowerThresholdsWouldFailTheBound) {
  // The bound above can fail: the same rings at lambda = 0.34 L, read with
  // rho6 >= 0.7 and no hexagon limit, pass as hexagons far more often than 5 %.
  const CalibrationRow row = calibration_row(0.34, 40, 1.0, 0, 150, 9040 + 6);
  EXPECT_GT(row.disordered.fraction_passing(6, 0.7), 0.05);
}

TEST(ClassifyPatternAt, FlatFieldsAreFlatByTheSameRuleAsClassifyPattern) {
  // 0.2 D cell-to-cell roughness, no pattern: contrast ~0.06 D < 0.1 D.
  const PatternObservables rough = observe(100, 10.0, {}, 0.2, 11);
  EXPECT_LT(rough.contrast, kFlatContrastThresholdD);
  EXPECT_EQ(classify_pattern_at(rough, 100, 1.0), Pattern::flat);
  const HeightField constant = height_field_from_grid(std::vector<double>(50 * 50, 1.5), 50, 1.0);
  EXPECT_EQ(classify_pattern_at(measure_pattern(constant), 50, 1.0), Pattern::flat);
  // Weak stripes: above the default threshold, flat under a larger one.
  std::vector<double> grid = plane_wave_grid(100, 1.0, 13.7, std::vector<double>{0.3}, std::vector<double>{0.0}, 0.3);
  const PatternObservables weak = measure_pattern(height_field_from_grid(std::move(grid), 100, 1.0));
  EXPECT_GT(weak.contrast, kFlatContrastThresholdD);
  EXPECT_EQ(classify_pattern_at(weak, 100, 1.0), Pattern::stripes);
  EXPECT_EQ(classify_pattern_at(weak, 100, 1.0, 1.0), Pattern::flat);
}

TEST(ClassifyPatternAt, ALowPeakFractionIsARoughTopOnlyBelowTheLayersDepth) {
  // Hand-set observables: no pattern's share of the power (F = 0.6) at a
  // contrast of 4 D, a wavelength of 20 D with weak symmetry.
  PatternObservables o;
  o.wavelength.found = true;
  o.wavelength.wavelength = 20.0;
  o.wavelength.wavenumber = 2.0 * std::numbers::pi / 20.0;
  o.symmetry = {0.1, 0.1, 0.1};
  o.contrast = 4.0;
  o.peak_fraction = 0.6;
  EXPECT_EQ(classify_pattern_at(o, 100, 1.0), Pattern::flat);  // depth unknown: as before the bound
  EXPECT_EQ(classify_pattern_at(o, 100, 1.0, kFlatContrastThresholdD, 5.42), Pattern::flat);  // 4 < 5.42
  EXPECT_EQ(classify_pattern_at(o, 100, 1.0, kFlatContrastThresholdD, 2.71), Pattern::disordered);  // 4 > 2.71
  o.contrast = 2.6;
  EXPECT_EQ(classify_pattern_at(o, 100, 1.0, kFlatContrastThresholdD, 2.71), Pattern::flat);
  // The bound is on the peak-fraction clause only: a small contrast is flat at any depth.
  o.contrast = 0.05;
  EXPECT_EQ(classify_pattern_at(o, 100, 1.0, kFlatContrastThresholdD, 0.01), Pattern::flat);
}

TEST(ClassifyPatternAt, ALatticeOfSharpBumpsIsNotARoughTopOfAShallowLayer) {
  // The case the bound is for: squares of lambda = L/3 whose crests are sharp,
  // h = A exp(beta (cos kx + cos ky - 2)), put most of their power into
  // harmonics beyond the annulus, so the peak-fraction clause alone calls them
  // flat; at a contrast of 3 D (1.1 H) above a layer of depth 2.71 they are a pattern.
  const int n = 100;
  const double k = 2.0 * std::numbers::pi / (n / 3.0);
  std::vector<double> grid(static_cast<std::size_t>(n * n));
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      grid[static_cast<std::size_t>(iy * n + ix)] =
          std::exp(6.0 * (std::cos(k * (ix + 0.5)) + std::cos(k * (iy + 0.5)) - 2.0));
  PatternObservables bumps = measure_pattern(height_field_from_grid(grid, n, 1.0));
  ASSERT_LT(bumps.peak_fraction, kMinPeakFraction);
  const double scale = 3.0 / bumps.contrast;
  for (double& h : grid) h *= scale;
  bumps = measure_pattern(height_field_from_grid(grid, n, 1.0));
  EXPECT_NEAR(bumps.contrast, 3.0, 1e-9);
  EXPECT_EQ(classify_pattern_at(bumps, n, 1.0), Pattern::flat);
  EXPECT_NE(classify_pattern_at(bumps, n, 1.0, kFlatContrastThresholdD, 2.71), Pattern::flat);
}

TEST(ClassifyPatternAt, RoughSurfacesWithoutAWavelengthAreFlatAtThePaperBoxWhateverTheirContrast) {
  // The rough-surface recipe of bench/pattern_calibration on fewer fields: at
  // L = 100, every surface correlated over up to 1.5 D is flat (the table's
  // largest F is 0.65), and at 2 D at least 90 % (95th percentile 0.67). The
  // contrast rule is switched off (threshold 0), so the peak fraction decides
  // whatever the roughness's amplitude.
  const auto flat_by_peak_fraction = [](const CalibrationPopulation& p) {
    return std::count_if(p.fields.begin(), p.fields.end(), [](const CalibratedField& f) {
      return classify_pattern_at(f.observables, 100, 1.0, 0.0) == Pattern::flat;
    });
  };
  std::uint64_t seed = 7000;
  for (double length : {0.0, 1.0, 1.5, 2.0}) {
    const CalibrationPopulation rough = rough_surface_population(length, 100, 1.0, 40, seed++);
    SCOPED_TRACE(testing::Message() << "correlation length " << length);
    if (length <= 1.5) EXPECT_EQ(flat_by_peak_fraction(rough), 40);
    else EXPECT_GE(flat_by_peak_fraction(rough), 36);
  }
  // Correlated over 3 D, roughness has a wavelength of its own (median F 0.77):
  // mostly not flat.
  EXPECT_LE(flat_by_peak_fraction(rough_surface_population(3.0, 100, 1.0, 40, seed++)), 12);
  // Noisy ideal patterns and disordered rings are never flat by it, at either box.
  for (int n : {100, 40}) {
    const CalibrationRow row = calibration_row(0.25, n, 1.0, 10, 30, seed++);
    for (const CalibrationPopulation* p : {&row.stripes, &row.squares, &row.hexagons, &row.disordered})
      EXPECT_GT(p->peak_fraction_quantile(0.0), kMinPeakFraction + 0.2) << "n " << n;
  }
}

TEST(ClassifyPatternAt, WavelengthsBeyondTheCalibratedRangeAreDisordered) {
  // Noise-free stripes of lambda = L/2: classify_pattern calls them stripes, but
  // lambda > kMaxWavelengthFraction L lies outside the calibration.
  const PatternObservables wide = observe(100, 50.0, {0.3}, 0.0, 1);
  ASSERT_TRUE(wide.wavelength.found);
  EXPECT_GT(wide.wavelength.wavelength, kMaxWavelengthFraction * 100.0);
  EXPECT_EQ(classify_pattern(wide), Pattern::stripes);
  EXPECT_EQ(classify_pattern_at(wide, 100, 1.0), Pattern::disordered);
}

TEST(PlaneWaveGrid, IsTheSumOfCosinesAboutTheBoxCentre) {
  const std::vector<double> grid =
      plane_wave_grid(10, 0.5, 3.0, std::vector<double>{0.2, 1.3}, std::vector<double>{0.7, -0.4}, 1.5);
  const double k = 2.0 * kPi / 3.0;
  for (int iy : {0, 3, 9})
    for (int ix : {0, 5, 8}) {
      const double x = (ix + 0.5) * 0.5 - 2.5, y = (iy + 0.5) * 0.5 - 2.5;
      const double expected = 1.5 * (std::cos(k * (std::cos(0.2) * x + std::sin(0.2) * y) + 0.7) +
                                     std::cos(k * (std::cos(1.3) * x + std::sin(1.3) * y) - 0.4));
      EXPECT_NEAR(grid[static_cast<std::size_t>(iy * 10 + ix)], expected, 1e-12);
    }
  EXPECT_THROW(plane_wave_grid(10, 1.0, 3.0, std::vector<double>{0.2}, std::vector<double>{}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace granular
