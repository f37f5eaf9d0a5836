#include "model/engine/initial_condition.hpp"

#include <cmath>

#include "model/engine/random.hpp"

namespace granular {

void set_mass(Particle& p, double d, MassLaw law) {
  const double m = law == MassLaw::equal ? 1.0 : d * d * d;
  p.radius = 0.5 * d;
  p.inv_mass = 1.0 / m;
  p.inv_inertia = 10.0 / (m * d * d);
}

Particles make_initial_layer(const Scene& scene) {
  scene.validate();
  if (scene.container != Container::vibrated_box)
    throw SceneError("scene key 'container.kind': the initial layer is for a vibrated_box; a periodic_gas is set up "
                     "by its caller");
  Random random(scene.seed);
  const double d_max = scene.largest_diameter();
  const double a = scene.lattice_spacing();
  const std::int64_t columns = scene.lattice_columns();
  if (columns < 1)
    throw SceneError("scene key 'layer.box' is too small for one lattice column of the initial layer");
  if (scene.lid_height && scene.lattice_top() > *scene.lid_height)
    throw SceneError("scene key 'container.lid_height' is below the top of the initial lattice (" +
                     std::to_string(scene.lattice_top()) + " D)");
  const double w = scene.box / static_cast<double>(columns);
  const double jitter_xy = 0.5 * (w - d_max);
  const double jitter_z = 0.5 * (a - d_max);
  const double plate_top = scene.drive().amplitude;

  Particles particles(static_cast<std::size_t>(scene.particles));
  for (Particle& p : particles)
    set_mass(p, random.uniform(1.0 - scene.diameter_spread, 1.0 + scene.diameter_spread), scene.mass_law);

  double mean_vz = 0.0, total_mass = 0.0;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const auto per_layer = columns * columns;
    const auto layer = static_cast<std::int64_t>(k) / per_layer;
    const auto ix = (static_cast<std::int64_t>(k) % per_layer) % columns;
    const auto iy = (static_cast<std::int64_t>(k) % per_layer) / columns;
    Particle& p = particles[k];
    // One draw per statement, z first: the order of a call's arguments is
    // unspecified (gcc and clang differ), and z, y, x is the order in which the
    // recorded runs, built with gcc, drew them.
    const double dz = random.uniform(-jitter_z, jitter_z);
    const double dy = random.uniform(-jitter_xy, jitter_xy);
    const double dx = random.uniform(-jitter_xy, jitter_xy);
    p.position = Vec3((ix + 0.5) * w + dx, (iy + 0.5) * w + dy, plate_top + (layer + 0.5) * a + dz);
    p.velocity = Vec3(0.0, 0.0, random.uniform(-scene.initial_speed, scene.initial_speed));
    const double m = 1.0 / p.inv_mass;
    mean_vz += m * p.velocity.z();
    total_mass += m;
  }
  mean_vz /= total_mass;
  for (Particle& p : particles) p.velocity.z() -= mean_vz;
  return particles;
}

}  // namespace granular
