#pragma once
// The neighbour grid: cubic-ish cells no smaller than the largest diameter, so a
// sphere can touch only spheres in its own and the 26 adjacent cells, and each
// cell keeps a doubly linked list of its spheres. Columns cover the box exactly
// (side L / floor(L / d_max)); layers start below the plate's lowest point, and
// the top layer is open upward, so a sphere thrown arbitrarily high stays in the
// grid (in the top layer) without growing it. Crossing a cell face is an event
// (cell_cross), predicted here: linear in x and y, a parabola in z.
//
// A periodic cube (the validation gas) wraps all three axes instead: n >= 3
// cells a side, no open layers, and a sphere leaving through a box face comes
// back through the opposite one (wraps() says so; the caller shifts it by L).
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "model/engine/vec3.hpp"

namespace granular {

class CellGrid {
 public:
  enum Direction : std::int32_t { x_down = 0, x_up, y_down, y_up, z_down, z_up };

  struct Crossing {
    double time = std::numeric_limits<double>::infinity();  // after the sphere's time stamp
    Direction direction = x_down;
  };

  CellGrid() = default;
  // box: side L; min_side: the largest diameter; z_floor: below any sphere centre;
  // z_ceiling: where the open top layer begins.
  CellGrid(double box, double min_side, double z_floor, double z_ceiling, std::size_t particles);
  // A cube of side `box`, periodic in x, y and z. Throws if fewer than 3 cells fit a side.
  static CellGrid periodic_cube(double box, double min_side, std::size_t particles);

  [[nodiscard]] std::int32_t cell_of(const Vec3& r) const;
  // Whether r, moved by up to `slack` along each axis, can lie in `cell` (the
  // outer layers and columns extend outward, as in cell_of).
  [[nodiscard]] bool holds(std::int32_t cell, const Vec3& r, double slack) const;
  [[nodiscard]] std::array<std::int32_t, 3> coords(std::int32_t cell) const {
    return {cell % nx_, (cell / nx_) % ny_, cell / (nx_ * ny_)};
  }
  [[nodiscard]] std::int32_t index(std::int32_t ix, std::int32_t iy, std::int32_t iz) const {
    return (iz * ny_ + iy) * nx_ + ix;
  }
  [[nodiscard]] std::int32_t neighbour(std::int32_t cell, Direction d) const;
  // Whether leaving `cell` through face d wraps around the periodic cube.
  [[nodiscard]] bool wraps(std::int32_t cell, Direction d) const;
  [[nodiscard]] bool periodic() const { return periodic_; }

  // The face-crossing time of a sphere at r with velocity v (at its own time
  // stamp) in `cell`, under gravity g; in the vibrated box, faces on the box
  // walls, below the lowest layer and above the top layer are not crossings.
  [[nodiscard]] Crossing next_crossing(std::int32_t cell, const Vec3& r, const Vec3& v,
                                       double g = 1.0) const;

  void insert(std::int32_t particle, std::int32_t cell);
  void clear();  // empties every cell, keeping the geometry
  void remove(std::int32_t particle, std::int32_t cell);
  [[nodiscard]] std::int32_t first(std::int32_t cell) const { return head_[cell]; }
  [[nodiscard]] std::int32_t next(std::int32_t particle) const { return next_[particle + 1]; }

  // Replaces `out` with the spheres of the 27 cells around `cell` (including
  // `cell`). Gathering them first lets the caller prefetch their states, so
  // that their cache misses overlap instead of following one another.
  // Returns how many were written to the front of `out`, which grows as needed
  // and is never shrunk (the caller keeps it as scratch). Interior cells (most
  // of them) take a table of the 27 index offsets; cells on the box's faces, the
  // open layers and the periodic cube take the general loop.
  std::size_t gather_neighbours(std::int32_t cell, std::vector<std::int32_t>& out) const {
    std::size_t n = 0, room = out.size();
    std::int32_t* slot = out.data();
    const auto make_room = [&](std::size_t more) {  // for `more` slots past the n written
      if (n + more > room) {
        out.resize(2 * n + more + 64);
        slot = out.data();
        room = out.size();
      }
    };
    const auto put = [&](std::int32_t j) {
      make_room(1);
      slot[n++] = j;
    };
    const auto [cx, cy, cz] = coords(cell);
    if (periodic_ || cx == 0 || cx == nx_ - 1 || cy == 0 || cy == ny_ - 1 || cz == 0 || cz == nz_ - 1) {
      for_each_neighbour(cell, put);
      return n;
    }
    // The first spheres of each cell (unrolled_per_cell) are taken without a
    // branch on the list's end, whose exit was a coin toss at every cell: the
    // end's successor is the end again (next_[0], kept at -1), and each is
    // written, and counted only if it is a sphere.
    const std::int32_t* successor = next_.data() + 1;
    // Room for every unrolled write is made once; a longer list (rare) makes
    // room for its own spheres and, again, for all the unrolled writes after them.
    constexpr std::size_t unrolled = std::tuple_size_v<decltype(offsets_)> * unrolled_per_cell;
    make_room(unrolled);
    for (const std::int32_t offset : offsets_) {
      std::int32_t j = head_[cell + offset];
      for (std::size_t k = 0; k < unrolled_per_cell; ++k) {
        slot[n] = j;
        n += static_cast<std::size_t>(j >= 0);
        j = successor[j];
      }
      for (; j >= 0; j = successor[j]) {
        make_room(1 + unrolled);
        slot[n++] = j;
      }
    }
    return n;
  }

  // Prefetches the heads of the 27 cells around `cell` (a hint: edges not wrapped).
  void prefetch_heads(std::int32_t cell) const {
    for (std::int32_t dz = -1; dz <= 1; ++dz)
      for (std::int32_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t c = static_cast<std::int64_t>(cell) + (static_cast<std::int64_t>(dz) * ny_ + dy) * nx_;
        if (c >= 1 && c + 1 < static_cast<std::int64_t>(head_.size())) __builtin_prefetch(&head_[c - 1]);
      }
  }

  // Calls f(j) for every sphere j in the 27 cells around `cell` (including `cell`).
  template <class F>
  void for_each_neighbour(std::int32_t cell, F&& f) const {
    const auto [cx, cy, cz] = coords(cell);
    if (periodic_) {
      const auto wrap = [](std::int32_t i, std::int32_t n) { return i < 0 ? i + n : (i >= n ? i - n : i); };
      for (std::int32_t dz = -1; dz <= 1; ++dz)
        for (std::int32_t dy = -1; dy <= 1; ++dy)
          for (std::int32_t dx = -1; dx <= 1; ++dx)
            for (std::int32_t j = head_[index(wrap(cx + dx, nx_), wrap(cy + dy, ny_), wrap(cz + dz, nz_))]; j >= 0;
                 j = next(j))
              f(j);
      return;
    }
    const std::int32_t x0 = cx > 0 ? cx - 1 : 0, x1 = cx < nx_ - 1 ? cx + 1 : cx;
    const std::int32_t y0 = cy > 0 ? cy - 1 : 0, y1 = cy < ny_ - 1 ? cy + 1 : cy;
    const std::int32_t z0 = cz > 0 ? cz - 1 : 0, z1 = cz < nz_ - 1 ? cz + 1 : cz;
    for (std::int32_t iz = z0; iz <= z1; ++iz)
      for (std::int32_t iy = y0; iy <= y1; ++iy)
        for (std::int32_t ix = x0; ix <= x1; ++ix)
          for (std::int32_t j = head_[index(ix, iy, iz)]; j >= 0; j = next(j)) f(j);
  }

  [[nodiscard]] std::int32_t nx() const { return nx_; }
  [[nodiscard]] std::int32_t ny() const { return ny_; }
  [[nodiscard]] std::int32_t nz() const { return nz_; }
  [[nodiscard]] double side_x() const { return side_x_; }
  [[nodiscard]] double side_y() const { return side_y_; }
  [[nodiscard]] double side_z() const { return side_z_; }
  [[nodiscard]] double z_floor() const { return z_floor_; }
  // Bottom of layer iz (the lowest layer is open downward: -infinity).
  [[nodiscard]] double layer_bottom(std::int32_t iz) const {
    return iz == 0 && !periodic_ ? -std::numeric_limits<double>::infinity() : z_floor_ + iz * side_z_;
  }
  [[nodiscard]] double layer_top(std::int32_t iz) const {
    return iz == nz_ - 1 && !periodic_ ? std::numeric_limits<double>::infinity() : z_floor_ + (iz + 1) * side_z_;
  }
  [[nodiscard]] bool on_wall_x(std::int32_t cell) const {
    const auto c = coords(cell);
    return !periodic_ && (c[0] == 0 || c[0] == nx_ - 1);
  }
  [[nodiscard]] bool on_wall_y(std::int32_t cell) const {
    const auto c = coords(cell);
    return !periodic_ && (c[1] == 0 || c[1] == ny_ - 1);
  }
  [[nodiscard]] std::size_t cells() const { return head_.size(); }

 private:
  bool periodic_ = false;
  std::int32_t nx_ = 1, ny_ = 1, nz_ = 1;
  double side_x_ = 1.0, side_y_ = 1.0, side_z_ = 1.0, z_floor_ = 0.0;
  // next_[p + 1] follows sphere p in its cell's list; next_[0] = -1 is the end's
  // own successor, so a walk may step past the end without a branch.
  std::vector<std::int32_t> head_, next_, prev_;
  std::int32_t& next_of(std::int32_t p) { return next_[static_cast<std::size_t>(p) + 1]; }
  std::array<std::int32_t, 27> offsets_{};  // index offsets of the 27 cells around an interior cell
  // Spheres per cell the gather takes without a branch. A cell of the layer
  // holds about one sphere; 2 was faster than 1, 3 and 4 (bench/PERFORMANCE.md).
  static constexpr std::size_t unrolled_per_cell = 2;
  void tabulate_offsets();
};

}  // namespace granular
