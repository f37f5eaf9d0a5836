#include "support.hpp"

#include <algorithm>

#include "model/initial_condition.hpp"

namespace granular::testing {

Scene small_scene(std::int64_t particles, double box, double gamma, double f_star) {
  Scene s;
  s.particles = particles;
  s.box = box;
  s.gamma = gamma;
  s.f_star = f_star;
  return s;
}

Particle sphere(const Vec3& r, const Vec3& v, double diameter) {
  Particle p;
  set_mass(p, diameter, MassLaw::equal);
  p.position = r;
  p.velocity = v;
  return p;
}

double kinetic_energy(const Particles& particles, const std::vector<Vec3>& velocities) {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e += 0.5 * velocities[i].squaredNorm() / particles[i].inv_mass +
         0.5 * particles[i].spin.squaredNorm() / particles[i].inv_inertia;
  return e;
}

double brute_force_deepest_overlap(const Simulation& sim, double t) {
  const auto r = sim.positions_at(t);
  const auto& ps = sim.particles();
  double deepest = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j)
      deepest = std::max(deepest, ps[i].radius + ps[j].radius - (r[i] - r[j]).norm());
  return deepest;
}

}  // namespace granular::testing
