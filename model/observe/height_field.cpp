#include "model/observe/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace granular {

namespace {

// Half-sample symmetric reflection of an index into [0, n): ... 1 0 | 0 1 ... n-1 | n-1 n-2 ...
// Taken modulo the period 2n so that kernels wider than the grid still work.
int reflect_index(int index, int n) {
  const int period = 2 * n;
  int m = index % period;
  if (m < 0) m += period;
  return m < n ? m : period - 1 - m;
}

int cell_of(double coordinate, double cell_side, int n) {
  const double cell = std::floor(coordinate / cell_side);
  if (!(cell >= 0.0)) return 0;  // also catches NaN
  if (cell >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(cell);
}

double median_of(std::vector<double> values) {
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle), values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return 0.5 * (lower + upper);
}

}  // namespace

std::vector<double> gaussian_smooth_reflecting(std::span<const double> grid, int cells_per_side,
                                               double sigma_cells) {
  const int n = cells_per_side;
  if (n < 1 || grid.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n))
    throw std::invalid_argument("gaussian_smooth_reflecting: grid is not n x n");
  if (!(sigma_cells >= 0.0)) throw std::invalid_argument("gaussian_smooth_reflecting: sigma < 0");
  std::vector<double> result(grid.begin(), grid.end());
  if (sigma_cells == 0.0) return result;

  const int radius = static_cast<int>(std::ceil(4.0 * sigma_cells));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (int j = -radius; j <= radius; ++j)
    kernel[static_cast<std::size_t>(j + radius)] = std::exp(-0.5 * j * j / (sigma_cells * sigma_cells));
  const double kernel_sum = std::accumulate(kernel.begin(), kernel.end(), 0.0);
  for (double& w : kernel) w /= kernel_sum;

  // Each output is the sum over j = -radius .. radius, in that order, of
  // kernel_j times the reflected neighbour. Both passes keep that order (and
  // so the bits) but take the taps outermost, each tap added to a whole row at
  // once (rows lie in memory order; the sums are independent, so they
  // vectorise), reflecting only the cells within radius of a wall.
  const auto un = static_cast<std::size_t>(n);
  std::vector<double> along_x(result.size(), 0.0);
  for (std::size_t iy = 0; iy < un; ++iy) {
    const double* row = result.data() + iy * un;
    double* sum = along_x.data() + iy * un;
    for (int j = -radius; j <= radius; ++j) {
      const double w = kernel[static_cast<std::size_t>(j + radius)];
      const int inner_begin = std::min(std::max(0, -j), n), inner_end = std::max(inner_begin, std::min(n, n - j));
      for (int ix = 0; ix < inner_begin; ++ix) sum[ix] += w * row[reflect_index(ix + j, n)];
      for (int ix = inner_begin; ix < inner_end; ++ix) sum[ix] += w * row[ix + j];
      for (int ix = inner_end; ix < n; ++ix) sum[ix] += w * row[reflect_index(ix + j, n)];
    }
  }
  std::fill(result.begin(), result.end(), 0.0);
  for (std::size_t iy = 0; iy < un; ++iy) {
    double* sum = result.data() + iy * un;
    for (int j = -radius; j <= radius; ++j) {
      const double w = kernel[static_cast<std::size_t>(j + radius)];
      const double* row = along_x.data() + static_cast<std::size_t>(reflect_index(static_cast<int>(iy) + j, n)) * un;
      for (std::size_t ix = 0; ix < un; ++ix) sum[ix] += w * row[ix];
    }
  }
  return result;
}

HeightField height_field_from_grid(std::vector<double> unsmoothed, int cells_per_side,
                                   double cell_side, double smoothing_sigma_cells) {
  if (!(cell_side > 0.0)) throw std::invalid_argument("height_field_from_grid: cell_side <= 0");
  HeightField field;
  field.cells_per_side = cells_per_side;
  field.cell_side = cell_side;
  field.heights = gaussian_smooth_reflecting(unsmoothed, cells_per_side, smoothing_sigma_cells);
  field.unsmoothed = std::move(unsmoothed);
  const double mean = std::accumulate(field.heights.begin(), field.heights.end(), 0.0) /
                      static_cast<double>(field.heights.size());
  for (double& h : field.heights) h -= mean;
  return field;
}

HeightField height_field(std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, std::span<const double> diameter,
                         double plate_height, double box_side, double smoothing_sigma_cells) {
  if (y.size() != x.size() || z.size() != x.size() || diameter.size() != x.size())
    throw std::invalid_argument("height_field: x, y, z, diameter differ in length");
  if (!(box_side >= 0.5)) throw std::invalid_argument("height_field: box_side < 0.5");
  const int n = static_cast<int>(std::lround(box_side));
  const double cell_side = box_side / n;

  // -infinity marks a cell no centre has reached yet.
  constexpr double empty = -std::numeric_limits<double>::infinity();
  std::vector<double> top(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), empty);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int ix = cell_of(x[i], cell_side, n);
    const int iy = cell_of(y[i], cell_side, n);
    double& cell = top[static_cast<std::size_t>(iy) * static_cast<std::size_t>(n) + static_cast<std::size_t>(ix)];
    cell = std::max(cell, z[i] + 0.5 * diameter[i] - plate_height);
  }

  std::vector<double> filled;
  filled.reserve(top.size());
  for (double h : top)
    if (h != empty) filled.push_back(h);
  const int empty_cells = static_cast<int>(top.size() - filled.size());
  // With no sphere at all the layer is absent: a flat zero field is the honest answer.
  const double fill_value = filled.empty() ? 0.0 : median_of(std::move(filled));
  for (double& h : top)
    if (h == empty) h = fill_value;

  HeightField field = height_field_from_grid(std::move(top), n, cell_side, smoothing_sigma_cells);
  field.empty_cells = empty_cells;
  return field;
}

}  // namespace granular
