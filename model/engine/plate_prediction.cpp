#include "model/engine/plate_prediction.hpp"

#include <algorithm>
#include <cmath>

namespace granular {

PlateGap plate_gap(double t0, double z, double vz, double radius, const PlateDrive& drive, double tau) {
  const double t = t0 + tau;
  return {z + (vz - 0.5 * gravity * tau) * tau - radius - drive.height(t),
          vz - gravity * tau - drive.velocity(t)};
}

PlatePrediction predict_plate(double t0, double z, double vz, double radius, const PlateDrive& drive,
                              double horizon, double plate_top) {
  constexpr double never = std::numeric_limits<double>::infinity();
  // Cheap rejection: the centre's lowest point on [0, horizon] is at an end of
  // the (concave) parabola; if even that clears the plate's top, no contact.
  if (std::isfinite(horizon)) {
    const double z_end = z + (vz - 0.5 * gravity * horizon) * horizon;
    const double top = std::min(plate_top, drive.amplitude);
    if (std::min(z, z_end) - radius > top + plate_contact_tolerance) return {never, false};
  }

  const double curvature_bound = gravity * (1.0 + drive.gamma());
  const PlateGap start = plate_gap(t0, z, vz, radius, drive, 0.0);
  if (start.gap <= plate_contact_tolerance && start.rate < 0.0) return {0.0, true};

  double tau = 0.0;
  for (int step = 0; step < plate_step_budget; ++step) {
    const PlateGap now = step == 0 ? start : plate_gap(t0, z, vz, radius, drive, tau);
    if (step > 0 && now.gap <= plate_contact_tolerance && now.rate <= 0.0) return {tau, true};
    // Outside, or inside with a lower bound that clears the surface: to its
    // (second) root. Inside with one that does not: to its apex.
    const double disc = now.rate * now.rate + 2.0 * curvature_bound * now.gap;
    const double advance = disc >= 0.0 ? (now.rate + std::sqrt(disc)) / curvature_bound : now.rate / curvature_bound;
    if (advance <= 0.0) return {tau, true};  // touching and not opening
    tau += advance;
    if (tau > horizon) return {never, false};
  }
  return {tau, false};
}

}  // namespace granular
