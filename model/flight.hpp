#pragma once
// Free flight under gravity between events: a parabola in z, straight lines in
// x and y, constant spin (no torque acts between contacts).
//   r(t0 + dt) = r + v dt - (g dt^2 / 2) z_hat,   v(t0 + dt) = v - g dt z_hat.
#include "model/units.hpp"
#include "model/vec3.hpp"

namespace granular {

[[nodiscard]] inline Vec3 flight_position(const Vec3& r, const Vec3& v, double dt) {
  return Vec3(r.x() + v.x() * dt, r.y() + v.y() * dt, r.z() + (v.z() - 0.5 * gravity * dt) * dt);
}

[[nodiscard]] inline Vec3 flight_velocity(const Vec3& v, double dt) {
  return Vec3(v.x(), v.y(), v.z() - gravity * dt);
}

}  // namespace granular
