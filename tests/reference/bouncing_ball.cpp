#include "reference/bouncing_ball.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace granular::reference {

namespace {

// cos(b) - 1 without cancellation.
double cos_minus_one(double b) {
    const double half_sine = std::sin(0.5 * b);
    return -2.0 * half_sine * half_sine;
}

// sin(b) - b without cancellation for small |b| (Taylor series, truncation
// error below 1e-19 relative for |b| < 0.5).
double sin_minus_identity(double b) {
    if (std::abs(b) >= 0.5) return std::sin(b) - b;
    const double b2 = b * b;
    double term = -b * b2 / 6.0;  // -b^3/3!
    double sum = term;
    for (int k = 5; k <= 19; k += 2) {
        term *= -b2 / static_cast<double>((k - 1) * k);
        sum += term;
    }
    return sum;
}

// Gap between ball and plate during one flight, as a function of the time tau
// elapsed since the start of the flight.
struct Flight {
    double start_time;
    double start_gap;              // h_s >= 0
    double relative_velocity;      // u = v_s - v_p(t_s)
    double gravity;
    double amplitude;
    double angular_frequency;
    double sin_start_phase;
    double cos_start_phase;

    double gap(double tau) const {
        const double b = angular_frequency * tau;
        const double plate_displacement_beyond_linear =
            amplitude * (sin_start_phase * cos_minus_one(b) + cos_start_phase * sin_minus_identity(b));
        return start_gap + relative_velocity * tau - 0.5 * gravity * tau * tau -
               plate_displacement_beyond_linear;
    }

    double gap_rate(double tau) const {
        const double b = angular_frequency * tau;
        return relative_velocity - gravity * tau -
               amplitude * angular_frequency *
                   (cos_start_phase * cos_minus_one(b) - sin_start_phase * std::sin(b));
    }
};

double flight_gap_for_gsl(double tau, void* flight) { return static_cast<const Flight*>(flight)->gap(tau); }

// Largest s such that gap + rate s - M s^2/2 > 0 on [0, s): no root can lie in
// [tau, tau + s) since h'' >= -M. Written to avoid cancellation for rate < 0.
double root_free_step(double gap, double rate, double curvature_bound) {
    if (!(gap >= 0.0)) return 0.0;
    const double discriminant_root = std::sqrt(rate * rate + 2.0 * curvature_bound * gap);
    if (rate < 0.0) return 2.0 * gap / (discriminant_root - rate);
    if (curvature_bound <= 0.0) return std::numeric_limits<double>::infinity();
    return (rate + discriminant_root) / curvature_bound;
}

struct GslSolverDeleter {
    void operator()(gsl_root_fsolver* solver) const { gsl_root_fsolver_free(solver); }
};

// Brent refinement of a bracket [lo, hi] with gap(lo) > 0 > gap(hi), then Newton polish.
double refine_root(const Flight& flight, double lo, double hi) {
    std::unique_ptr<gsl_root_fsolver, GslSolverDeleter> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
    if (!solver) throw std::runtime_error("bouncing_ball: gsl_root_fsolver_alloc failed");
    gsl_function function{&flight_gap_for_gsl, const_cast<Flight*>(&flight)};
    if (gsl_root_fsolver_set(solver.get(), &function, lo, hi) != GSL_SUCCESS)
        throw std::runtime_error("bouncing_ball: invalid bracket for Brent");

    constexpr double relative_time_tolerance = 1e-14;
    double root = 0.5 * (lo + hi);
    for (int iteration = 0; iteration < 500; ++iteration) {
        if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS)
            throw std::runtime_error("bouncing_ball: Brent iteration failed");
        root = gsl_root_fsolver_root(solver.get());
        const double x_lo = gsl_root_fsolver_x_lower(solver.get());
        const double x_hi = gsl_root_fsolver_x_upper(solver.get());
        if (gsl_root_test_interval(x_lo, x_hi, 1e-300, relative_time_tolerance) == GSL_SUCCESS) break;
    }

    // Newton polish: accept only steps that stay in the bracket and reduce |h|.
    double root_gap = flight.gap(root);
    for (int step = 0; step < 2 && root_gap != 0.0; ++step) {
        const double rate = flight.gap_rate(root);
        if (rate == 0.0) break;
        const double candidate = root - root_gap / rate;
        if (!(candidate >= lo && candidate <= hi)) break;
        const double candidate_gap = flight.gap(candidate);
        if (std::abs(candidate_gap) >= std::abs(root_gap)) break;
        root = candidate;
        root_gap = candidate_gap;
    }
    return root;
}

// First tau > 0 (or tau = 0 if the flight starts in contact and approaching) with gap 0.
// curvature_bound M: h'' >= -M; curvature_upper_bound: h'' <= curvature_upper_bound.
double first_contact_time(const Flight& flight, double curvature_bound, double curvature_upper_bound) {
    if (flight.start_gap == 0.0 && flight.relative_velocity < 0.0) return 0.0;

    double tau = 0.0;
    double gap = flight.start_gap;
    double rate = flight.relative_velocity;
    constexpr long max_march_steps = 10'000'000;
    for (long march_step = 0; march_step < max_march_steps; ++march_step) {
        const double step = root_free_step(gap, rate, curvature_bound);
        const double next_tau = tau + step;
        // Step below the resolution of absolute time: the ball touches here.
        if (!(flight.start_time + next_tau > flight.start_time + tau)) return tau;

        const double probe = tau + 2.0 * step;
        if (flight.gap(probe) < 0.0) {
            const double next_gap = flight.gap(next_tau);
            if (next_gap <= 0.0) return next_tau;  // at the root to rounding
            // The bracket holds an odd number of roots. Hand it to Brent only when it
            // provably holds one: h concave everywhere, or h' < 0 throughout the bracket.
            const bool single_root =
                curvature_upper_bound <= 0.0 ||
                flight.gap_rate(next_tau) + curvature_upper_bound * (probe - next_tau) < 0.0;
            if (single_root) return refine_root(flight, next_tau, probe);
            // Otherwise keep marching: the steps shrink towards the first root.
        }
        tau = next_tau;
        gap = flight.gap(tau);
        rate = flight.gap_rate(tau);
        if (gap <= 0.0) return tau;  // landed on the root (tangential) to rounding
    }
    throw std::runtime_error("bouncing_ball: exclusion march did not terminate");
}

void validate(const BouncingBallParameters& p, const BallState& initial) {
    auto finite = [](double x) { return std::isfinite(x); };
    if (!finite(p.plate_amplitude) || !finite(p.plate_angular_frequency) || !finite(p.gravity) ||
        !finite(p.restitution) || !finite(initial.time) || !finite(initial.height) || !finite(initial.velocity))
        throw std::invalid_argument("bouncing_ball: non-finite input");
    if (!(p.gravity > 0.0)) throw std::invalid_argument("bouncing_ball: gravity must be > 0");
    if (!(p.restitution >= 0.0 && p.restitution <= 1.0))
        throw std::invalid_argument("bouncing_ball: restitution must be in [0, 1]");
    if (!(p.rest_speed_threshold >= 0.0))
        throw std::invalid_argument("bouncing_ball: rest_speed_threshold must be >= 0");
}

}  // namespace

double plate_height(const BouncingBallParameters& parameters, double time) {
    return parameters.plate_amplitude * std::sin(parameters.plate_angular_frequency * time);
}

double plate_velocity(const BouncingBallParameters& parameters, double time) {
    return parameters.plate_amplitude * parameters.plate_angular_frequency *
           std::cos(parameters.plate_angular_frequency * time);
}

BouncingBallResult compute_bouncing_ball_impacts(const BouncingBallParameters& parameters,
                                                 const BallState& initial,
                                                 std::size_t impact_count) {
    validate(parameters, initial);
    constexpr double contact_tolerance = 1e-15;
    double start_gap = initial.height - plate_height(parameters, initial.time);
    if (start_gap < -contact_tolerance)
        throw std::invalid_argument("bouncing_ball: ball starts below the plate (gap " +
                                    std::to_string(start_gap) + ")");
    if (start_gap < contact_tolerance) start_gap = 0.0;

    const double curvature_bound =
        parameters.gravity + std::abs(parameters.plate_amplitude) * parameters.plate_angular_frequency *
                                 parameters.plate_angular_frequency;

    // h'' = -g + A omega^2 sin(omega t) lies in [-curvature_bound, curvature_upper_bound].
    const double curvature_upper_bound =
        -parameters.gravity + std::abs(parameters.plate_amplitude) * parameters.plate_angular_frequency *
                                  parameters.plate_angular_frequency;

    BouncingBallResult result;
    result.impacts.reserve(impact_count);
    double start_time = initial.time;
    double start_velocity = initial.velocity;

    while (result.impacts.size() < impact_count) {
        const double start_phase = parameters.plate_angular_frequency * start_time;
        const Flight flight{start_time,
                            start_gap,
                            start_velocity - plate_velocity(parameters, start_time),
                            parameters.gravity,
                            parameters.plate_amplitude,
                            parameters.plate_angular_frequency,
                            std::sin(start_phase),
                            std::cos(start_phase)};
        const double tau = first_contact_time(flight, curvature_bound, curvature_upper_bound);
        const double impact_time = start_time + tau;
        const double flight_duration = impact_time - start_time;  // the representable duration

        BallImpact impact;
        impact.time = impact_time;
        impact.height = plate_height(parameters, impact_time);
        impact.ball_velocity_before = start_velocity - parameters.gravity * flight_duration;
        impact.plate_velocity = plate_velocity(parameters, impact_time);
        const double relative_velocity_before = impact.ball_velocity_before - impact.plate_velocity;
        const bool approaching = relative_velocity_before < 0.0;
        impact.ball_velocity_after = approaching
                                         ? impact.plate_velocity - parameters.restitution * relative_velocity_before
                                         : impact.plate_velocity;  // tangential touch: moves with the plate
        result.impacts.push_back(impact);

        const double relative_speed_after = impact.ball_velocity_after - impact.plate_velocity;
        if (!approaching || -relative_velocity_before < parameters.rest_speed_threshold ||
            !(relative_speed_after > 0.0)) {
            result.stop_reason = BouncingStopReason::came_to_rest;
            return result;
        }
        start_time = impact_time;
        start_velocity = impact.ball_velocity_after;
        start_gap = 0.0;
    }
    result.stop_reason = BouncingStopReason::reached_requested_count;
    return result;
}

}  // namespace granular::reference
