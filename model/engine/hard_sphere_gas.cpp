#include "model/engine/hard_sphere_gas.hpp"

#include <cmath>
#include <stdexcept>

#include "model/engine/initial_condition.hpp"
#include "model/engine/random.hpp"
#include "model/engine/units.hpp"

namespace granular {

HardSphereGas make_hard_sphere_gas(int per_side, double phi, double temperature, std::uint64_t seed) {
  if (per_side < 1 || !(phi > 0.0 && phi < pi / 6.0) || !(temperature > 0.0))
    throw std::invalid_argument("hard-sphere gas: per_side >= 1, 0 < phi < pi/6 and T > 0 expected");
  HardSphereGas gas;
  Scene& s = gas.scene;
  s.container = Container::periodic_gas;
  s.particles = static_cast<std::int64_t>(per_side) * per_side * per_side;
  s.diameter_spread = 0.0;
  s.box = per_side * std::cbrt(pi / (6.0 * phi));
  s.contact.restitution.epsilon = 1.0;
  s.contact.mu = 0.0;
  s.contact.min_rebound_speed = 0.0;
  s.gamma = 0.0;
  const double a = s.box / per_side;
  Random random(seed);
  const auto normal = [&random] {  // Box-Muller, by hand for reproducible bits
    const double u = 1.0 - random.uniform(), v = random.uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * pi * v);
  };
  Vec3 momentum = Vec3::Zero();
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j)
      for (int k = 0; k < per_side; ++k) {
        Particle p;
        set_mass(p, 1.0, MassLaw::equal);
        p.position = Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a);
        p.velocity = Vec3(normal(), normal(), normal());
        gas.particles.push_back(p);
        momentum += p.velocity;
      }
  momentum /= static_cast<double>(gas.particles.size());
  double v2 = 0.0;
  for (Particle& p : gas.particles) {
    p.velocity -= momentum;
    v2 += p.velocity.squaredNorm();
  }
  const double scale = std::sqrt(3.0 * temperature * static_cast<double>(gas.particles.size()) / v2);
  for (Particle& p : gas.particles) p.velocity *= scale;
  return gas;
}

}  // namespace granular
