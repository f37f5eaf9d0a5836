#include "model/engine/scene.hpp"

#include <cmath>
#include <sstream>

namespace granular {

namespace {

void require(bool ok, const char* key, const std::string& range, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg.precision(17);
  msg << "scene key '" << key << "' = " << value << " is out of range: allowed " << range;
  throw SceneError(msg.str());
}

void require_in(double value, const char* key, double lo, double hi, bool lo_open = false) {
  std::ostringstream range;
  range << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  require(std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi, key, range.str(), value);
}

}  // namespace

std::int64_t Scene::lattice_columns() const {
  return static_cast<std::int64_t>(std::floor(box / lattice_spacing()));
}

std::int64_t Scene::lattice_layers() const {
  const auto per_layer = std::max<std::int64_t>(1, lattice_columns() * lattice_columns());
  return (particles + per_layer - 1) / per_layer;
}

double Scene::lattice_top() const {
  return drive().amplitude + static_cast<double>(lattice_layers()) * lattice_spacing();
}

double Scene::grid_ceiling() const {
  return std::max(lattice_top() + 2.0, drive().amplitude + 3.0 * depth() + 10.0);
}

double Scene::grid_cells() const {
  const double columns = std::floor(box / largest_diameter());
  return columns * columns * std::ceil((grid_ceiling() - grid_floor()) / largest_diameter());
}

std::int64_t Scene::particles_for_depth(double depth, double box) {
  return std::llround(depth * box * box * packing_fraction / (pi / 6.0));
}

void Scene::validate() const {
  require_in(box, "layer.box", 2.0, 1e4);
  require_in(static_cast<double>(particles), "layer.particles", 1, 1e7);
  require_in(diameter_spread, "layer.diameter_spread", 0.0, 0.2);
  require_in(gamma, "drive.gamma", 0.0, 50.0);
  require_in(f_star, "drive.f_star", 0.0, 10.0, true);
  require_in(contact.restitution.epsilon, "material.epsilon", 0.0, 1.0, true);
  require_in(contact.restitution.alpha, "material.alpha", 0.0, 5.0, true);
  require_in(contact.restitution.v0, "material.v0", 0.0, 100.0, true);
  require_in(contact.mu, "material.mu", 0.0, 10.0);
  require_in(contact.beta0, "material.beta0", -1.0, 1.0);
  require_in(contact.min_rebound_speed, "regularisation.min_rebound_speed", 0.0, 0.1);
  require_in(tc_duration, "regularisation.tc_duration", 0.0, 1.0);
  if (min_cell_side != 0.0) require_in(min_cell_side, "min_cell_side", largest_diameter(), box / 3.0);
  if (lid_height) require_in(*lid_height, "container.lid_height", 2.0, 1e6);
  if (container == Container::vibrated_box) {
    std::ostringstream what;
    if (lid_height && *lid_height < drive().amplitude + 2.0 * largest_diameter()) {
      what << "scene key 'container.lid_height' = " << *lid_height << " is below the plate's reach: allowed above "
           << drive().amplitude + 2.0 * largest_diameter() << " (A + 2 d_max) for these drive.gamma and drive.f_star";
      throw SceneError(what.str());
    }
    const double cells = grid_cells();
    if (!(cells <= max_grid_cells)) {
      what << "the neighbour grid of this scene would need " << cells << " cells (allowed at most " << max_grid_cells
           << "): the plate amplitude A = " << drive().amplitude
           << " D is too large (raise drive.f_star or lower drive.gamma) or layer.box too large";
      throw SceneError(what.str());
    }
  }
  if (container == Container::periodic_gas && lid_height)
    throw SceneError("scene key 'container.lid_height' is not allowed in a periodic_gas container");
  require_in(initial_speed, "initial.speed", 0.0, 10.0);
  require_in(initial_gap, "initial.gap", 0.0, 10.0);
  require_in(static_cast<double>(cycles), "run.cycles", 1, 1e7);
  require_in(static_cast<double>(samples_per_cycle), "run.samples_per_cycle", 1, 1024);
  require_in(static_cast<double>(checkpoint_every), "run.checkpoint_every", 0, 1e7);
  require_in(checkpoint_minutes, "run.checkpoint_minutes", 0.0, 10080.0);
}

}  // namespace granular
