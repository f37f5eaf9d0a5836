#pragma once
// Free flight between events: a parabola in z, straight lines in x and y,
// constant spin (no torque acts between contacts).
//   r(t0 + dt) = r + v dt - (g dt^2 / 2) z_hat,   v(t0 + dt) = v - g dt z_hat.
// g is 1 in the vibrated box (it is the unit of acceleration) and 0 in the
// periodic gas of the validation tests.
#include <cmath>
#include <limits>

#include "model/engine/units.hpp"
#include "model/engine/vec3.hpp"

namespace granular {

[[nodiscard]] inline Vec3 flight_position(const Vec3& r, const Vec3& v, double dt, double g = gravity) {
  return Vec3(r.x() + v.x() * dt, r.y() + v.y() * dt, r.z() + (v.z() - 0.5 * g * dt) * dt);
}

[[nodiscard]] inline Vec3 flight_velocity(const Vec3& v, double dt, double g = gravity) {
  return Vec3(v.x(), v.y(), v.z() - g * dt);
}

// Time for a sphere rising at vz > 0 under gravity g to climb `rise` >= 0: the
// earlier root of vz t - g t^2/2 = rise, in the form without cancellation;
// +infinity if its apex stays below.
[[nodiscard]] inline double rise_time(double rise, double vz, double g) {
  const double disc = vz * vz - 2.0 * g * rise;
  return disc < 0.0 ? std::numeric_limits<double>::infinity() : 2.0 * rise / (vz + std::sqrt(disc));
}

}  // namespace granular
