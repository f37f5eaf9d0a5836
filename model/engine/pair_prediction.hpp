#pragma once
// When do two free spheres touch? Gravity acts on both alike, so their relative
// motion is a straight line: with dr = r1 - r2, dv = v1 - v2 at a common time,
//   |dr + dv tau|^2 = sigma^2,   sigma = R1 + R2,
// and the earliest root on approach (b = dr.dv < 0) is
//   tau = c / (-b + sqrt(b^2 - |dv|^2 c)),   c = |dr|^2 - sigma^2,
// the form without cancellation. Round-off can leave a pair a hair inside each
// other (c < 0): such a pair collides at once if approaching and is left alone
// if separating (Bannerman, Strobl, Formella & Poschel, Comput. Part. Mech. 1,
// 191 (2014)), so an overlap never deepens and never triggers a second contact.
// Returns +infinity when the pair never touches.
#include <cmath>
#include <limits>

#include "model/engine/vec3.hpp"

namespace granular {

// The same from b = dr.dv and c = |dr|^2 - sigma^2, for a caller that has them.
[[nodiscard]] inline double predict_pair(double b, double c, const Vec3& dv) {
  constexpr double never = std::numeric_limits<double>::infinity();
  if (b >= 0.0) return never;
  if (c <= 0.0) return 0.0;
  const double disc = b * b - dv.squaredNorm() * c;
  if (disc < 0.0) return never;
  return c / (-b + std::sqrt(disc));
}

[[nodiscard]] inline double predict_pair(const Vec3& dr, const Vec3& dv, double sigma) {
  return predict_pair(dr.dot(dv), dr.squaredNorm() - sigma * sigma, dv);
}

}  // namespace granular
