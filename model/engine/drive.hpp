#pragma once
// The vibrating plate: z_p(t) = A sin(omega t), at mid-stroke moving up at t = 0.
// f* = f sqrt(H/g) and Gamma = A omega^2 / g (docs/model.md).
//
// The same plate seen from a clock that starts at t0 (Simulation's clock,
// simulation.hpp) is at_origin(t0): z_p(s) = A sin(omega s + phase) in its time
// s = t - t0, with the phase omega t0 reduced to a few ulps of pi, so that the
// plate's round-off is that of s, not of t.
#include <cmath>

#include "model/engine/units.hpp"

namespace granular {

struct PlateDrive {
  double amplitude = 0.0;  // A, in D
  double omega = 0.0;      // 2 pi f, in sqrt(g/D)
  double phase = 0.0;      // of the plate at t = 0, in radians; 0 on the scene's own clock

  [[nodiscard]] double height(double t) const { return amplitude * std::sin(omega * t + phase); }
  [[nodiscard]] double velocity(double t) const { return amplitude * omega * std::cos(omega * t + phase); }
  [[nodiscard]] double acceleration(double t) const {
    return -amplitude * omega * omega * std::sin(omega * t + phase);
  }
  [[nodiscard]] double period() const { return omega > 0.0 ? 2.0 * pi / omega : 0.0; }
  // Gamma = A omega^2 / g: the bound |h''| <= g (1 + Gamma) of the plate gap.
  [[nodiscard]] double gamma() const { return amplitude * omega * omega / gravity; }

  // This plate on a clock that starts at t0 (a drive of phase 0 only).
  [[nodiscard]] PlateDrive at_origin(double t0) const { return {amplitude, omega, reduced_phase(omega, t0)}; }

  // omega t reduced to about [-pi, pi]: the product split exactly into p + e
  // (fma), p reduced by 2 pi held in two parts, so that the result is good to
  // a few ulps of pi for any t, where omega t itself carries ulp(omega t).
  static double reduced_phase(double omega, double t) {
    constexpr double two_pi_high = 6.283185307179586;      // the double nearest 2 pi
    constexpr double two_pi_low = 2.4492935982947064e-16;  // 2 pi - two_pi_high
    const double p = omega * t;
    const double e = std::fma(omega, t, -p);
    const double r = std::remainder(p, two_pi_high);  // p - n two_pi_high, exactly
    const double n = std::nearbyint((p - r) / two_pi_high);
    return r - n * two_pi_low + e;
  }

  static PlateDrive from_gamma_frequency(double gamma, double frequency) {
    const double w = 2.0 * pi * frequency;
    return {w > 0.0 ? gamma * gravity / (w * w) : 0.0, w, 0.0};
  }
};

}  // namespace granular
