#pragma once
// Free flight between events: a parabola in z, straight lines in x and y,
// constant spin (no torque acts between contacts).
//   r(t0 + dt) = r + v dt - (g dt^2 / 2) z_hat,   v(t0 + dt) = v - g dt z_hat.
// g is 1 in the vibrated box (it is the unit of acceleration) and 0 in the
// periodic gas of the validation tests.
#include "model/units.hpp"
#include "model/vec3.hpp"

namespace granular {

[[nodiscard]] inline Vec3 flight_position(const Vec3& r, const Vec3& v, double dt, double g = gravity) {
  return Vec3(r.x() + v.x() * dt, r.y() + v.y() * dt, r.z() + (v.z() - 0.5 * g * dt) * dt);
}

[[nodiscard]] inline Vec3 flight_velocity(const Vec3& v, double dt, double g = gravity) {
  return Vec3(v.x(), v.y(), v.z() - g * dt);
}

}  // namespace granular
