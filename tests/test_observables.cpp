// Tests of the pattern observables: height field, power spectrum, dominant
// wavelength, symmetry measures, and the spatial and temporal classifiers.
// Synthetic fields use wavelengths NOT commensurate with the box, so that the
// sub-bin refinement of the wavelength is exercised; noise has a fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "model/observe/height_field.hpp"
#include "model/observe/pattern.hpp"
#include "model/engine/random.hpp"
#include "model/observe/spectrum.hpp"

namespace granular {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kWavelengthTolerance = 0.03;  // relative

// Sum of unit-amplitude plane waves cos(k e_j . r + phase_j) at the cell centres,
// times amplitude, plus white Gaussian noise of noise_std, smoothed as a layer would be.
HeightField plane_wave_field(double box_side, double wavelength, const std::vector<double>& directions_deg,
                             const std::vector<double>& phases, double amplitude, double noise_std,
                             std::uint64_t seed) {
  const int n = static_cast<int>(std::lround(box_side));
  const double cell = box_side / n;
  const double k = 2.0 * kPi / wavelength;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> grid(static_cast<std::size_t>(n * n));
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const double x = (ix + 0.5) * cell, y = (iy + 0.5) * cell;
      double h = 0.0;
      for (std::size_t j = 0; j < directions_deg.size(); ++j) {
        const double t = directions_deg[j] * kPi / 180.0;
        h += std::cos(k * (std::cos(t) * x + std::sin(t) * y) + (j < phases.size() ? phases[j] : 0.0));
      }
      grid[static_cast<std::size_t>(iy * n + ix)] = amplitude * h + noise_std * gauss(rng);
    }
  return height_field_from_grid(std::move(grid), n, cell);
}

double relative_wavelength_error(const PatternObservables& observed, double wavelength) {
  return observed.wavelength.wavelength / wavelength - 1.0;
}

// One pattern family at L = 100, lambda in {13.7, 9.3, 21.1}, orientation in
// {0, 17, 45} deg, noise 20 % of the amplitude.
void expect_family(const std::vector<double>& relative_directions, Pattern expected, std::uint64_t seed) {
  for (double wavelength : {13.7, 9.3, 21.1})
    for (double orientation : {0.0, 17.0, 45.0}) {
      std::vector<double> directions;
      for (double d : relative_directions) directions.push_back(orientation + d);
      const HeightField field = plane_wave_field(100.0, wavelength, directions, {0.4, 1.1, 2.3}, 1.0, 0.2, seed++);
      const PatternObservables observed = measure_pattern(field);
      SCOPED_TRACE(testing::Message() << "lambda " << wavelength << " orientation " << orientation);
      ASSERT_TRUE(observed.wavelength.found);
      EXPECT_LT(std::abs(relative_wavelength_error(observed, wavelength)), kWavelengthTolerance);
      EXPECT_EQ(classify_pattern(observed), expected)
          << "Q2 " << observed.symmetry.q2 << " Q4 " << observed.symmetry.q4 << " Q6 " << observed.symmetry.q6;
    }
}

TEST(Spectrum, NoisyStripesAtIncommensurateWavelengthsAndOrientationsGiveLambdaWithin3PercentAndStripes) {
  expect_family({0.0}, Pattern::stripes, 100);
}

TEST(Spectrum, NoisySquaresGiveLambdaWithin3PercentAndSquares) {
  expect_family({0.0, 90.0}, Pattern::squares, 200);
}

TEST(Spectrum, NoisyHexagonsGiveLambdaWithin3PercentAndHexagons) {
  expect_family({0.0, 120.0, 240.0}, Pattern::hexagons, 300);
}

// Why a box must hold three wavelengths before Figure 2 judges its lambda
// (kMinWavelengthsPerBox in experiments/fig2.cpp): the refinement's annulus
// leaves out |m| < 1.5, so a wave longer than about L / 3 is read short, and
// more so the longer it is. Squares at 0 and 17 deg, noise 20 %.
TEST(Spectrum, WavesLongerThanAThirdOfTheBoxAreReadShortBeyondTheTolerance) {
  const auto read_short = [](double wavelength, double orientation) {
    const HeightField field =
        plane_wave_field(100.0, wavelength, {orientation, orientation + 90.0}, {0.4, 1.1}, 1.0, 0.2, 17);
    const PatternObservables observed = measure_pattern(field);
    EXPECT_TRUE(observed.wavelength.found);
    return -relative_wavelength_error(observed, wavelength);
  };
  for (double orientation : {0.0, 17.0}) {
    SCOPED_TRACE(testing::Message() << "orientation " << orientation);
    const double at_three = read_short(100.0 / 3.0, orientation);
    const double at_two_and_a_half = read_short(100.0 / 2.5, orientation);
    const double at_two = read_short(100.0 / 2.0, orientation);
    EXPECT_GT(at_three, 0.0);
    EXPECT_LT(at_three, kWavelengthTolerance);
    EXPECT_GT(at_two_and_a_half, at_three);
    EXPECT_GT(at_two, 0.08);  // L / 2 reads about 44 D in L = 100 D
  }
}

TEST(Spectrum, SymmetryMeasuresTakeTheirIdealValuesForEachPattern) {
  const auto q_of = [](std::vector<double> directions) {
    return measure_pattern(plane_wave_field(100.0, 9.3, directions, {}, 1.0, 0.0, 1)).symmetry;
  };
  const SymmetryMeasures stripes = q_of({17.0});
  EXPECT_GT(stripes.q2, 0.95);  // one direction and its mirror: every even moment is 1
  EXPECT_GT(stripes.q4, 0.9);
  EXPECT_GT(stripes.q6, 0.9);
  const SymmetryMeasures squares = q_of({17.0, 107.0});
  EXPECT_LT(squares.q2, 0.05);  // perpendicular directions cancel in e^{2i theta}
  EXPECT_GT(squares.q4, 0.9);
  EXPECT_LT(squares.q6, 0.05);
  const SymmetryMeasures hexagons = q_of({17.0, 137.0, 257.0});
  EXPECT_LT(hexagons.q2, 0.05);
  EXPECT_LT(hexagons.q4, 0.05);
  EXPECT_GT(hexagons.q6, 0.9);
}

TEST(Spectrum, RectanglesGiveQ2FromThePowerRatioOfTheTwoDirections) {
  const double amplitude_ratio = 0.5;  // power ratio r = 0.25: Q2 = (1 - r) / (1 + r) = 0.6
  const int n = 100;
  const double k = 2.0 * kPi / 13.7;
  std::vector<double> grid(static_cast<std::size_t>(n * n));
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      grid[static_cast<std::size_t>(iy * n + ix)] = std::cos(k * (ix + 0.5)) + amplitude_ratio * std::cos(k * (iy + 0.5));
  const SymmetryMeasures q = measure_pattern(height_field_from_grid(std::move(grid), n, 1.0)).symmetry;
  EXPECT_NEAR(q.q2, 0.6, 0.02);
}

TEST(Spectrum, RandomRingsOfPlaneWavesAreMostlyDisordered) {
  // 48 waves of one wavelength, random directions and phases: an isotropic ring.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 360.0);
  int disordered = 0;
  const int fields = 10;
  for (int f = 0; f < fields; ++f) {
    std::vector<double> directions(48), phases(48);
    for (int j = 0; j < 48; ++j) {
      directions[static_cast<std::size_t>(j)] = uniform(rng);
      phases[static_cast<std::size_t>(j)] = uniform(rng) * kPi / 180.0;
    }
    const PatternObservables observed =
        measure_pattern(plane_wave_field(100.0, 11.3, directions, phases, 0.2, 0.2, 400 + f));
    EXPECT_LT(std::abs(relative_wavelength_error(observed, 11.3)), kWavelengthTolerance);
    if (classify_pattern(observed) == Pattern::disordered) ++disordered;
  }
  EXPECT_GE(disordered, 8);  // ~1 - 3 % of random rings pass a symmetry threshold by chance
}

TEST(Spectrum, NonIntegerBoxSideKeepsLambdaWithin3Percent) {
  const PatternObservables observed = measure_pattern(plane_wave_field(63.4, 9.3, {17.0}, {}, 1.0, 0.2, 5));
  EXPECT_EQ(observed.wavelength.found, true);
  EXPECT_LT(std::abs(relative_wavelength_error(observed, 9.3)), kWavelengthTolerance);
}

TEST(Spectrum, WallToWallTiltInTheLowestShellsDoesNotHideThePattern) {
  // A tilt of 4 D across the box is stronger than the 1 D stripes but lives in
  // shells 0 and 1, which the peak search ignores.
  const int n = 100;
  const double k = 2.0 * kPi / 9.3;
  std::vector<double> grid(static_cast<std::size_t>(n * n));
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      grid[static_cast<std::size_t>(iy * n + ix)] = 0.04 * (ix + 0.5) + std::cos(k * (iy + 0.5));
  const PatternObservables observed = measure_pattern(height_field_from_grid(std::move(grid), n, 1.0));
  EXPECT_LT(std::abs(relative_wavelength_error(observed, 9.3)), kWavelengthTolerance);
}

TEST(Spectrum, ExactlyFlatFieldHasNoDominantWavelength) {
  const HeightField field = height_field_from_grid(std::vector<double>(50 * 50, 1.5), 50, 1.0);
  const DominantWavelength result = dominant_wavelength(power_spectrum(field));
  EXPECT_FALSE(result.found);
  EXPECT_TRUE(std::isinf(result.wavelength));
  EXPECT_TRUE(std::isnan(measure_pattern(field).peak_fraction));  // no wavelength, no peak fraction
  EXPECT_EQ(classify_pattern(measure_pattern(field)), Pattern::flat);
}

TEST(PeakPowerFraction, HandPlacedModesGiveTheAnnulusShareOfTheResolvedPower) {
  // n = 16, L = 16: power 1 at |m| = 3 (two modes), 1 at |m| = 7 (two), and
  // power that must not count: |m| = 1 (below the resolved shells) and the
  // corner |m| = 8 sqrt 2 (beyond n / 2).
  PowerSpectrum spectrum;
  spectrum.cells_per_side = 16;
  spectrum.box_side = 16.0;
  spectrum.power.assign(256, 0.0);
  const auto at = [&](int mx, int my) -> double& { return spectrum.power[((my + 16) % 16) * 16 + (mx + 16) % 16]; };
  at(3, 0) = at(-3, 0) = 0.5;
  at(0, 7) = at(0, -7) = 0.5;
  at(1, 0) = 40.0;
  at(8, 8) = 40.0;
  at(8, 3) = 40.0;  // |m| = 8.54 rounds to shell 9 > n / 2: not resolved either
  const double dk = spectrum.bin_spacing();
  EXPECT_DOUBLE_EQ(peak_power_fraction(spectrum, 3.0 * dk), 0.5);
  EXPECT_DOUBLE_EQ(peak_power_fraction(spectrum, 6.0 * dk), 0.5);  // |m| = 7 only: 6 - 3 > 2.5
  EXPECT_DOUBLE_EQ(peak_power_fraction(spectrum, 5.0 * dk), 1.0);  // both within 2.5 bins
  at(8, 1) = 2.0;  // |m| = 8.06, shell 8 = n / 2: resolved, outside the annulus about 5 (total 4)
  EXPECT_DOUBLE_EQ(peak_power_fraction(spectrum, 5.0 * dk), 0.5);
  EXPECT_DOUBLE_EQ(peak_power_fraction(spectrum, 7.5 * dk), 0.75);  // |m| = 7 and 8.06
  at(8, 1) = 0.0;
  spectrum.power.assign(256, 0.0);
  EXPECT_EQ(peak_power_fraction(spectrum, 3.0 * dk), 0.0);  // no resolved power
}

TEST(Spectrum, ShellMeansEqualTheirDefinitionWithHypotPerModeForEachSizeInTurn) {
  // The spectrum reads each mode's |m| from a table built once per n: the
  // shell means must be those of hypot and round taken mode by mode, whatever
  // sizes came before (the sizes alternate, so a table of the wrong n shows).
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> power(0.0, 1.0);
  for (int n : {16, 40, 17, 16, 40}) {
    PowerSpectrum spectrum;
    spectrum.cells_per_side = n;
    spectrum.box_side = n;
    spectrum.power.resize(static_cast<std::size_t>(n * n));
    for (double& p : spectrum.power) p = power(rng);
    std::vector<double> sum(static_cast<std::size_t>(n / 2 + 1), 0.0);
    std::vector<int> modes(sum.size(), 0);
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const long shell = std::lround(std::hypot(spectrum.signed_bin(ix), spectrum.signed_bin(iy)));
        if (shell > n / 2) continue;
        sum[static_cast<std::size_t>(shell)] += spectrum.power[static_cast<std::size_t>(iy * n + ix)];
        ++modes[static_cast<std::size_t>(shell)];
      }
    const std::vector<double> shells = radial_average(spectrum);
    ASSERT_EQ(shells.size(), sum.size());
    for (std::size_t s = 0; s < sum.size(); ++s) EXPECT_EQ(shells[s], sum[s] / modes[s]) << "n = " << n << ", shell " << s;
  }
}

TEST(PeakPowerFraction, NoisyPatternsPutNearlyAllTheirPowerInTheAnnulus) {
  for (double wavelength : {9.3, 13.7, 21.1}) {
    const PatternObservables stripes = measure_pattern(plane_wave_field(100.0, wavelength, {17.0}, {}, 1.0, 0.2, 81));
    const PatternObservables squares =
        measure_pattern(plane_wave_field(100.0, wavelength, {17.0, 107.0}, {0.4, 1.1}, 1.0, 0.2, 82));
    EXPECT_GT(stripes.peak_fraction, 0.95) << wavelength;
    EXPECT_GT(squares.peak_fraction, 0.95) << wavelength;
  }
}

TEST(PeakPowerFraction, WhiteNoiseGivesTheAnnulusShareOfTheModes) {
  // Unsmoothed white noise under the Hann window has the same expected power in
  // every mode, so the fraction in an annulus chosen beforehand (|m| = 10 +- 2.5)
  // is its share of the resolved modes, counted here independently. The window
  // correlates neighbouring modes, so the fraction of one field scatters by
  // about 15 % (measured); the mean of 200 fields is within 5 % (about 5
  // standard errors; this seed: 0.6 %). At the field's own peak the fraction
  // is larger (about 1.2 times, measured): the peak is where the noise happens
  // to be strongest, which is why the threshold comes from synthetic
  // populations. Uniform noise (granular::Random, the same bits on every
  // standard library) is as white as Gaussian.
  const int n = 100, fields = 200;
  Random rng(91);
  double measured = 0.0, expected = 0.0;
  for (int f = 0; f < fields; ++f) {
    std::vector<double> grid(static_cast<std::size_t>(n * n));
    for (double& h : grid) h = rng.uniform(-1.0, 1.0);
    const PowerSpectrum spectrum = power_spectrum(height_field_from_grid(std::move(grid), n, 1.0, 0.0));
    const double centre = 10.0;
    int inside = 0, resolved = 0;
    for (int my = -n / 2; my < n / 2; ++my)
      for (int mx = -n / 2; mx < n / 2; ++mx) {
        const double m = std::hypot(mx, my);
        if (m < 1.5 || std::lround(m) > n / 2) continue;
        ++resolved;
        if (std::abs(m - centre) <= kPeakRegionHalfWidthBins) ++inside;
      }
    measured += peak_power_fraction(spectrum, centre * spectrum.bin_spacing());
    expected += static_cast<double>(inside) / resolved;
  }
  EXPECT_NEAR(measured / expected, 1.0, 0.05);
  EXPECT_LT(measured / fields, 0.1);
}

TEST(Pattern, RoughSurfaceWithoutAWavelengthIsFlatWhateverItsContrast) {
  // White noise of 1 D per cell, smoothed like a layer: contrast ~0.3 D, far
  // above the contrast threshold, but no wavelength (peak fraction ~0.2).
  const PatternObservables observed = measure_pattern(plane_wave_field(100.0, 10.0, {}, {}, 0.0, 1.0, 93));
  EXPECT_GT(observed.contrast, 2 * kFlatContrastThresholdD);
  EXPECT_LT(observed.peak_fraction, kMinPeakFraction);
  EXPECT_EQ(classify_pattern_at(observed, 100, 1.0), Pattern::flat);
  // The same measures without a peak fraction (a record from before it was
  // measured) are not called flat by it.
  PatternObservables unmeasured = observed;
  unmeasured.peak_fraction = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(classify_pattern_at(unmeasured, 100, 1.0), Pattern::flat);
}

TEST(Pattern, FlatNoisyLayerIsFlat) {
  // 0.2 D cell-to-cell roughness, the scale of a flat layer's free surface.
  const PatternObservables observed = measure_pattern(plane_wave_field(100.0, 10.0, {}, {}, 0.0, 0.2, 11));
  EXPECT_LT(observed.contrast, kFlatContrastThresholdD);
  EXPECT_EQ(classify_pattern(observed), Pattern::flat);
}

TEST(Pattern, WeakStripesAboveTheFlatThresholdAreStripes) {
  const PatternObservables observed = measure_pattern(plane_wave_field(100.0, 13.7, {17.0}, {}, 0.3, 0.06, 12));
  EXPECT_GT(observed.contrast, kFlatContrastThresholdD);
  EXPECT_EQ(classify_pattern(observed), Pattern::stripes);
  EXPECT_EQ(classify_pattern(observed, 1.0), Pattern::flat);  // the noise scale is a parameter
}

TEST(HeightField, HandPlacedSpheresFillTheirCellsAboveThePlateAndEmptyCellsTakeTheMedian) {
  // L = 3.6: n = 4 cells of side 0.9.
  const std::vector<double> x{0.2, 0.8, 0.95, 3.5, 2.0};
  const std::vector<double> y{0.3, 0.1, 0.5, 2.0, 3.59};
  const std::vector<double> z{1.5, 2.0, 1.0, 3.0, 0.7};
  const std::vector<double> d{1.0, 0.8, 1.0, 1.2, 1.0};
  const double plate = 0.5;
  const HeightField field = height_field(x, y, z, d, plate, 3.6, 0.0);
  ASSERT_EQ(field.cells_per_side, 4);
  EXPECT_DOUBLE_EQ(field.cell_side, 0.9);
  EXPECT_EQ(field.empty_cells, 12);
  const auto raw = [&](int ix, int iy) { return field.unsmoothed[static_cast<std::size_t>(iy * 4 + ix)]; };
  EXPECT_DOUBLE_EQ(raw(0, 0), 2.4 - plate);  // the higher top (z + d/2) of the two spheres in the cell
  EXPECT_DOUBLE_EQ(raw(1, 0), 1.5 - plate);  // x = 0.95 is past the cell boundary at 0.9
  EXPECT_DOUBLE_EQ(raw(3, 2), 3.6 - plate);
  EXPECT_DOUBLE_EQ(raw(2, 3), 1.2 - plate);
  const double median = 0.5 * (1.0 + 1.9);  // filled: 0.7, 1.0, 1.9, 3.1
  EXPECT_DOUBLE_EQ(raw(1, 1), median);
  EXPECT_DOUBLE_EQ(raw(3, 3), median);
  // sigma = 0: heights are the unsmoothed field minus its mean.
  double mean = 0.0;
  for (double h : field.unsmoothed) mean += h / 16.0;
  EXPECT_NEAR(field.at(0, 0), raw(0, 0) - mean, 1e-12);
  EXPECT_NEAR(field.at(2, 1), median - mean, 1e-12);
}

TEST(HeightField, OddNumberOfFilledCellsUsesTheMiddleValueAndEdgeCentresStayInTheBox) {
  const std::vector<double> x{-0.01, 3.0, 2.0};  // a centre a hair outside the box counts in the edge cell
  const std::vector<double> y{0.5, 3.0, 0.5};
  const std::vector<double> z{1.0, 4.0, 2.0};
  const std::vector<double> d(3, 1.0);
  const HeightField field = height_field(x, y, z, d, 0.0, 3.0, 0.0);
  EXPECT_EQ(field.empty_cells, 6);
  EXPECT_DOUBLE_EQ(field.unsmoothed[0], 1.5);
  EXPECT_DOUBLE_EQ(field.unsmoothed[8], 4.5);   // x = y = L lands in the last cell
  EXPECT_DOUBLE_EQ(field.unsmoothed[4], 2.5);   // median of 1.5, 2.5, 4.5
}

TEST(HeightField, SmoothedFieldHasZeroMean) {
  const std::vector<double> x{0.5, 1.5, 2.5, 7.5}, y{0.5, 4.5, 2.5, 9.5}, z{1, 2, 3, 5}, d{1, 1, 1, 1};
  const HeightField field = height_field(x, y, z, d, 0.2, 10.0);
  double sum = 0.0;
  for (double h : field.heights) sum += h;
  EXPECT_NEAR(sum, 0.0, 1e-12);
}

TEST(HeightField, MismatchedSpansAreRejected) {
  const std::vector<double> three(3, 1.0), two(2, 1.0);
  EXPECT_THROW(height_field(three, three, two, three, 0.0, 10.0), std::invalid_argument);
}

TEST(HeightField, GaussianSmoothingReflectsAtTheWallsAndPreservesTheMean) {
  const int n = 20;
  std::vector<double> spike(static_cast<std::size_t>(n * n), 0.0);
  spike[static_cast<std::size_t>(10 * n + 0)] = 1.0;  // against the x = 0 wall
  const std::vector<double> smoothed = gaussian_smooth_reflecting(spike, n, 1.0);
  double sum = 0.0;
  for (double h : smoothed) sum += h;
  EXPECT_NEAR(sum, 1.0, 1e-12);                                       // reflected, not lost
  EXPECT_EQ(smoothed[static_cast<std::size_t>(10 * n + n - 1)], 0.0);  // not wrapped to the far wall
  EXPECT_GT(smoothed[static_cast<std::size_t>(10 * n + 0)], smoothed[static_cast<std::size_t>(10 * n + 1)]);
  const std::vector<double> constant(static_cast<std::size_t>(n * n), 2.5);
  for (double h : gaussian_smooth_reflecting(constant, n, 1.0)) EXPECT_NEAR(h, 2.5, 1e-12);
}

// The smoothing by its definition: each pass's output the sum over the taps
// j = -r .. r, in that order, of the normalised kernel times the neighbour
// reflected at the walls (half-sample symmetric, modulo 2n).
std::vector<double> smoothing_by_definition(const std::vector<double>& grid, int n, double sigma) {
  const int r = static_cast<int>(std::ceil(4.0 * sigma));
  std::vector<double> kernel;
  for (int j = -r; j <= r; ++j) kernel.push_back(std::exp(-0.5 * j * j / (sigma * sigma)));
  double total = 0.0;
  for (double w : kernel) total += w;
  for (double& w : kernel) w /= total;
  const auto reflect = [n](int i) {
    const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
    return m < n ? m : 2 * n - 1 - m;
  };
  const auto at = [n](int ix, int iy) { return static_cast<std::size_t>(iy * n + ix); };
  std::vector<double> along_x(grid.size()), out(grid.size());
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      double sum = 0.0;
      for (int j = -r; j <= r; ++j) sum += kernel[static_cast<std::size_t>(j + r)] * grid[at(reflect(ix + j), iy)];
      along_x[at(ix, iy)] = sum;
    }
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      double sum = 0.0;
      for (int j = -r; j <= r; ++j) sum += kernel[static_cast<std::size_t>(j + r)] * along_x[at(ix, reflect(iy + j))];
      out[at(ix, iy)] = sum;
    }
  return out;
}

TEST(HeightField, GaussianSmoothingEqualsItsDefinitionToTheBit) {
  // Grids narrower than the kernel (n = 1, 3 at sigma = 2.3: r = 10) reflect
  // more than once; the wider ones take the fast interior path.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int n : {1, 3, 16, 41, 100})
    for (double sigma : {0.4, 1.0, 2.3}) {
      std::vector<double> grid(static_cast<std::size_t>(n * n));
      for (double& h : grid) h = noise(rng);
      const std::vector<double> expected = smoothing_by_definition(grid, n, sigma);
      const std::vector<double> smoothed = gaussian_smooth_reflecting(grid, n, sigma);
      ASSERT_EQ(smoothed.size(), expected.size());
      for (std::size_t c = 0; c < expected.size(); ++c)
        ASSERT_EQ(smoothed[c], expected[c]) << "n = " << n << ", sigma = " << sigma << ", cell " << c;
    }
}

// Spheres at random positions (1.5 per cell, some cells empty) whose tops
// follow h(r) = 3 + A cos(k e . r) above a plate at z_p.
HeightField spheres_on_surface(double wavelength, const std::vector<double>& directions_deg, std::uint64_t seed) {
  const double box = 100.0, plate = 0.37, amplitude = 0.8;
  const double k = 2.0 * kPi / wavelength;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> position(0.0, box);
  std::uniform_real_distribution<double> diameter(0.95, 1.05);
  const std::size_t count = 15000;
  std::vector<double> x(count), y(count), z(count), d(count);
  for (std::size_t i = 0; i < count; ++i) {
    x[i] = position(rng);
    y[i] = position(rng);
    d[i] = diameter(rng);
    double surface = 3.0;
    for (double deg : directions_deg) {
      const double t = deg * kPi / 180.0;
      surface += amplitude * std::cos(k * (std::cos(t) * x[i] + std::sin(t) * y[i]));
    }
    z[i] = plate + surface - 0.5 * d[i];
  }
  return height_field(x, y, z, d, plate, box);
}

TEST(HeightFieldToSpectrum, SpheresOnASinusoidalSurfaceGiveItsWavelengthAndStripes) {
  const HeightField field = spheres_on_surface(13.7, {17.0}, 21);
  EXPECT_GT(field.empty_cells, 0);  // the median filling is exercised
  const PatternObservables observed = measure_pattern(field);
  EXPECT_LT(std::abs(relative_wavelength_error(observed, 13.7)), kWavelengthTolerance);
  EXPECT_EQ(classify_pattern(observed), Pattern::stripes);
}

TEST(HeightFieldToSpectrum, SpheresOnASquarePatternGiveItsWavelengthAndSquares) {
  const PatternObservables observed = measure_pattern(spheres_on_surface(9.3, {30.0, 120.0}, 22));
  EXPECT_LT(std::abs(relative_wavelength_error(observed, 9.3)), kWavelengthTolerance);
  EXPECT_EQ(classify_pattern(observed), Pattern::squares);
}

// Fields at one drive phase on consecutive cycles: sign[i] * pattern[i] plus fresh noise.
std::vector<HeightField> cycle_sequence(const std::vector<int>& which_pattern, const std::vector<double>& sign,
                                        std::uint64_t seed) {
  const std::vector<std::vector<double>> patterns{{0.0, 90.0}, {30.0}};  // squares A, stripes B
  std::vector<HeightField> fields;
  for (std::size_t i = 0; i < sign.size(); ++i)
    fields.push_back(plane_wave_field(60.0, 8.7, patterns[static_cast<std::size_t>(which_pattern[i])], {0.5, 1.0},
                                      sign[i], 0.3, seed + i));
  return fields;
}

TEST(TemporalResponse, AlternatingSignIsHalfTheDriveFrequency) {
  const auto fields = cycle_sequence({0, 0, 0, 0, 0}, {1, -1, 1, -1, 1}, 31);
  const TemporalCorrelations c = temporal_correlations(fields);
  EXPECT_LT(*c.c1, -kStrongCorrelation);
  EXPECT_GT(*c.c2, kStrongCorrelation);
  EXPECT_EQ(classify_temporal_response(c), Response::f2);
}

TEST(TemporalResponse, PeriodFourSequenceABMinusAMinusBIsAQuarterOfTheDriveFrequency) {
  const auto fields = cycle_sequence({0, 1, 0, 1, 0, 1}, {1, 1, -1, -1, 1, 1}, 41);
  const TemporalCorrelations c = temporal_correlations(fields);
  EXPECT_LT(*c.c2, -kStrongCorrelation);
  ASSERT_TRUE(c.c4.has_value());
  EXPECT_GT(*c.c4, kStrongCorrelation);
  EXPECT_EQ(classify_temporal_response(c), Response::f4);
  // Four cycles only: no C4, C2 alone decides.
  const std::vector<HeightField> four(fields.begin(), fields.begin() + 4);
  EXPECT_FALSE(temporal_correlations(four).c4.has_value());
  EXPECT_EQ(classify_temporal_response(temporal_correlations(four)), Response::f4);
}

TEST(TemporalResponse, ConstantPatternIsTheDriveFrequency) {
  const auto fields = cycle_sequence({0, 0, 0, 0}, {1, 1, 1, 1}, 51);
  const TemporalCorrelations c = temporal_correlations(fields);
  EXPECT_GT(*c.c1, kStrongCorrelation);
  EXPECT_EQ(classify_temporal_response(c), Response::f1);
}

TEST(TemporalResponse, TooFewCyclesUncorrelatedOrFlatFieldsAreUnknown) {
  EXPECT_EQ(classify_temporal_response(temporal_correlations(cycle_sequence({0, 0}, {1, -1}, 61))), Response::unknown);
  std::vector<HeightField> noise;
  for (int i = 0; i < 5; ++i) noise.push_back(plane_wave_field(60.0, 8.7, {}, {}, 0.0, 0.3, 70 + i));
  EXPECT_EQ(classify_temporal_response(temporal_correlations(noise)), Response::unknown);
  const std::vector<HeightField> flat(4, height_field_from_grid(std::vector<double>(100, 0.0), 10, 1.0));
  EXPECT_EQ(classify_temporal_response(temporal_correlations(flat)), Response::unknown);
}

TEST(ImpactResponse, ImpactPatternGivesThePeriodOfTheLayer) {
  const auto response = [](std::vector<int> counts) { return response_from_impacts(counts); };
  EXPECT_EQ(response({1, 1, 1}), Response::f1);
  EXPECT_EQ(response({1, 0, 1, 0}), Response::f2);
  EXPECT_EQ(response({0, 1, 0, 1, 0, 1}), Response::f2);
  EXPECT_EQ(response({1, 0, 0, 0, 1, 0, 0, 0}), Response::f4);
  EXPECT_EQ(response({1, 1, 0, 0, 1, 1, 0, 0}), Response::f4);
  EXPECT_EQ(response({480, 35, 510, 20, 495, 41}), Response::f2);  // per-particle counts: strong and weak landings
  EXPECT_EQ(response({2, 1, 2, 1}), Response::f1);                  // chattering still lands every cycle
  EXPECT_EQ(response({0, 0, 0, 0}), Response::unknown);
  EXPECT_EQ(response({1, 0, 0, 1, 0, 0}), Response::unknown);  // period 3 is none of f, f/2, f/4
  EXPECT_EQ(response({1, 0, 1}), Response::unknown);           // fewer than two periods seen
  EXPECT_EQ(response({}), Response::unknown);
}

TEST(ImpactResponse, ImpactTimesAreBinnedIntoDriveCycles) {
  const double period = 2.0;
  const std::vector<double> times{10.1, 13.9, 14.2, 18.0, 21.7, -5.0, 100.0};  // cycles from t = 10
  const std::vector<int> counts = impacts_per_cycle(times, 10.0, period, 6);
  EXPECT_EQ(counts, (std::vector<int>{1, 1, 1, 0, 1, 1}));
  EXPECT_EQ(response_from_impacts(impacts_per_cycle(std::vector<double>{0.5, 2.5, 4.5, 6.5}, 0.0, 1.0, 8)),
            Response::f2);
}

TEST(Names, ToStringNamesEveryValue) {
  EXPECT_EQ(to_string(Pattern::flat), "flat");
  EXPECT_EQ(to_string(Pattern::stripes), "stripes");
  EXPECT_EQ(to_string(Pattern::squares), "squares");
  EXPECT_EQ(to_string(Pattern::hexagons), "hexagons");
  EXPECT_EQ(to_string(Pattern::disordered), "disordered");
  EXPECT_EQ(to_string(Response::f1), "f");
  EXPECT_EQ(to_string(Response::f2), "f/2");
  EXPECT_EQ(to_string(Response::f4), "f/4");
  EXPECT_EQ(to_string(Response::unknown), "unknown");
}

}  // namespace
}  // namespace granular
