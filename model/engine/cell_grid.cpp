#include "model/engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include <stdexcept>

#include "model/engine/flight.hpp"

namespace granular {

CellGrid::CellGrid(double box, double min_side, double z_floor, double z_ceiling, std::size_t particles)
    : z_floor_(z_floor) {
  nx_ = ny_ = std::max(1, static_cast<std::int32_t>(std::floor(box / min_side)));
  side_x_ = side_y_ = box / nx_;
  side_z_ = min_side;
  nz_ = std::max(3, static_cast<std::int32_t>(std::ceil((z_ceiling - z_floor) / side_z_)));
  head_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_, -1);
  next_.assign(particles + 1, -1);
  prev_.assign(particles, -1);
  tabulate_offsets();
}

void CellGrid::tabulate_offsets() {
  std::size_t k = 0;
  for (std::int32_t dz = -1; dz <= 1; ++dz)
    for (std::int32_t dy = -1; dy <= 1; ++dy)
      for (std::int32_t dx = -1; dx <= 1; ++dx) offsets_[k++] = (dz * ny_ + dy) * nx_ + dx;
}

CellGrid CellGrid::periodic_cube(double box, double min_side, std::size_t particles) {
  CellGrid grid;
  grid.periodic_ = true;
  grid.nx_ = grid.ny_ = grid.nz_ = static_cast<std::int32_t>(std::floor(box / min_side));
  if (grid.nx_ < 3) throw std::invalid_argument("periodic cube: the box must hold at least 3 cells a side");
  grid.side_x_ = grid.side_y_ = grid.side_z_ = box / grid.nx_;
  grid.z_floor_ = 0.0;
  grid.head_.assign(static_cast<std::size_t>(grid.nx_) * grid.ny_ * grid.nz_, -1);
  grid.next_.assign(particles + 1, -1);
  grid.prev_.assign(particles, -1);
  return grid;
}

std::int32_t CellGrid::cell_of(const Vec3& r) const {
  const auto clamp_floor = [](double u, std::int32_t n) {
    return static_cast<std::int32_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(n - 1)));
  };
  return index(clamp_floor(r.x() / side_x_, nx_), clamp_floor(r.y() / side_y_, ny_),
               clamp_floor((r.z() - z_floor_) / side_z_, nz_));
}

bool CellGrid::holds(std::int32_t cell, const Vec3& r, double slack) const {
  const Vec3 lo = r - Vec3::Constant(slack), hi = r + Vec3::Constant(slack);
  const auto [cx, cy, cz] = coords(cell);
  const auto [lx, ly, lz] = coords(cell_of(lo));
  const auto [hx, hy, hz] = coords(cell_of(hi));
  return lx <= cx && cx <= hx && ly <= cy && cy <= hy && lz <= cz && cz <= hz;
}

bool CellGrid::wraps(std::int32_t cell, Direction d) const {
  if (!periodic_) return false;
  const auto [cx, cy, cz] = coords(cell);
  switch (d) {
    case x_down: return cx == 0;
    case x_up: return cx == nx_ - 1;
    case y_down: return cy == 0;
    case y_up: return cy == ny_ - 1;
    case z_down: return cz == 0;
    case z_up: return cz == nz_ - 1;
  }
  return false;
}

std::int32_t CellGrid::neighbour(std::int32_t cell, Direction d) const {
  if (!periodic_) {  // crossings never leave the box, so no wrapping
    const std::int32_t strides[] = {-1, 1, -nx_, nx_, -nx_ * ny_, nx_ * ny_};
    return cell + strides[d];
  }
  const auto [cx, cy, cz] = coords(cell);
  const auto step = [](std::int32_t i, std::int32_t delta, std::int32_t n) {
    const std::int32_t j = i + delta;
    return j < 0 ? j + n : (j >= n ? j - n : j);
  };
  switch (d) {
    case x_down: return index(step(cx, -1, nx_), cy, cz);
    case x_up: return index(step(cx, 1, nx_), cy, cz);
    case y_down: return index(cx, step(cy, -1, ny_), cz);
    case y_up: return index(cx, step(cy, 1, ny_), cz);
    case z_down: return index(cx, cy, step(cz, -1, nz_));
    case z_up: return index(cx, cy, step(cz, 1, nz_));
  }
  return cell;
}

CellGrid::Crossing CellGrid::next_crossing(std::int32_t cell, const Vec3& r, const Vec3& v, double g) const {
  const auto [cx, cy, cz] = coords(cell);
  Crossing best;
  const auto consider = [&best](double t, Direction d) {
    if (t < best.time) best = {std::max(t, 0.0), d};
  };
  // Linear faces: a face on the box wall is no crossing (the wall comes first).
  if (v.x() > 0.0 && (cx < nx_ - 1 || periodic_)) consider(((cx + 1) * side_x_ - r.x()) / v.x(), x_up);
  if (v.x() < 0.0 && (cx > 0 || periodic_)) consider((cx * side_x_ - r.x()) / v.x(), x_down);
  if (v.y() > 0.0 && (cy < ny_ - 1 || periodic_)) consider(((cy + 1) * side_y_ - r.y()) / v.y(), y_up);
  if (v.y() < 0.0 && (cy > 0 || periodic_)) consider((cy * side_y_ - r.y()) / v.y(), y_down);
  if (g == 0.0) {  // no gravity: z is linear too
    if (v.z() > 0.0 && std::isfinite(layer_top(cz))) consider((layer_top(cz) - r.z()) / v.z(), z_up);
    if (v.z() < 0.0 && std::isfinite(layer_bottom(cz))) consider((layer_bottom(cz) - r.z()) / v.z(), z_down);
    return best;
  }
  // Parabolic faces: up through the top if the apex reaches it, else down through the bottom.
  const double top = layer_top(cz);
  bool leaves_through_top = false;
  if (std::isfinite(top) && v.z() > 0.0) {
    const double climb = rise_time(std::max(top - r.z(), 0.0), v.z(), g);
    if (std::isfinite(climb)) {
      consider(climb, z_up);
      leaves_through_top = true;
    }
  }
  const double bottom = layer_bottom(cz);
  if (!leaves_through_top && std::isfinite(bottom)) {
    // The positive root of g t^2/2 - vz t - drop = 0, in the form without cancellation.
    const double drop = std::max(r.z() - bottom, 0.0);
    const double root = std::sqrt(v.z() * v.z() + 2.0 * g * drop);
    if (v.z() > 0.0) consider((v.z() + root) / g, z_down);
    else consider(root - v.z() > 0.0 ? 2.0 * drop / (root - v.z()) : 0.0, z_down);
  }
  return best;
}

void CellGrid::clear() {
  std::fill(head_.begin(), head_.end(), -1);
  std::fill(next_.begin(), next_.end(), -1);
  std::fill(prev_.begin(), prev_.end(), -1);
}

void CellGrid::insert(std::int32_t p, std::int32_t cell) {
  prev_[p] = -1;
  next_of(p) = head_[cell];
  if (head_[cell] >= 0) prev_[head_[cell]] = p;
  head_[cell] = p;
}

void CellGrid::remove(std::int32_t p, std::int32_t cell) {
  if (prev_[p] >= 0) next_of(prev_[p]) = next_of(p);
  else head_[cell] = next_of(p);
  if (next_of(p) >= 0) prev_[next_of(p)] = prev_[p];
  prev_[p] = next_of(p) = -1;
}

}  // namespace granular
