#pragma once
// Spatial spectrum of a height field and the pattern measures read from it.
//
// power_spectrum:
//   P(kx, ky) = |F[w h](kx, ky)|^2,  w(ix, iy) = w1(ix) w1(iy),
//   w1(i) = sin^2(pi (i + 1/2) / n)  (Hann window sampled at the cell centres),
//   F the 2-D DFT (GSL mixed-radix complex FFT on rows, then columns; any n).
//   The window tapers the field to zero at the walls, so a wavelength that is
//   not commensurate with L gives a compact peak instead of a leaking ridge.
//   Index i (0 <= i < n) of either axis is the signed bin m = i for i <= n/2,
//   m = i - n otherwise, i.e. wavenumber k = 2 pi m / L. P is not normalised:
//   everything read from it below is a ratio.
//
// radial_average: shell s holds the modes with round(|m|) = s, |m| = |k| L / 2pi,
//   i.e. |k| in [(s - 1/2) dk, (s + 1/2) dk), dk = 2 pi / L, for s = 0 .. n/2
//   (corner modes beyond n/2 are left out: their shells are incomplete).
//   Value: the MEAN of P over the shell, so that white noise is flat in s.
//
// dominant_wavelength:
//   1. peak shell s* = argmax of the shell mean over s >= kFirstResolvedShell = 2.
//      Rule: shells 0 and 1 are ignored, because the Hann window spreads the
//      zero mode over |m| < 2 (its main lobe is +-2 bins wide), so any residual
//      mean or wall-to-wall tilt appears there.
//   2. refinement below the bin spacing: c = sum P |m| / sum P over the annulus
//      | |m| - c | <= kPeakRegionHalfWidthBins (= 2.5, the Hann main lobe plus half
//      a bin), starting from c = s* and re-centred kPeakRefinementIterations times.
//      Chosen over a parabolic fit to the log of the shell mean, which was
//      tried on the same synthetic stripes (L = 100, lambda 5.3 - 21.1, 0/17/45 deg,
//      20 % noise): centroid error <= 0.9 %, parabola up to 5 % (an oblique peak
//      falls on few modes, so the shell mean is lumpy). The centroid is biased
//      LOW in lambda (the annulus holds more modes on its outer side): about
//      -0.1 % at L/10, -0.3 % at L/7, -0.8 % at L/4.7, -2.5 % at L/3; and
//      beyond L/3, where the annulus meets the ignored shells, fast: squares
//      in L = 100 read -3.5 % at L/2.5 and -12 % at L/2, and L/1.5 reads as
//      L/2.1. So lambda is measured faithfully up to about L/3 (the test
//      WavesLongerThanAThirdOfTheBoxAreReadShortBeyondTheTolerance).
//   k = 2 pi c / L, lambda = 2 pi / k. found = false (k = 0, lambda = inf) if
//   the peak shell's mean power is below kNegligiblePowerFraction (1e-12, an
//   amplitude ratio of 1e-6) of the total power: e.g. a constant field, whose
//   only power is the rounding left by the mean removal.
//
// symmetry_measures: over the dominant annulus | |k| - k* | <= kSymmetryBandHalfWidthBins dk
//   (= 2 bins, the Hann main lobe; modes with |m| < 1.5 excluded)
//     Q_m = | sum P(k) exp(i m theta_k) | / sum P(k),  m = 2, 4, 6,
//   theta_k = atan2(ky, kx). Because P(k) = P(-k), every peak comes with its
//   mirror at theta + pi: odd m cancel identically, and even m see a pair of
//   peaks as one direction. For ideal patterns:
//     stripes  (one direction, +-k):        Q2 = Q4 = Q6 = 1,
//     squares  (two perpendicular):         Q2 = 0 (the two directions cancel),
//                                           Q4 = 1, Q6 = 0,
//     hexagons (three directions 120 deg):  Q2 = Q4 = 0, Q6 = 1,
//     disordered (ring, no order):          all small, ~ 1 / sqrt(number of peaks).
//   Q2 is thus the stripe (anisotropy) measure, Q4 needs Q2 small to mean
//   squares, Q6 needs Q2 and Q4 small to mean hexagons. Rectangles with
//   power ratio r between the two directions give Q2 = |1 - r| / (1 + r).
//   The finite width of a peak (about +-0.6 bin across) spreads its angle by
//   ~0.6 / |m| rad, lowering Q_j by ~exp(-j^2 (0.6 / |m|)^2 / 2): measured Q6 of
//   hexagons (and stripes) 0.95 at lambda = L/10.8, 0.89 at L/7.3, 0.77 at L/4.7,
//   and of stripes 0.5 at L/3;
//   so symmetry is reliable for lambda <= L/4.
//
// peak_power_fraction: the share of the resolved power (modes with
//   |m| >= kFirstResolvedShell - 1/2 and round(|m|) <= n/2, the modes of the
//   shells and of the refinement) that lies in the dominant annulus
//   | |m| - c | <= kPeakRegionHalfWidthBins, c = peak_wavenumber / dk: the
//   annulus the wavelength is refined over. It says whether the field has a
//   wavelength at all. A pattern puts nearly all its power there (an ideal
//   stripe: 1; the harmonics of a strongly nonlinear pattern take a little);
//   a surface rough on the grain scale spreads its power over every shell, so
//   the annulus holds about its share of the modes, weighted by the spectrum's
//   fall with |k| (the synthetic tables in the header of pattern.hpp). 0 if the
//   resolved modes hold no power.
//
// contrast: standard deviation of HeightField::heights (smoothed, mean removed), in D.
#include <vector>

#include "model/observe/height_field.hpp"

namespace granular {

inline constexpr int kFirstResolvedShell = 2;
inline constexpr double kPeakRegionHalfWidthBins = 2.5;
inline constexpr int kPeakRefinementIterations = 4;
inline constexpr double kSymmetryBandHalfWidthBins = 2.0;
inline constexpr double kNegligiblePowerFraction = 1e-12;

struct PowerSpectrum {
  int cells_per_side = 0;     // n
  double box_side = 0.0;      // L, in D
  std::vector<double> power;  // row-major [iy * n + ix], FFT order on both axes

  // Signed bin m of FFT index i: wavenumber 2 pi m / L.
  int signed_bin(int index) const { return index <= cells_per_side / 2 ? index : index - cells_per_side; }
  double bin_spacing() const;  // dk = 2 pi / L
};

struct DominantWavelength {
  bool found = false;
  int peak_shell = 0;        // s*
  double wavenumber = 0.0;   // refined k, in 1/D
  double wavelength = 0.0;   // 2 pi / k, in D (infinity if not found)
};

struct SymmetryMeasures {
  double q2 = 0.0;
  double q4 = 0.0;
  double q6 = 0.0;
};

PowerSpectrum power_spectrum(const HeightField& field);

std::vector<double> radial_average(const PowerSpectrum& spectrum);

DominantWavelength dominant_wavelength(const PowerSpectrum& spectrum);

// All zero if the band holds no power.
SymmetryMeasures symmetry_measures(const PowerSpectrum& spectrum, double peak_wavenumber,
                                   double band_half_width_bins = kSymmetryBandHalfWidthBins);

double peak_power_fraction(const PowerSpectrum& spectrum, double peak_wavenumber);

double contrast(const HeightField& field);

}  // namespace granular
