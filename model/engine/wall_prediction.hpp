#pragma once
// When does a sphere touch a flat, stationary wall?
//   side walls x = x_w (or y): straight-line motion, tau = gap / approach speed;
//   the lid z = z_w (optional): a parabola, the earlier root of
//     z + vz tau - g tau^2 / 2 = z_w - R.
// As for pairs, a sphere a hair past the wall collides at once if approaching and
// is left alone if leaving. Returns +infinity when it never touches.
#include <cmath>
#include <limits>

#include "model/engine/flight.hpp"

namespace granular {

// `gap` is the surface distance to the wall (negative if past it), `approach`
// the speed toward it (positive if approaching).
[[nodiscard]] inline double predict_side_wall(double gap, double approach) {
  if (approach <= 0.0) return std::numeric_limits<double>::infinity();
  return gap <= 0.0 ? 0.0 : gap / approach;
}

// The lid at height lid_z above a sphere of radius R centred at z, rising at vz.
[[nodiscard]] inline double predict_lid(double lid_z, double z, double vz, double radius, double g = gravity) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double gap = lid_z - z - radius;
  if (vz <= 0.0) return never;
  if (gap <= 0.0) return 0.0;
  return rise_time(gap, vz, g);
}

}  // namespace granular
