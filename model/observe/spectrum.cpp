#include "model/observe/spectrum.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_complex.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

namespace granular {

namespace {

struct WavetableDeleter {
  void operator()(gsl_fft_complex_wavetable* table) const { gsl_fft_complex_wavetable_free(table); }
};
struct WorkspaceDeleter {
  void operator()(gsl_fft_complex_workspace* work) const { gsl_fft_complex_workspace_free(work); }
};

void check_gsl(int status, const char* what) {
  if (status != GSL_SUCCESS) throw std::runtime_error(std::string("power_spectrum: ") + what + ": " + gsl_strerror(status));
}

// The modes of an n x n spectrum, row-major in FFT order: |m| in bins (hypot's
// own value) and its shell round(|m|). Every pass over the modes reads them
// here instead of calling hypot per mode, which was most of the cost of a
// measurement (ideal_symmetry measures nine fields per classified cycle); the
// numbers are the same to the bit. Built once per n and never changed, so a
// reference stays valid: the map's nodes do not move.
struct ModeGeometry {
  std::vector<double> radius;
  std::vector<long> shell;
};

const ModeGeometry& mode_geometry(const PowerSpectrum& spectrum) {
  static std::mutex mutex;
  static std::map<int, ModeGeometry> by_size;
  const int n = spectrum.cells_per_side;
  const std::lock_guard lock(mutex);
  auto [entry, inserted] = by_size.try_emplace(n);
  if (inserted) {
    ModeGeometry& g = entry->second;
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix) {
        const double m = std::hypot(static_cast<double>(spectrum.signed_bin(ix)),
                                    static_cast<double>(spectrum.signed_bin(iy)));
        g.radius.push_back(m);
        g.shell.push_back(std::lround(m));
      }
  }
  return entry->second;
}

}  // namespace

double PowerSpectrum::bin_spacing() const { return 2.0 * std::numbers::pi / box_side; }

PowerSpectrum power_spectrum(const HeightField& field) {
  const int n = field.cells_per_side;
  const std::size_t count = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  if (n < 1 || field.heights.size() != count) throw std::invalid_argument("power_spectrum: field is not n x n");

  std::vector<double> window(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double s = std::sin(std::numbers::pi * (i + 0.5) / n);
    window[static_cast<std::size_t>(i)] = s * s;
  }

  // GSL packed complex layout: re, im interleaved; strides count complex numbers.
  std::vector<double> data(2 * count, 0.0);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(n) + static_cast<std::size_t>(ix);
      data[2 * c] = field.heights[c] * window[static_cast<std::size_t>(ix)] * window[static_cast<std::size_t>(iy)];
    }

  // The GSL error-handler policy is the application's (process-wide state, not
  // ours to switch); with the handler off, a failure arrives here as a status.
  std::unique_ptr<gsl_fft_complex_wavetable, WavetableDeleter> table(gsl_fft_complex_wavetable_alloc(static_cast<std::size_t>(n)));
  std::unique_ptr<gsl_fft_complex_workspace, WorkspaceDeleter> work(gsl_fft_complex_workspace_alloc(static_cast<std::size_t>(n)));
  int status = (table && work) ? GSL_SUCCESS : GSL_ENOMEM;
  for (int iy = 0; iy < n && status == GSL_SUCCESS; ++iy)  // rows: contiguous
    status = gsl_fft_complex_forward(data.data() + 2 * static_cast<std::size_t>(iy) * static_cast<std::size_t>(n), 1,
                                     static_cast<std::size_t>(n), table.get(), work.get());
  for (int ix = 0; ix < n && status == GSL_SUCCESS; ++ix)  // columns: stride n
    status = gsl_fft_complex_forward(data.data() + 2 * static_cast<std::size_t>(ix), static_cast<std::size_t>(n),
                                     static_cast<std::size_t>(n), table.get(), work.get());
  check_gsl(status, "FFT");

  PowerSpectrum spectrum;
  spectrum.cells_per_side = n;
  spectrum.box_side = field.box_side();
  spectrum.power.resize(count);
  for (std::size_t c = 0; c < count; ++c) spectrum.power[c] = data[2 * c] * data[2 * c] + data[2 * c + 1] * data[2 * c + 1];
  return spectrum;
}

std::vector<double> radial_average(const PowerSpectrum& spectrum) {
  const int n = spectrum.cells_per_side;
  const int last_shell = n / 2;
  std::vector<double> sum(static_cast<std::size_t>(last_shell + 1), 0.0);
  std::vector<int> modes(sum.size(), 0);
  const ModeGeometry& modes_of = mode_geometry(spectrum);
  for (std::size_t c = 0; c < static_cast<std::size_t>(n) * static_cast<std::size_t>(n); ++c) {
    const long shell = modes_of.shell[c];
    if (shell > last_shell) continue;
    sum[static_cast<std::size_t>(shell)] += spectrum.power[c];
    ++modes[static_cast<std::size_t>(shell)];
  }
  for (std::size_t s = 0; s < sum.size(); ++s)
    if (modes[s] > 0) sum[s] /= modes[s];
  return sum;
}

DominantWavelength dominant_wavelength(const PowerSpectrum& spectrum) {
  DominantWavelength result;
  result.wavelength = std::numeric_limits<double>::infinity();
  const std::vector<double> shells = radial_average(spectrum);
  const int last_shell = static_cast<int>(shells.size()) - 1;
  int peak = -1;
  double peak_power = 0.0;
  for (int s = kFirstResolvedShell; s <= last_shell; ++s)
    if (shells[static_cast<std::size_t>(s)] > peak_power) {
      peak_power = shells[static_cast<std::size_t>(s)];
      peak = s;
    }
  if (peak < 0) return result;
  // Power that is only the rounding left by the mean removal (a constant field)
  // is no pattern: require the peak shell to hold a non-negligible share.
  double total_power = 0.0;
  for (double p : spectrum.power) total_power += p;
  const double peak_shell_mean_fraction = peak_power / total_power;
  if (!(peak_shell_mean_fraction > kNegligiblePowerFraction)) return result;

  // Power-weighted centroid of |m| over an annulus re-centred on the estimate:
  // a compact Hann peak is nearly symmetric about its true |m|, so the centroid
  // lands between bins where a shell argmax cannot.
  const int n = spectrum.cells_per_side;
  const double lowest_resolved = kFirstResolvedShell - 0.5;
  double centre = peak;
  const std::vector<double>& radius = mode_geometry(spectrum).radius;
  for (int iteration = 0; iteration < kPeakRefinementIterations; ++iteration) {
    double weight = 0.0, weighted = 0.0;
    for (std::size_t c = 0; c < static_cast<std::size_t>(n) * static_cast<std::size_t>(n); ++c) {
      const double m = radius[c];
      if (m < lowest_resolved || std::abs(m - centre) > kPeakRegionHalfWidthBins) continue;
      const double p = spectrum.power[c];
      weight += p;
      weighted += p * m;
    }
    if (!(weight > 0.0)) break;
    centre = weighted / weight;
  }
  result.found = true;
  result.peak_shell = peak;
  result.wavenumber = centre * spectrum.bin_spacing();
  result.wavelength = 2.0 * std::numbers::pi / result.wavenumber;
  return result;
}

SymmetryMeasures symmetry_measures(const PowerSpectrum& spectrum, double peak_wavenumber,
                                   double band_half_width_bins) {
  const int n = spectrum.cells_per_side;
  const double centre = peak_wavenumber / spectrum.bin_spacing();
  const double lowest_resolved = kFirstResolvedShell - 0.5;
  double total = 0.0;
  std::complex<double> moment2{}, moment4{}, moment6{};
  const std::vector<double>& radius = mode_geometry(spectrum).radius;
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const double m = radius[static_cast<std::size_t>(iy * n + ix)];
      if (m < lowest_resolved || std::abs(m - centre) > band_half_width_bins) continue;
      const double p = spectrum.power[static_cast<std::size_t>(iy * n + ix)];
      const double theta = std::atan2(static_cast<double>(spectrum.signed_bin(iy)), static_cast<double>(spectrum.signed_bin(ix)));
      total += p;
      moment2 += p * std::polar(1.0, 2.0 * theta);
      moment4 += p * std::polar(1.0, 4.0 * theta);
      moment6 += p * std::polar(1.0, 6.0 * theta);
    }
  SymmetryMeasures q;
  if (!(total > 0.0)) return q;
  q.q2 = std::abs(moment2) / total;
  q.q4 = std::abs(moment4) / total;
  q.q6 = std::abs(moment6) / total;
  return q;
}

double peak_power_fraction(const PowerSpectrum& spectrum, double peak_wavenumber) {
  const int n = spectrum.cells_per_side;
  const double centre = peak_wavenumber / spectrum.bin_spacing();
  const double lowest_resolved = kFirstResolvedShell - 0.5;
  double inside = 0.0, resolved = 0.0;
  const ModeGeometry& modes = mode_geometry(spectrum);
  for (std::size_t c = 0; c < static_cast<std::size_t>(n) * static_cast<std::size_t>(n); ++c) {
    const double m = modes.radius[c];
    if (m < lowest_resolved || modes.shell[c] > n / 2) continue;
    const double p = spectrum.power[c];
    resolved += p;
    if (std::abs(m - centre) <= kPeakRegionHalfWidthBins) inside += p;
  }
  return resolved > 0.0 ? inside / resolved : 0.0;
}

double contrast(const HeightField& field) {
  if (field.heights.empty()) return 0.0;
  double mean = 0.0;
  for (double h : field.heights) mean += h;
  mean /= static_cast<double>(field.heights.size());
  double variance = 0.0;
  for (double h : field.heights) variance += (h - mean) * (h - mean);
  return std::sqrt(variance / static_cast<double>(field.heights.size()));
}

}  // namespace granular
