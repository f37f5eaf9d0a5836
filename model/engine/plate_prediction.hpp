#pragma once
// When does a free sphere first touch the vibrating plate?
//
// The gap h(tau) = z + vz tau - g tau^2/2 - R - A sin(omega (t0 + tau)) is
// transcendental, and a missed first root lets a sphere fall through the plate.
// Its curvature is bounded, |h''| <= M = g (1 + Gamma), so on a step s
//   h(tau + s) >= h(tau) + h'(tau) s - M s^2 / 2,
// and the positive root of that lower bound,
//   s = (h' + sqrt(h'^2 + 2 M h)) / M,
// is a step that cannot jump over a root (conservative advancement). Far from
// the plate it is long; near a crossing with h' < 0 it is a Newton-like step from
// the safe side and converges quadratically; near a grazing minimum it shrinks
// but stays finite, so grazing contacts are found, never skipped. A contact is
// accepted when the gap is within `contact_tolerance` and not opening.
//
// A sphere a hair inside the plate (h < 0: round-off after a contact) and
// leaving is not re-collided at once, and its next contact is measured from the
// plate's surface, never from the depth of the previous contact. From inside,
// the same lower bound either clears the surface, and then h cannot come back
// to zero before the bound's second root, which the same formula gives; or it
// does not, and the step goes to the bound's apex, before which h is still
// rising. So a hop that leaves the plate lands on its surface, and one lower
// than its depth touches where it turns back, never deeper than it started.
// Why the surface: the computed gap carries a round-off (the phase omega t
// carries ulp(t), ~1e-12 D by t ~ 5000) as large as the tolerance, the first
// sample under a threshold is biased low, and a reference taken from it
// ratcheted a chattering sphere deeper at every hop.
//
// Returns the time of contact, or, when no contact happens before `horizon`, a
// time with contact = false: +infinity, or the point where the step budget ran
// out (the caller re-predicts there, so a pathological trajectory costs events,
// never a hang or a miss).
#include <limits>

#include "model/engine/drive.hpp"

namespace granular {

struct PlatePrediction {
  double time = std::numeric_limits<double>::infinity();  // tau after t0
  bool contact = false;
};

inline constexpr double plate_contact_tolerance = 1e-12;  // D
inline constexpr int plate_step_budget = 4096;

// plate_top: an upper bound on the plate's height over [t0, t0 + horizon] known
// to the caller (plate_reach.hpp), for the cheap rejection; at most A is used.
[[nodiscard]] PlatePrediction predict_plate(double t0, double z, double vz, double radius,
                                            const PlateDrive& drive, double horizon,
                                            double plate_top = std::numeric_limits<double>::infinity());

// The gap h and its rate h' at t0 + tau (exposed for tests).
struct PlateGap {
  double gap;
  double rate;
};
[[nodiscard]] PlateGap plate_gap(double t0, double z, double vz, double radius, const PlateDrive& drive,
                                 double tau);

}  // namespace granular
