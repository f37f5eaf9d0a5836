// Tests of the reference solutions themselves (tests/reference/): the oracles the
// engine's validation tests are compared against must first be shown correct.
#include "reference/bouncing_ball.hpp"
#include "reference/hard_sphere_theory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace ref = granular::reference;

namespace {

// ---------------------------------------------------------------- bouncing ball

// Start of the flight that ends at impact `index` (the initial state for index 0).
ref::BallState flight_start(const ref::BallState& initial, const ref::BouncingBallResult& result,
                            std::size_t index) {
    if (index == 0) return initial;
    const ref::BallImpact& previous = result.impacts[index - 1];
    return {previous.time, previous.height, previous.ball_velocity_after};
}

// Gap computed independently of the solver: free-flight parabola minus plate height.
double independent_gap(const ref::BouncingBallParameters& p, const ref::BallState& start, double time) {
    const double dt = time - start.time;
    const double ball_height = start.height + start.velocity * dt - 0.5 * p.gravity * dt * dt;
    return ball_height - p.plate_amplitude * std::sin(p.plate_angular_frequency * time);
}

struct VibratedCase {
    ref::BouncingBallParameters parameters;
    ref::BallState initial;
};

std::vector<VibratedCase> vibrated_cases() {
    std::vector<VibratedCase> cases;
    // Gamma = A omega^2 / g = 2.5, 5 and 0.8 (the last settles in chatter).
    cases.push_back({{0.1, 5.0, 1.0, 0.8, 1e-9}, {0.3, 1.0, 0.0}});
    cases.push_back({{0.05, 10.0, 1.0, 0.5, 1e-9}, {0.0, 0.7, 0.4}});
    cases.push_back({{0.2, 2.0, 1.0, 0.95, 1e-9}, {1.1, 0.5, -0.3}});
    return cases;
}

constexpr std::size_t vibrated_impact_count = 300;

}  // namespace

TEST(BouncingBallReference, StillPlateMatchesGeometricSequenceOfBounceTimesAndSpeeds) {
    const ref::BouncingBallParameters p{0.0, 3.0, 1.0, 0.9, 1e-9};
    const ref::BallState initial{0.0, 2.0, 0.0};
    const std::size_t count = 60;
    const auto result = ref::compute_bouncing_ball_impacts(p, initial, count);
    ASSERT_EQ(result.impacts.size(), count);
    EXPECT_EQ(result.stop_reason, ref::BouncingStopReason::reached_requested_count);

    const double first_impact_speed = std::sqrt(2.0 * p.gravity * initial.height);  // 2
    double expected_time = std::sqrt(2.0 * initial.height / p.gravity);             // 2
    double speed_before = first_impact_speed;
    for (std::size_t k = 0; k < count; ++k) {
        const auto& impact = result.impacts[k];
        const double speed_after = p.restitution * speed_before;
        EXPECT_NEAR(impact.time, expected_time, 1e-12) << "impact " << k;
        EXPECT_NEAR(impact.ball_velocity_before, -speed_before, 1e-12) << "impact " << k;
        EXPECT_NEAR(impact.ball_velocity_after, speed_after, 1e-12) << "impact " << k;
        EXPECT_EQ(impact.plate_velocity, 0.0);
        EXPECT_EQ(impact.height, 0.0);
        expected_time += 2.0 * speed_after / p.gravity;
        speed_before = speed_after;
    }
}

TEST(BouncingBallReference, VibratedPlateImpactsLieOnThePlateToRounding) {
    for (const auto& c : vibrated_cases()) {
        const auto result = ref::compute_bouncing_ball_impacts(c.parameters, c.initial, vibrated_impact_count);
        ASSERT_FALSE(result.impacts.empty());
        for (std::size_t i = 0; i < result.impacts.size(); ++i) {
            const auto start = flight_start(c.initial, result, i);
            const auto& impact = result.impacts[i];
            EXPECT_NEAR(independent_gap(c.parameters, start, impact.time), 0.0, 1e-12) << "impact " << i;
            EXPECT_NEAR(impact.height, ref::plate_height(c.parameters, impact.time), 1e-15);
            EXPECT_GT(impact.time, start.time) << "impact " << i;
        }
    }
}

TEST(BouncingBallReference, VibratedPlateGapIsNonNegativeThroughoutEveryFlight) {
    // Dense sampling of every flight: a missed earlier root would show up as a
    // negative gap before the reported impact.
    constexpr int samples_per_flight = 4000;
    for (const auto& c : vibrated_cases()) {
        const auto result = ref::compute_bouncing_ball_impacts(c.parameters, c.initial, vibrated_impact_count);
        double most_negative_gap = 0.0;
        for (std::size_t i = 0; i < result.impacts.size(); ++i) {
            const auto start = flight_start(c.initial, result, i);
            const double duration = result.impacts[i].time - start.time;
            for (int s = 1; s < samples_per_flight; ++s) {
                const double t = start.time + duration * s / samples_per_flight;
                most_negative_gap = std::min(most_negative_gap, independent_gap(c.parameters, start, t));
            }
        }
        EXPECT_GE(most_negative_gap, -1e-12);
    }
}

TEST(BouncingBallReference, VibratedPlateImpactsAreApproachingAndObeyRestitutionLaw) {
    for (const auto& c : vibrated_cases()) {
        const auto& p = c.parameters;
        const auto result = ref::compute_bouncing_ball_impacts(p, c.initial, vibrated_impact_count);
        for (std::size_t i = 0; i < result.impacts.size(); ++i) {
            const auto start = flight_start(c.initial, result, i);
            const auto& impact = result.impacts[i];
            const double expected_velocity_before = start.velocity - p.gravity * (impact.time - start.time);
            EXPECT_NEAR(impact.ball_velocity_before, expected_velocity_before, 1e-12);
            EXPECT_NEAR(impact.plate_velocity, ref::plate_velocity(p, impact.time), 1e-15);
            const double relative_before = impact.ball_velocity_before - impact.plate_velocity;
            EXPECT_LT(relative_before, 0.0) << "impact " << i << " not approaching";
            EXPECT_NEAR(impact.ball_velocity_after - impact.plate_velocity, -p.restitution * relative_before, 1e-13);
        }
    }
}

TEST(BouncingBallReference, ImpactTimesAgreeWithIndependentScanAndBisection) {
    // Crude independent solver: fixed-step scan for the first sign change, then bisection.
    const auto c = vibrated_cases()[0];
    const auto result = ref::compute_bouncing_ball_impacts(c.parameters, c.initial, 40);
    for (std::size_t i = 0; i < result.impacts.size(); ++i) {
        const auto start = flight_start(c.initial, result, i);
        const double step = 1e-4;
        double lo = start.time + 1e-9;
        double hi = lo;
        while (independent_gap(c.parameters, start, hi + step) > 0.0) hi += step;
        lo = hi;
        hi += step;
        for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
            const double mid = 0.5 * (lo + hi);
            (independent_gap(c.parameters, start, mid) > 0.0 ? lo : hi) = mid;
        }
        EXPECT_NEAR(result.impacts[i].time, 0.5 * (lo + hi), 1e-11) << "impact " << i;
    }
}

namespace {
// Fixed-step scan (step 1e-5) for the first sign change of the independent gap, then bisection.
double first_crossing_by_scan_and_bisection(const ref::BouncingBallParameters& p, const ref::BallState& start) {
    const double step = 1e-5;
    double lo = start.time + 1e-9;
    while (independent_gap(p, start, lo + step) > 0.0) lo += step;
    double hi = lo + step;
    for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
        const double mid = 0.5 * (lo + hi);
        (independent_gap(p, start, mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

TEST(BouncingBallReference, ShallowEarlierDipInsideWideBracketIsNotSkipped) {
    // Regression: a probe far ahead can straddle three roots (a shallow dip below the
    // plate followed by the main crossing); Brent would then return the last one.
    // Found by a randomized sweep, time-shifted by whole plate periods.
    struct Case {
        ref::BouncingBallParameters parameters;
        double start_time, start_velocity, expected_flight_time;
    };
    const Case cases[] = {
        {{0.10214475928237815, 7.9516839473640122, 1.0, 0.8366377086908201, 1e-10}, 0.41564209939300412,
         0.79144779021780276, 1.463048},
        {{0.22782922560428498, 6.5070423621101883, 1.0, 0.87823262954017767, 1e-10}, 0.5400293389092683,
         1.4493831024131008, 2.721534},
    };
    for (const auto& c : cases) {
        const ref::BallState start{c.start_time, ref::plate_height(c.parameters, c.start_time), c.start_velocity};
        const auto result = ref::compute_bouncing_ball_impacts(c.parameters, start, 1);
        ASSERT_EQ(result.impacts.size(), 1u);
        const double impact_time = result.impacts[0].time;
        EXPECT_NEAR(impact_time - c.start_time, c.expected_flight_time, 1e-6);
        EXPECT_NEAR(impact_time, first_crossing_by_scan_and_bisection(c.parameters, start), 1e-11);
        for (int k = 1; k < 20000; ++k)
            ASSERT_GE(independent_gap(c.parameters, start, c.start_time + (impact_time - c.start_time) * k / 20000),
                      -1e-12);
    }
}

TEST(BouncingBallReference, RandomizedVibratedPlatesNeverSkipAnEarlierContact) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        const ref::BouncingBallParameters p{0.01 + 0.3 * uniform(rng), 1.0 + 15.0 * uniform(rng), 1.0,
                                            0.2 + 0.8 * uniform(rng), 1e-10};
        const ref::BallState initial{uniform(rng), p.plate_amplitude + 2.0 * uniform(rng), 2.0 * uniform(rng) - 1.0};
        const auto result = ref::compute_bouncing_ball_impacts(p, initial, 300);
        for (std::size_t i = 0; i < result.impacts.size(); ++i) {
            const auto start = flight_start(initial, result, i);
            const double impact_time = result.impacts[i].time;
            double most_negative_gap = 0.0;
            for (int k = 1; k < 100; ++k)
                most_negative_gap =
                    std::min(most_negative_gap, independent_gap(p, start, start.time + (impact_time - start.time) * k / 100));
            // Rounding scale of the gap at these magnitudes of time, phase and height.
            const double dt = impact_time - start.time;
            const double relative_speed = std::abs(result.impacts[i].ball_velocity_before - result.impacts[i].plate_velocity);
            const double tolerance =
                1e-13 + 8 * std::numeric_limits<double>::epsilon() *
                            (impact_time * relative_speed + p.plate_amplitude * p.plate_angular_frequency * impact_time +
                             std::abs(start.height) + std::abs(start.velocity) * dt + 0.5 * p.gravity * dt * dt);
            ASSERT_GE(most_negative_gap, -tolerance) << "trial " << trial << " impact " << i;
            ASSERT_NEAR(independent_gap(p, start, impact_time), 0.0, tolerance) << "trial " << trial << " impact " << i;
            ASSERT_LT(result.impacts[i].ball_velocity_before - result.impacts[i].plate_velocity, 0.0);
        }
    }
}

namespace {
// Plate A sin(omega t) with A = 1, omega = 2, g = 1: at t_c = pi/4 the plate is at its
// crest (height 1, velocity 0, acceleration -4). A ball at rest at height 1 + depth_offset
// at t_c (its apex) has gap h = depth_offset + 2 sin^2(x) - x^2/2, x = t - t_c: a local
// minimum depth_offset at t_c, and the next genuine crossing only at x ~ 1.8955.
struct GrazingSetup {
    ref::BouncingBallParameters parameters{1.0, 2.0, 1.0, 0.9, 0.0};
    double crest_time = std::numbers::pi / 4.0;
    ref::BallState initial_for(double depth_offset) const {
        const double dt = -1.0;  // start one time unit before the crest
        return {crest_time + dt, 1.0 + depth_offset - 0.5 * dt * dt, -dt};
    }
};
}  // namespace

TEST(BouncingBallReference, GrazingFlightThatDoesNotCrossIsNotAnImpact) {
    const GrazingSetup setup;
    for (double clearance : {1e-6, 1e-10, 1e-12}) {
        const auto initial = setup.initial_for(clearance);
        ASSERT_GT(independent_gap(setup.parameters, initial, setup.crest_time), 0.0);
        const auto result = ref::compute_bouncing_ball_impacts(setup.parameters, initial, 1);
        ASSERT_EQ(result.impacts.size(), 1u);
        EXPECT_GT(result.impacts[0].time, setup.crest_time + 1.8) << "clearance " << clearance;
        EXPECT_LT(result.impacts[0].time, setup.crest_time + 2.0) << "clearance " << clearance;
    }
}

TEST(BouncingBallReference, SlightlyDeeperGrazingFlightIsAnImpact) {
    const GrazingSetup setup;
    for (double depth : {1e-6, 1e-10, 1e-12}) {
        const auto initial = setup.initial_for(-depth);
        const auto result = ref::compute_bouncing_ball_impacts(setup.parameters, initial, 1);
        ASSERT_EQ(result.impacts.size(), 1u);
        const auto& impact = result.impacts[0];
        // Near the crest h = -depth + (3/2) x^2 + O(x^4): first root at x = -sqrt(2 depth / 3).
        const double expected_time = setup.crest_time - std::sqrt(2.0 * depth / 3.0);
        EXPECT_NEAR(impact.time, expected_time, 1e-9 + 1e-3 * std::sqrt(depth)) << "depth " << depth;
        EXPECT_LT(impact.time, setup.crest_time);
        EXPECT_LT(impact.ball_velocity_before - impact.plate_velocity, 0.0);
        EXPECT_NEAR(independent_gap(setup.parameters, initial, impact.time), 0.0, 1e-14);
    }
}

TEST(BouncingBallReference, RestDetectionStopsCleanlyOnStillPlate) {
    const ref::BouncingBallParameters p{0.0, 1.0, 1.0, 0.5, 1e-6};
    const auto result = ref::compute_bouncing_ball_impacts(p, {0.0, 2.0, 0.0}, 100000);
    EXPECT_EQ(result.stop_reason, ref::BouncingStopReason::came_to_rest);
    // Impact speeds 2 * 0.5^k: the first below 1e-6 is k = 21, i.e. 22 impacts.
    ASSERT_EQ(result.impacts.size(), 22u);
    for (std::size_t i = 0; i + 1 < result.impacts.size(); ++i)
        EXPECT_GE(-result.impacts[i].ball_velocity_before, p.rest_speed_threshold);
    EXPECT_LT(-result.impacts.back().ball_velocity_before, p.rest_speed_threshold);
    // Zeno time: 2 + 2 * 2 * (0.5 / (1 - 0.5)) = 6, approached from below.
    EXPECT_LT(result.impacts.back().time, 6.0);
    EXPECT_NEAR(result.impacts.back().time, 6.0, 1e-5);
}

TEST(BouncingBallReference, RestDetectionStopsCleanlyOnGentlyVibratedPlate) {
    // Gamma = 0.25 < 1: the ball settles onto the plate and rides it.
    const ref::BouncingBallParameters p{0.01, 5.0, 1.0, 0.3, 1e-7};
    const ref::BallState initial{0.0, 0.5, 0.0};
    const auto result = ref::compute_bouncing_ball_impacts(p, initial, 1000000);
    EXPECT_EQ(result.stop_reason, ref::BouncingStopReason::came_to_rest);
    ASSERT_FALSE(result.impacts.empty());
    EXPECT_LT(result.impacts.size(), 1000u);
    const auto& last = result.impacts.back();
    EXPECT_LT(std::abs(last.ball_velocity_before - last.plate_velocity), p.rest_speed_threshold);
    for (std::size_t i = 0; i < result.impacts.size(); ++i)
        EXPECT_NEAR(independent_gap(p, flight_start(initial, result, i), result.impacts[i].time), 0.0, 1e-12);
}

TEST(BouncingBallReference, PerfectlyInelasticImpactStopsAfterFirstContact) {
    const ref::BouncingBallParameters p{0.05, 3.0, 1.0, 0.0, 0.0};
    const auto result = ref::compute_bouncing_ball_impacts(p, {0.0, 1.0, 0.0}, 10);
    ASSERT_EQ(result.impacts.size(), 1u);
    EXPECT_EQ(result.stop_reason, ref::BouncingStopReason::came_to_rest);
    EXPECT_EQ(result.impacts[0].ball_velocity_after, result.impacts[0].plate_velocity);
}

TEST(BouncingBallReference, StartInContactSeparatingIsNotAnImpactButApproachingIs) {
    const ref::BouncingBallParameters p{0.1, 5.0, 1.0, 0.8, 1e-9};
    const double t0 = 0.2;
    const double z0 = ref::plate_height(p, t0);
    const double vp = ref::plate_velocity(p, t0);
    const auto separating = ref::compute_bouncing_ball_impacts(p, {t0, z0, vp + 1.0}, 1);
    ASSERT_EQ(separating.impacts.size(), 1u);
    EXPECT_GT(separating.impacts[0].time, t0 + 1.0);
    const auto approaching = ref::compute_bouncing_ball_impacts(p, {t0, z0, vp - 1.0}, 1);
    ASSERT_EQ(approaching.impacts.size(), 1u);
    EXPECT_EQ(approaching.impacts[0].time, t0);
    EXPECT_NEAR(approaching.impacts[0].ball_velocity_after, vp + 0.8, 1e-15);
}

TEST(BouncingBallReference, BallStartingBelowPlateOrBadParametersAreRejected) {
    const ref::BouncingBallParameters p{0.1, 5.0, 1.0, 0.8, 1e-9};
    EXPECT_THROW(ref::compute_bouncing_ball_impacts(p, {0.3, ref::plate_height(p, 0.3) - 1e-9, 0.0}, 1),
                 std::invalid_argument);
    EXPECT_THROW(ref::compute_bouncing_ball_impacts({0.1, 5.0, 0.0, 0.8, 1e-9}, {0.0, 1.0, 0.0}, 1),
                 std::invalid_argument);
    EXPECT_THROW(ref::compute_bouncing_ball_impacts({0.1, 5.0, 1.0, 1.5, 1e-9}, {0.0, 1.0, 0.0}, 1),
                 std::invalid_argument);
}

// ---------------------------------------------------------------- hard spheres

TEST(HardSphereTheory, CarnahanStarlingValuesAtPhi02And04MatchHandComputation) {
    // phi = 0.2: Z = 1.232 / 0.512, g = 0.9 / 0.512.  phi = 0.4: Z = 1.496 / 0.216, g = 0.8 / 0.216.
    EXPECT_NEAR(ref::carnahan_starling_compressibility_factor(0.2), 2.40625, 1e-14);
    EXPECT_NEAR(ref::carnahan_starling_contact_value(0.2), 1.7578125, 1e-14);
    EXPECT_NEAR(ref::carnahan_starling_compressibility_factor(0.4), 6.925925925925926, 1e-14);
    EXPECT_NEAR(ref::carnahan_starling_contact_value(0.4), 3.7037037037037037, 1e-14);
    EXPECT_EQ(ref::carnahan_starling_compressibility_factor(0.0), 1.0);
    EXPECT_EQ(ref::carnahan_starling_contact_value(0.0), 1.0);
}

TEST(HardSphereTheory, CarnahanStarlingSatisfiesVirialRouteAndSecondVirialCoefficient) {
    for (double phi : {0.01, 0.1, 0.25, 0.35, 0.45, 0.5}) {
        EXPECT_NEAR(ref::carnahan_starling_compressibility_factor(phi),
                    1.0 + 4.0 * phi * ref::carnahan_starling_contact_value(phi), 1e-12);
    }
    // Z = 1 + 4 phi + 10 phi^2 + ...  (B2 = 2 pi sigma^3 / 3, B3 = 5 pi^2 sigma^6 / 18; CS is exact to B3).
    const double phi = 1e-4;
    EXPECT_NEAR((ref::carnahan_starling_compressibility_factor(phi) - 1.0 - 4.0 * phi) / (phi * phi), 10.0, 1e-2);
}

TEST(HardSphereTheory, PressureIsKineticPlusCollisionalPart) {
    EXPECT_NEAR(ref::packing_fraction_from_number_density(6.0 / std::numbers::pi), 1.0, 1e-15);
    EXPECT_NEAR(ref::number_density_from_packing_fraction(ref::packing_fraction_from_number_density(0.7)), 0.7,
                1e-15);
    const double mean_square_velocity = 2.4;
    const double T = ref::temperature_from_mean_square_velocity(mean_square_velocity);
    EXPECT_NEAR(T, 0.8, 1e-15);
    const double n = ref::number_density_from_packing_fraction(0.3);
    const double p = ref::carnahan_starling_pressure(n, T);
    EXPECT_NEAR(p, n * T * ref::carnahan_starling_compressibility_factor(0.3), 1e-13);
    EXPECT_NEAR(ref::carnahan_starling_collisional_pressure(n, T), p - n * T, 1e-13);
}

namespace {
struct CollisionKernelMonteCarlo {
    double temperature = 1.7;
    double restitution = 0.7;
    double number_density = ref::number_density_from_packing_fraction(0.3);
    // Estimates with one-sigma standard errors.
    double loss_per_collision_over_T = 0, loss_error = 0;              // expect 1 - e^2
    double normal_speed_squared_over_T = 0, normal_speed_error = 0;    // expect 4 / m
    double collision_frequency = 0, collision_frequency_error = 0;     // expect omega_E
};

// Two particles with independent Maxwellian velocities, an isotropic contact normal,
// collision weight max(0, g.n); the energy change is computed from the explicit
// post-collision velocities, not from the formula being tested.
const CollisionKernelMonteCarlo& collision_kernel_monte_carlo() {
    static const CollisionKernelMonteCarlo mc = [] {
        CollisionKernelMonteCarlo r;
        std::mt19937_64 rng(20240611);
        std::normal_distribution<double> velocity(0.0, std::sqrt(r.temperature / ref::hard_sphere_mass));
        std::normal_distribution<double> gaussian(0.0, 1.0);
        constexpr long samples = 2'000'000;
        double sw = 0, sw2 = 0, swl = 0, sw2l = 0, sw2l2 = 0, swq = 0, sw2q = 0, sw2q2 = 0;
        const double m = ref::hard_sphere_mass;
        for (long i = 0; i < samples; ++i) {
            double v1[3], v2[3], n[3];
            for (int k = 0; k < 3; ++k) v1[k] = velocity(rng);
            for (int k = 0; k < 3; ++k) v2[k] = velocity(rng);
            for (int k = 0; k < 3; ++k) n[k] = gaussian(rng);
            const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            double approach = 0;
            for (int k = 0; k < 3; ++k) approach += (v1[k] - v2[k]) * (n[k] /= norm);
            if (approach <= 0) continue;  // receding pairs do not collide
            double energy_before = 0, energy_after = 0;
            for (int k = 0; k < 3; ++k) {
                const double kick = 0.5 * (1.0 + r.restitution) * approach * n[k];
                energy_before += 0.5 * m * (v1[k] * v1[k] + v2[k] * v2[k]);
                energy_after += 0.5 * m * ((v1[k] - kick) * (v1[k] - kick) + (v2[k] + kick) * (v2[k] + kick));
            }
            const double w = approach, l = (energy_before - energy_after) / r.temperature;
            const double q = approach * approach / r.temperature;
            sw += w, sw2 += w * w, swl += w * l, sw2l += w * w * l, sw2l2 += w * w * l * l;
            swq += w * q, sw2q += w * w * q, sw2q2 += w * w * q * q;
        }
        // Ratio estimator R = sum(w x)/sum(w), var(R) = sum(w^2 (x - R)^2) / sum(w)^2.
        auto ratio = [&](double swx, double sw2x, double sw2x2, double& value, double& error) {
            value = swx / sw;
            error = std::sqrt(std::max(0.0, sw2x2 - 2 * value * sw2x + value * value * sw2)) / sw;
        };
        ratio(swl, sw2l, sw2l2, r.loss_per_collision_over_T, r.loss_error);
        ratio(swq, sw2q, sw2q2, r.normal_speed_squared_over_T, r.normal_speed_error);
        // omega = n g(sigma) sigma^2 int d^2n Theta(g.n) g.n = n g sigma^2 4 pi <max(0, g.n)>.
        const double phi = ref::packing_fraction_from_number_density(r.number_density);
        const double prefactor = 4 * std::numbers::pi * r.number_density * ref::carnahan_starling_contact_value(phi) *
                                 ref::hard_sphere_diameter * ref::hard_sphere_diameter;
        const double mean_w = sw / samples;
        r.collision_frequency = prefactor * mean_w;
        r.collision_frequency_error = prefactor * std::sqrt((sw2 / samples - mean_w * mean_w) / samples);
        return r;
    }();
    return mc;
}
}  // namespace

TEST(HardSphereTheory, EnskogFrequencyMatchesMonteCarloOverCollisionKernel) {
    const auto& mc = collision_kernel_monte_carlo();
    const double omega = ref::enskog_collision_frequency(mc.number_density, mc.temperature);
    EXPECT_NEAR(mc.collision_frequency, omega, 4 * mc.collision_frequency_error) << "MC " << mc.collision_frequency;
    EXPECT_LT(mc.collision_frequency_error / omega, 2e-3);
    EXPECT_NEAR(ref::enskog_collision_rate_per_volume(mc.number_density, mc.temperature),
                0.5 * mc.number_density * omega, 1e-12);
}

TEST(HardSphereTheory, MeanSquaredNormalRelativeSpeedOfCollidingPairsIsFourT) {
    const auto& mc = collision_kernel_monte_carlo();
    EXPECT_NEAR(mc.normal_speed_squared_over_T, 4.0 / ref::hard_sphere_mass, 4 * mc.normal_speed_error);
}

TEST(HardSphereTheory, HaffCoefficientMatchesMonteCarloOverCollisionKernel) {
    const auto& mc = collision_kernel_monte_carlo();
    const double e = mc.restitution;
    EXPECT_NEAR(mc.loss_per_collision_over_T, 1 - e * e, 4 * mc.loss_error) << "+- " << mc.loss_error;
    EXPECT_LT(mc.loss_error / (1 - e * e), 3e-3);
    // 1/tau from the Monte Carlo alone: d(3T/2)/dt = -(omega/2) <dE>, T ~ (1 + t/tau)^-2
    // => 1/tau = omega <dE> / (6 T0). Relative errors added (conservative).
    const double inverse_tau_mc = mc.collision_frequency * mc.loss_per_collision_over_T / 6.0;
    const double inverse_tau_error = inverse_tau_mc * (mc.collision_frequency_error / mc.collision_frequency +
                                                       mc.loss_error / mc.loss_per_collision_over_T);
    const double inverse_tau = 1.0 / ref::haff_time(e, mc.number_density, mc.temperature);
    EXPECT_NEAR(inverse_tau_mc, inverse_tau, 4 * inverse_tau_error);
    EXPECT_LT(inverse_tau_error / inverse_tau, 3e-3);
}

TEST(HardSphereTheory, HaffTemperatureSatisfiesItsCoolingOde) {
    const double e = 0.8, n = ref::number_density_from_packing_fraction(0.25), T0 = 2.0;
    auto cooling_rate = [&](double T) {
        return -(1 - e * e) * ref::enskog_collision_frequency(n, T) * T / 3.0;
    };
    const double tau = ref::haff_time(e, n, T0);
    EXPECT_EQ(ref::haff_temperature(0.0, e, n, T0), T0);
    // Central differences of the closed form against the right-hand side.
    for (double t : {0.1 * tau, tau, 5 * tau, 30 * tau}) {
        const double h = 1e-4 * tau;
        const double derivative =
            (ref::haff_temperature(t + h, e, n, T0) - ref::haff_temperature(t - h, e, n, T0)) / (2 * h);
        const double rhs = cooling_rate(ref::haff_temperature(t, e, n, T0));
        EXPECT_NEAR(derivative / rhs, 1.0, 1e-7) << "t/tau = " << t / tau;
    }
    // Independent RK4 integration of the ODE to t = 10 tau.
    const int steps = 20000;
    const double dt = 10 * tau / steps;
    double T = T0;
    for (int i = 0; i < steps; ++i) {
        const double k1 = cooling_rate(T), k2 = cooling_rate(T + 0.5 * dt * k1);
        const double k3 = cooling_rate(T + 0.5 * dt * k2), k4 = cooling_rate(T + dt * k3);
        T += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6;
    }
    EXPECT_NEAR(T / ref::haff_temperature(10 * tau, e, n, T0), 1.0, 1e-10);
    EXPECT_NEAR(ref::haff_temperature(10 * tau, e, n, T0), T0 / 121.0, 1e-14);
}

TEST(HardSphereTheory, HaffCollisionCountIsIntegralOfEnskogFrequency) {
    const double e = 0.9, n = ref::number_density_from_packing_fraction(0.1), T0 = 1.0;
    const double tau = ref::haff_time(e, n, T0);
    const double t_end = 7 * tau;
    const int intervals = 2000;  // composite Simpson
    const double h = t_end / intervals;
    double integral = 0;
    for (int i = 0; i <= intervals; ++i) {
        const double weight = (i == 0 || i == intervals) ? 1 : (i % 2 ? 4 : 2);
        integral += weight * ref::enskog_collision_frequency(n, ref::haff_temperature(i * h, e, n, T0));
    }
    integral *= h / 3;
    EXPECT_NEAR(ref::haff_collisions_per_particle(t_end, e, n, T0) / integral, 1.0, 1e-10);
    EXPECT_EQ(ref::haff_collisions_per_particle(0.0, e, n, T0), 0.0);
}

TEST(HardSphereTheory, ElasticSpheresDoNotCool) {
    const double n = ref::number_density_from_packing_fraction(0.2), T0 = 1.3;
    EXPECT_TRUE(std::isinf(ref::haff_time(1.0, n, T0)));
    EXPECT_EQ(ref::haff_temperature(100.0, 1.0, n, T0), T0);
    EXPECT_NEAR(ref::haff_collisions_per_particle(3.0, 1.0, n, T0), 3.0 * ref::enskog_collision_frequency(n, T0),
                1e-12);
}
