#pragma once
// How high can the plate get over a short time interval? An upper bound
// without a sine, for rejecting plate searches cheaply.
//
// About a reference time t_k, Taylor's theorem with |z_p''| <= A omega^2 gives
//   z_p(t) <= z_p(t_k) + v_p(t_k) s + A omega^2 s^2 / 2,   s = t - t_k,
// and this convex bound's largest value over an interval is at one of its ends.
// The references are t_k = k T / references_per_period, the latest one at or
// before the interval's start, whose sine and cosine are cached: a plate search
// asks at most one new pair per reference, instead of one per search. The
// bound is a function of k alone, never of which times filled the cache, so a
// run restarted from a checkpoint rejects exactly what the straight run did.
// It bounds the plate as the engine computes it: the phase omega t carries
// ulp(omega t), so a margin of A times a few of those is added (a few 1e-11 D
// at t ~ 2e4, against the bound's own slack of A omega^2 (T/64)^2 / 2, ~1e-3 D).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "model/engine/drive.hpp"

namespace granular {

class PlateReach {
 public:
  static constexpr double references_per_period = 64.0;

  explicit PlateReach(const PlateDrive& drive)
      : drive_(drive),
        spacing_(drive.period() / references_per_period),
        curvature_(drive.amplitude * drive.omega * drive.omega) {}

  // An upper bound on z_p over [t, t + horizon] (horizon >= 0), never above A.
  [[nodiscard]] double highest(double t, double horizon) {
    if (!(spacing_ > 0.0) || !std::isfinite(horizon)) return drive_.amplitude;
    const auto k = static_cast<std::int64_t>(std::floor(t / spacing_));
    if (k != reference_) {
      reference_ = k;
      reference_time_ = static_cast<double>(k) * spacing_;
      height_ = drive_.height(reference_time_);
      velocity_ = drive_.velocity(reference_time_);
    }
    const auto bound = [&](double s) { return height_ + (velocity_ + 0.5 * curvature_ * s) * s; };
    const double s0 = t - reference_time_;
    const double round_off = 8.0 * std::numeric_limits<double>::epsilon() * drive_.amplitude *
                             (1.0 + drive_.omega * (std::abs(t) + horizon));
    return std::min(drive_.amplitude, std::max(bound(s0), bound(s0 + horizon)) + round_off);
  }

 private:
  PlateDrive drive_;
  double spacing_, curvature_;
  std::int64_t reference_ = std::numeric_limits<std::int64_t>::min();
  double reference_time_ = 0.0, height_ = 0.0, velocity_ = 0.0;
};

}  // namespace granular
