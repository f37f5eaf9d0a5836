#pragma once
// Every parameter of a scene, in one validated struct (units: units.hpp).
// Defaults are the paper's model (Bizon et al. 1998; docs/model.md) at
// Figure 1 scene (b). `validate()` checks every value against its allowed range
// and throws SceneError naming the key and the range; nothing else reads a
// parameter that has not passed through it.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "model/engine/contact.hpp"
#include "model/engine/drive.hpp"

namespace granular {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class MassLaw { equal, volume };  // every sphere mass 1 (the authors' code), or m = d^3

// The vibrated box of the paper (side walls, plate, gravity g = 1, optional lid),
// or a periodic cube without gravity, plate or walls: the hard-sphere gas of the
// validation tests.
enum class Container { vibrated_box, periodic_gas };

inline constexpr double packing_fraction = 0.58;  // phi, measured in the experiments

// The layer's depth at rest, H = P (pi/6) D^3 / (L^2 phi), in D (so N = H / D):
// P spheres of unit diameter in a square box of side L.
[[nodiscard]] inline double layer_depth(std::int64_t particles, double box) {
  return static_cast<double>(particles) * (pi / 6.0) / (box * box * packing_fraction);
}

struct Scene {
  // [layer]
  std::int64_t particles = 60000;  // P
  double box = 100.0;              // L, side of the square container, D
  double diameter_spread = 0.01;   // diameters uniform in [1 - spread, 1 + spread]
  MassLaw mass_law = MassLaw::equal;

  // [drive]
  double gamma = 3.0;    // Gamma = A omega^2 / g
  double f_star = 0.44;  // f* = f sqrt(H / g)

  // [material]
  ContactLaw contact{};  // epsilon, alpha, v0, mu, beta0, and the rebound floor

  // [regularisation]  (docs/model.md: named model changes)
  // contact.min_rebound_speed: rebound floor (sqrt(gD)), default below.
  double tc_duration = 0.0;  // TC model (Luding & McNamara 1998): contacts within this time of
                             // a sphere's previous contact are elastic; 0 = off

  // [container]
  Container container = Container::vibrated_box;
  std::optional<double> lid_height;  // hard lid at this height above z = 0; none by default
  // The neighbour grid's smallest cell side (D); 0: the largest diameter, the
  // engine's own choice (the fewest candidates per search). Not a scene-file
  // key but a measurement's knob (engine_bench --gas --cell-side): larger cells
  // trade cell crossings for candidates, which prices a candidate.
  double min_cell_side = 0.0;

  // [initial]
  std::uint64_t seed = 1;
  double initial_speed = 0.1;  // random vertical velocities uniform in [-s, s], zero mean
  double initial_gap = 0.1;    // lattice spacing is (1 + spread) * (1 + gap)

  // [run]
  std::int64_t cycles = 10;
  std::int64_t samples_per_cycle = 32;
  std::int64_t checkpoint_every = 50;  // cycles; 0 = only at the end
  double checkpoint_minutes = 0.0;     // wall minutes: a checkpoint also at the first sample this long
                                       // after the last one; 0 = off

  Scene() { contact.min_rebound_speed = 1e-4; }

  // g: 1 in the vibrated box (the unit), 0 in the periodic gas.
  [[nodiscard]] double gravity_acceleration() const { return container == Container::vibrated_box ? gravity : 0.0; }

  // H = P (pi/6) D^3 / (L^2 phi) and N = H / D.
  [[nodiscard]] double depth() const { return layer_depth(particles, box); }
  // f = f* sqrt(g / H).
  [[nodiscard]] double frequency() const { return f_star * std::sqrt(gravity / depth()); }
  [[nodiscard]] PlateDrive drive() const { return PlateDrive::from_gamma_frequency(gamma, frequency()); }
  [[nodiscard]] double period() const { return 1.0 / frequency(); }
  // The time of sample s, s T / samples_per_cycle (the runner samples there).
  [[nodiscard]] double sample_time(std::int64_t s) const {
    return static_cast<double>(s) * period() / static_cast<double>(samples_per_cycle);
  }

  // The largest diameter, and the spacing and columns of the initial lattice.
  [[nodiscard]] double largest_diameter() const { return 1.0 + diameter_spread; }
  [[nodiscard]] double lattice_spacing() const { return largest_diameter() * (1.0 + initial_gap); }
  [[nodiscard]] std::int64_t lattice_columns() const;
  // The initial lattice's layers (ceil(P / columns^2)) and the height of its top, A + layers spacing.
  [[nodiscard]] std::int64_t lattice_layers() const;
  [[nodiscard]] double lattice_top() const;

  // The neighbour grid's vertical extent (D), a function of the scene alone so
  // that it never changes during a run: from below the plate's lowest point to
  // above both the initial lattice and the top of a layer thrown by the plate
  // (anything higher lives in the grid's open top layer).
  [[nodiscard]] double grid_floor() const { return -drive().amplitude - largest_diameter(); }
  [[nodiscard]] double grid_ceiling() const;
  static constexpr double max_grid_cells = 1e8;
  // The cells of that grid: floor(L / d_max)^2 columns, (ceiling - floor) / d_max layers.
  [[nodiscard]] double grid_cells() const;

  // P for a depth N at this box: the inverse of depth(), rounded.
  [[nodiscard]] static std::int64_t particles_for_depth(double depth, double box);

  void validate() const;
};

}  // namespace granular
