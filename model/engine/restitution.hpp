#pragma once
// Normal coefficient of restitution as a function of the impact speed
// (Bizon et al., PRL 80, 57 (1998)):
//
//   e(v_n) = 1 - B v_n^alpha   for v_n <  v0,
//   e(v_n) = epsilon           for v_n >= v0,     B = (1 - epsilon) v0^(-alpha).
//
// e rises to 1 as v_n -> 0, which keeps slow collisions nearly elastic and so
// avoids inelastic collapse; e is continuous at v0. v_n >= 0 is the relative
// normal speed of approach, in sqrt(gD).
#include <cmath>

namespace granular {

struct RestitutionLaw {
  double epsilon = 0.7;  // restitution above the crossover speed
  double alpha = 0.75;   // exponent of the low-speed branch
  double v0 = 1.0;       // crossover speed, sqrt(gD)

  [[nodiscard]] double operator()(double normal_speed) const {
    if (normal_speed >= v0) return epsilon;
    return 1.0 - (1.0 - epsilon) * std::pow(normal_speed / v0, alpha);
  }
};

}  // namespace granular
