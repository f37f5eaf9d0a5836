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

  auto idx = [n](int ix, int iy) { return static_cast<std::size_t>(iy) * static_cast<std::size_t>(n) + static_cast<std::size_t>(ix); };
  std::vector<double> along_x(result.size());
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      double sum = 0.0;
      for (int j = -radius; j <= radius; ++j)
        sum += kernel[static_cast<std::size_t>(j + radius)] * result[idx(reflect_index(ix + j, n), iy)];
      along_x[idx(ix, iy)] = sum;
    }
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      double sum = 0.0;
      for (int j = -radius; j <= radius; ++j)
        sum += kernel[static_cast<std::size_t>(j + radius)] * along_x[idx(ix, reflect_index(iy + j, n))];
      result[idx(ix, iy)] = sum;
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
