#pragma once
// The height field of the layer: the surface h(x, y) whose spatial spectrum
// shows the standing-wave pattern (stripes, squares, hexagons).
//
// Grid: the square box [0, L) x [0, L) is cut into n x n cells, n = round(L),
// of side a = L / n (about one sphere diameter D; L need not be an integer).
// Cell (ix, iy) covers [ix a, (ix+1) a) x [iy a, (iy+1) a); storage is
// row-major, index iy * n + ix (a row is a line of constant y).
//
// Kernel (height_field):
//   raw(ix, iy) = max over spheres i with centre in the cell of (z_i + d_i/2) - z_p,
//   empty cells  = median of the filled cells (so a hole is neither a peak nor
//                  a trough and adds no spectral power of its own),
//   smoothed     = G_sigma * raw, a separable sampled Gaussian of sigma cells,
//                  edges REFLECTING (half-sample symmetric: cell -1 mirrors cell 0),
//                  because the box has solid side walls: periodic edges would
//                  join opposite walls and create a spurious step,
//   heights      = smoothed - mean(smoothed).
// A centre outside [0, L) (at most rounding error for a sphere in the box) is
// counted in the nearest edge cell.
//
// Contract: heights has n*n entries and zero mean (to rounding); unsmoothed
// keeps the plate-relative heights (empty cells filled, mean NOT removed);
// the inputs are not modified; no state is kept between calls.
#include <cstddef>
#include <span>
#include <vector>

namespace granular {

inline constexpr double kDefaultSmoothingSigmaCells = 1.0;

struct HeightField {
  int cells_per_side = 0;          // n
  double cell_side = 0.0;          // L / n, in D
  std::vector<double> heights;     // smoothed, mean removed, row-major [iy * n + ix], in D
  std::vector<double> unsmoothed;  // plate-relative, empty cells median-filled, in D
  int empty_cells = 0;             // how many cells held no sphere centre

  double box_side() const { return cells_per_side * cell_side; }
  double at(int ix, int iy) const { return heights[static_cast<std::size_t>(iy * cells_per_side + ix)]; }
};

// The height field of a set of spheres above a plate at height plate_height,
// in a square box of side box_side. x, y, z, diameter: one entry per sphere.
// Throws std::invalid_argument if the spans differ in length, box_side < 0.5
// or smoothing_sigma_cells < 0 (sigma = 0 means no smoothing).
HeightField height_field(std::span<const double> x, std::span<const double> y,
                         std::span<const double> z, std::span<const double> diameter,
                         double plate_height, double box_side,
                         double smoothing_sigma_cells = kDefaultSmoothingSigmaCells);

// The same smoothing and mean removal applied to an already gridded field
// (row-major, n*n values): the entry point for synthetic test fields, so that
// they pass through exactly the processing of a simulated layer.
HeightField height_field_from_grid(std::vector<double> unsmoothed, int cells_per_side,
                                   double cell_side,
                                   double smoothing_sigma_cells = kDefaultSmoothingSigmaCells);

// Separable Gaussian smoothing of a row-major n x n grid with reflecting edges.
// Kernel exp(-j^2 / (2 sigma^2)) for |j| <= ceil(4 sigma), normalised to sum 1;
// the operator is symmetric with unit row sums, so it also preserves the mean.
std::vector<double> gaussian_smooth_reflecting(std::span<const double> grid, int cells_per_side,
                                               double sigma_cells);

}  // namespace granular
