#pragma once
// The vibrating plate: z_p(t) = A sin(omega t), at mid-stroke moving up at t = 0.
// f* = f sqrt(H/g) and Gamma = A omega^2 / g (DESIGN.md section 3).
#include <cmath>

#include "model/engine/units.hpp"

namespace granular {

struct PlateDrive {
  double amplitude = 0.0;  // A, in D
  double omega = 0.0;      // 2 pi f, in sqrt(g/D)

  [[nodiscard]] double height(double t) const { return amplitude * std::sin(omega * t); }
  [[nodiscard]] double velocity(double t) const { return amplitude * omega * std::cos(omega * t); }
  [[nodiscard]] double acceleration(double t) const { return -amplitude * omega * omega * std::sin(omega * t); }
  [[nodiscard]] double period() const { return omega > 0.0 ? 2.0 * pi / omega : 0.0; }
  // Gamma = A omega^2 / g: the bound |h''| <= g (1 + Gamma) of the plate gap.
  [[nodiscard]] double gamma() const { return amplitude * omega * omega / gravity; }

  static PlateDrive from_gamma_frequency(double gamma, double frequency) {
    const double w = 2.0 * pi * frequency;
    return {w > 0.0 ? gamma * gravity / (w * w) : 0.0, w};
  }
};

}  // namespace granular
