// Reference solution (test oracle) for a single ball bouncing on a sinusoidally
// vibrated plate. Independent of the simulation engine: it uses nothing from it.
//
// Model
//   Plate height     z_p(t) = A sin(omega t),  plate velocity v_p(t) = A omega cos(omega t).
//   Ball             point mass; z is the height of its bottom, so contact means z = z_p.
//   Flight           z(t) = z_s + v_s (t - t_s) - g (t - t_s)^2 / 2  (gravity g > 0).
//   Impact law       v' - v_p = -e (v - v_p)  (constant restitution e, no friction, no spin).
//   This is the classic "bouncing ball" map, e.g. A. Mehta and J. M. Luck,
//   Phys. Rev. Lett. 65, 393 (1990); here every flight is solved exactly, not with
//   the high-bounce approximation.
//
// Method (one flight starting at t_s with gap h_s = z_s - z_p(t_s) >= 0)
//   The gap h(tau) = z(t_s + tau) - z_p(t_s + tau) is written relative to the start,
//       h(tau) = h_s + u tau - g tau^2/2 - A [ sin a (cos b - 1) + cos a (sin b - b) ],
//   with a = omega t_s, b = omega tau and u = v_s - v_p(t_s) the relative velocity.
//   The bracket uses small-angle forms (cos b - 1 = -2 sin^2(b/2), a series for
//   sin b - b) so that h(0) = h_s exactly and small tau loses no digits.
//   1. Rigorous exclusion march. h'' = -g + A omega^2 sin(omega t) >= -M with
//      M = g + |A| omega^2, so for s >= 0
//          h(tau + s) >= h(tau) + h'(tau) s - M s^2 / 2.
//      The right-hand side stays positive for s < s*, its positive root, so
//      [tau, tau + s*) holds no root at all, however close two roots may lie. The
//      march tau <- tau + s* can never step over a root; it converges to the first
//      one (quadratically at a crossing, geometrically at a tangency).
//   2. Bracketing. At each march point the probe tau + 2 s* is tested; h < 0 there
//      brackets an odd number of roots in (tau + s*, tau + 2 s*], and [tau, tau + s*)
//      is root-free. The bracket is used only if it provably holds exactly one root:
//      h concave everywhere (g >= |A| omega^2), or h'(lo) + (|A| omega^2 - g)(hi - lo) < 0
//      (h decreasing throughout). Otherwise the march continues; its steps shrink
//      towards the first root until that test passes. A flight that only grazes (local
//      minimum of h above 0) never produces a negative probe, so it is never reported.
//   3. Refinement: gsl_root_fsolver_brent on the bracket until
//      |hi - lo| <= 1e-14 min(|lo|, |hi|) (tau measured from the flight start),
//      then up to two Newton steps with the analytic h', each accepted only if it
//      stays inside the bracket and lowers |h|.
//   Flight duration is bounded: h(tau) <= h_s + u tau - g tau^2/2 + 2|A|, so the march
//   is guaranteed to terminate; a march step falling below the resolution of the
//   time variable is treated as contact at that time (tangential touch).
//
// Rest detection: a ball settling onto the plate makes infinitely many ever
// smaller bounces (Zeno). The computation stops, after recording the impact, as soon
// as the relative impact speed |v - v_p| drops below rest_speed_threshold, or when
// the ball cannot leave the plate after an impact (e = 0, or the flight time is not
// representable in double precision); the result then has stop_reason came_to_rest.
#pragma once

#include <cstddef>
#include <vector>

namespace granular::reference {

struct BouncingBallParameters {
    double plate_amplitude = 0.0;          // A
    double plate_angular_frequency = 0.0;  // omega
    double gravity = 1.0;                  // g, must be > 0
    double restitution = 1.0;              // e, in [0, 1]
    double rest_speed_threshold = 1e-9;    // stop when |v - v_p| at impact < this (>= 0)
};

// Ball state at the start time: height of the ball's bottom and its velocity.
struct BallState {
    double time = 0.0;      // t0
    double height = 0.0;    // z0 (absolute height; must satisfy z0 >= z_p(t0))
    double velocity = 0.0;  // v0
};

struct BallImpact {
    double time = 0.0;                  // t_i
    double height = 0.0;                // z_p(t_i) = ball height at impact
    double ball_velocity_before = 0.0;  // v just before
    double ball_velocity_after = 0.0;   // v' = v_p - e (v - v_p)
    double plate_velocity = 0.0;        // v_p(t_i)
};

enum class BouncingStopReason {
    reached_requested_count,  // impacts.size() == requested count
    came_to_rest,             // last impact below rest_speed_threshold, or no take-off
};

struct BouncingBallResult {
    std::vector<BallImpact> impacts;
    BouncingStopReason stop_reason = BouncingStopReason::reached_requested_count;
};

// z_p(t) = A sin(omega t).
double plate_height(const BouncingBallParameters& parameters, double time);

// v_p(t) = A omega cos(omega t).
double plate_velocity(const BouncingBallParameters& parameters, double time);

// The first `impact_count` impacts after `initial.time`, in time order, computed with the
// method described above. If the initial state is in contact (gap 0 within 1e-15) and
// approaching the plate, the first impact is at initial.time itself.
// Contract: every impact has gap 0 to rounding of the time variable, i.e.
// |h(t_i)| <~ |v - v_p| ulp(t_i) + |A| ulp(omega t_i) + ulp(z) (1e-12 for t, z = O(100));
// the gap is >= 0 (to the same rounding) throughout every flight, so no earlier contact
// is ever skipped; the relative velocity before each impact is < 0 (approaching). A
// tangential touch (relative velocity >= 0 to rounding) is recorded with v' = v_p and
// ends the run with came_to_rest.
// Throws std::invalid_argument for g <= 0, e outside [0, 1], a negative threshold,
// non-finite input or a ball starting below the plate; std::runtime_error if a march
// fails to terminate (not expected).
BouncingBallResult compute_bouncing_ball_impacts(const BouncingBallParameters& parameters,
                                                 const BallState& initial,
                                                 std::size_t impact_count);

}  // namespace granular::reference
