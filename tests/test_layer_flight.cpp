// The layer's collisions and apogees (model/observe/layer_flight.hpp) on synthetic
// trajectories with exact answers: a completely inelastic ball on the plate
// z_p = A sin(omega t). It rides the plate until the plate's acceleration falls
// to -g (sin(omega t) = 1/Gamma, the plate moving up), flies a parabola, and
// sticks where it lands. Its landings come from the independent bouncing-ball
// solution (tests/reference/bouncing_ball.hpp, e = 0), its apogees in closed
// form. Sampled at 64 per cycle, like the layer record.
//
// Tolerances, from the sampling interval dt = T/64 (model/observe/layer_flight.hpp):
//   collision: the landing t_L (gap 0) and the detected t_c satisfy
//     -(delta + a + e) / m1 <= t_c - t_L < dt,
//   with e = dt^2 g (1 + Gamma) / 8 the error of linear interpolation of the
//   gap (|h''| <= g (1 + Gamma)), m1 the least approach speed |dh/dt| in the
//   3 dt before the landing, and a the bound of the added noise (0 without).
//   The upper bound: the first sample at or after t_L has gap 0 <= delta.
//   apogee: the flight is a parabola, so the vertex through three samples
//   is exact (1e-9, round-off); with noise a, see ApogeeNoiseBounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "model/observe/layer_flight.hpp"
#include "model/engine/units.hpp"
#include "reference/bouncing_ball.hpp"

namespace granular {
namespace {

constexpr int samples_per_cycle = 64;

// One flight of the inelastic ball.
struct Flight {
  double takeoff, landing;  // sqrt(D/g)
  double z0, v0;            // at take-off: plate height and velocity
  double apogee_time, apogee_height;
};

struct InelasticBall {
  double gamma, T, A, omega;
  std::vector<Flight> flights;

  [[nodiscard]] double plate(double t) const { return A * std::sin(omega * t); }
  [[nodiscard]] const Flight* flight_at(double t) const {
    for (const Flight& f : flights)
      if (t > f.takeoff && t < f.landing) return &f;
    return nullptr;
  }
  [[nodiscard]] double bottom(double t) const {
    const Flight* f = flight_at(t);
    if (!f) return plate(t);
    const double s = t - f->takeoff;
    return f->z0 + f->v0 * s - 0.5 * gravity * s * s;
  }
  // The gap's rate of change on the flight that lands at `landing`.
  [[nodiscard]] double gap_rate(const Flight& f, double t) const {
    return f.v0 - gravity * (t - f.takeoff) - A * omega * std::cos(omega * t);
  }
};

// The ball from rest on the plate at t = 0 up to t_end; Gamma > 1.
InelasticBall inelastic_ball(double gamma, double T, double t_end) {
  InelasticBall b{gamma, T, gamma * gravity * T * T / (4.0 * pi * pi), 2.0 * pi / T, {}};
  const double phi0 = std::asin(1.0 / gamma);
  const reference::BouncingBallParameters p{b.A, b.omega, gravity, 0.0, 1e-9};
  double now = 0.0;
  while (true) {
    double k = std::ceil((b.omega * now - phi0) / (2.0 * pi));
    double takeoff = (phi0 + 2.0 * pi * k) / b.omega;
    if (takeoff < now) takeoff += T;
    if (takeoff > t_end) break;
    Flight f;
    f.takeoff = takeoff;
    f.z0 = b.plate(takeoff);
    f.v0 = b.A * b.omega * std::cos(b.omega * takeoff);
    // Hand the ball to the reference a little after take-off, where its gap
    // (cubic in the time since take-off) is strictly positive.
    const double s = T / 100.0;
    const reference::BallState start{takeoff + s, f.z0 + f.v0 * s - 0.5 * gravity * s * s, f.v0 - gravity * s};
    const auto result = reference::compute_bouncing_ball_impacts(p, start, 1);
    if (result.impacts.empty()) throw std::runtime_error("the reference found no landing");
    f.landing = result.impacts[0].time;
    f.apogee_time = takeoff + f.v0 / gravity;
    f.apogee_height = f.z0 + f.v0 * f.v0 / (2.0 * gravity);
    // The construction needs a landing where the plate's acceleration is >= -g,
    // so that the ball sticks until the next take-off phase.
    if (std::sin(b.omega * f.landing) > 1.0 / gamma) throw std::runtime_error("the ball does not stick on landing");
    b.flights.push_back(f);
    now = f.landing;
  }
  return b;
}

struct Series {
  std::vector<double> t, bottom, plate;
  double dt;
};

Series sample(const InelasticBall& b, int cycles, double offset_in_samples, double noise = 0.0,
              std::uint64_t seed = 1) {
  Series s;
  s.dt = b.T / samples_per_cycle;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (int j = 0; j < cycles * samples_per_cycle; ++j) {
    const double t = (j + offset_in_samples) * s.dt;
    s.t.push_back(t);
    s.bottom.push_back(b.bottom(t) + (noise > 0.0 ? u(rng) : 0.0));
    s.plate.push_back(b.plate(t));
  }
  return s;
}

// The least approach speed over the 3 dt before a landing.
double least_approach_speed(const InelasticBall& b, const Flight& f, double dt) {
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 3000; ++i) {
    const double t = f.landing - 3.0 * dt * i / 3000.0;
    if (t <= f.takeoff) break;
    m = std::min(m, std::abs(b.gap_rate(f, t)));
  }
  return m;
}

// The flights of the ball that land inside the series, in order.
std::vector<Flight> landed(const InelasticBall& b, const Series& s) {
  std::vector<Flight> out;
  for (const Flight& f : b.flights)
    if (f.landing <= s.t.back()) out.push_back(f);
  return out;
}

void expect_collisions_bounded(const InelasticBall& b, const Series& s, double noise) {
  const LayerFlightRule rule;
  const std::vector<LayerCollision> hits = layer_collisions(s.t, s.bottom, s.plate, rule);
  const std::vector<Flight> ref = landed(b, s);
  ASSERT_EQ(hits.size(), ref.size());
  const double e = s.dt * s.dt * gravity * (1.0 + b.gamma) / 8.0;
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const double m1 = least_approach_speed(b, ref[k], s.dt);
    const double early = (rule.contact_gap + noise + e) / m1;
    ASSERT_LT(early, s.dt) << "the bound assumes the crossing lies within one interval of the landing";
    const double d = hits[k].time - ref[k].landing;
    EXPECT_GE(d, -early) << "collision " << k;
    EXPECT_LT(d, s.dt) << "collision " << k;
    EXPECT_NEAR(hits[k].plate_height, b.plate(hits[k].time), s.dt * s.dt * b.A * b.omega * b.omega / 8.0 + 1e-12);
  }
}

TEST(LayerFlight, InelasticBallAtGamma3LandsEveryCycleAndItsApogeesAreExact) {
  // Figure 1 (a): Gamma = 3, f* = 0.27 at N = 5.42, T = sqrt(N) / f* = 8.62 sqrt(D/g), A = 5.65 D.
  const double T = std::sqrt(5.42) / 0.27;
  const InelasticBall b = inelastic_ball(3.0, T, 9.0 * T);
  const Series s = sample(b, 8, 0.37);
  expect_collisions_bounded(b, s, 0.0);
  const std::vector<Flight> ref = landed(b, s);
  for (std::size_t k = 0; k + 1 < ref.size(); ++k) EXPECT_NEAR(ref[k + 1].landing - ref[k].landing, T, 1e-9);

  const std::vector<LayerFlight> flights = layer_flights(s.t, s.bottom, s.plate);
  ASSERT_EQ(flights.size(), ref.size() - 1);
  ASSERT_GE(flights.size(), 6u);
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const LayerFlight& f = flights[k];
    const Flight& r = ref[k + 1];  // takes off after landing k, lands at landing k + 1
    EXPECT_NEAR(f.t_apogee, r.apogee_time, 1e-9);
    EXPECT_NEAR(f.apogee_height, r.apogee_height, 1e-9);
    EXPECT_NEAR(f.apogee_above_plate, r.apogee_height - b.plate(r.apogee_time),
                s.dt * s.dt * b.A * b.omega * b.omega / 8.0 + 1e-9);
    EXPECT_DOUBLE_EQ(f.t_d, f.t_apogee - f.t_collision);
    EXPECT_DOUBLE_EQ(f.t_g, f.t_next_collision - f.t_apogee);
    EXPECT_NEAR(f.fall, f.apogee_height - f.next_collision_height, 1e-12);
    EXPECT_NEAR(f.t_d, r.apogee_time - ref[k].landing, s.dt);
    EXPECT_NEAR(f.t_g, r.landing - r.apogee_time, s.dt);
  }
  // Every cycle the same, sampled at the same phases: the split is exact to round-off.
  const FlightSummary sum = summarize_flights(flights, T);
  EXPECT_EQ(sum.flights, flights.size());
  EXPECT_NEAR(sum.periods_between_collisions, 1.0, 1e-9);
  EXPECT_FALSE(lands_every_other_cycle(sum));
  EXPECT_TRUE(lands_every_cycle(sum));
  EXPECT_LT(sum.periods_std, 1e-9);
  EXPECT_LT(sum.td_std, 1e-9);
  EXPECT_LT(sum.tg_std, 1e-9);
  EXPECT_NEAR(sum.td_mean + sum.tg_mean, 1.0, 1e-9);
  const double td_oracle = (ref[1].apogee_time - ref[0].landing) / T;
  EXPECT_NEAR(sum.td_mean, td_oracle, 1.0 / samples_per_cycle);
  EXPECT_NEAR(sum.apogee_height, ref[1].apogee_height, 1e-9);
}

TEST(LayerFlight, InelasticBallAtGamma6LandsEveryOtherCycle) {
  // Figure 1 (g): Gamma = 6, f* = 0.84, T = 2.77 sqrt(D/g), A = 1.17 D. The ball's
  // flight lasts nearly 2 T, and it lands before the take-off phase two cycles on.
  const double T = std::sqrt(5.42) / 0.84;
  const InelasticBall b = inelastic_ball(6.0, T, 17.0 * T);
  const Series s = sample(b, 16, 0.81);
  const std::vector<Flight> ref = landed(b, s);
  ASSERT_GE(ref.size(), 6u);
  for (std::size_t k = 0; k + 1 < ref.size(); ++k) {
    EXPECT_NEAR(ref[k + 1].landing - ref[k].landing, 2.0 * T, 1e-9);
    EXPECT_GT(ref[k + 1].landing - ref[k + 1].takeoff, T);  // longer than one period
  }
  expect_collisions_bounded(b, s, 0.0);

  const std::vector<LayerFlight> flights = layer_flights(s.t, s.bottom, s.plate);
  ASSERT_EQ(flights.size(), ref.size() - 1);
  for (std::size_t k = 0; k < flights.size(); ++k) {
    EXPECT_NEAR(flights[k].t_apogee, ref[k + 1].apogee_time, 1e-9);
    EXPECT_NEAR(flights[k].apogee_height, ref[k + 1].apogee_height, 1e-9);
  }
  const FlightSummary sum = summarize_flights(flights, T);
  EXPECT_NEAR(sum.periods_between_collisions, 2.0, 1e-9);
  EXPECT_TRUE(lands_every_other_cycle(sum));
  EXPECT_FALSE(lands_every_cycle(sum));
  EXPECT_FALSE(lands_every_other_cycle(FlightSummary{}));  // no flights
  EXPECT_FALSE(lands_every_cycle(FlightSummary{}));
  EXPECT_NEAR(sum.td_mean + sum.tg_mean, 2.0, 1e-9);
  EXPECT_NEAR(sum.td_mean, (ref[1].apogee_time - ref[0].landing) / T, 1.0 / samples_per_cycle);
}

// The apogees against the plate's cycle on the same ball: the plate's phase is
// t/T mod 1, so each offset is that of the ball's own apogee time, exact to
// round-off, and its height the closed-form apogee over A, from the lowest point.
TEST(LayerFlight, ApogeesAgainstThePlateAreTheBallsOwnPhasesAndHeights) {
  const double T = std::sqrt(5.42) / 0.84;
  const InelasticBall b = inelastic_ball(6.0, T, 17.0 * T);
  const Series s = sample(b, 16, 0.81);
  std::vector<double> phase;
  for (const double t : s.t) phase.push_back(t / T - std::floor(t / T));
  const std::vector<LayerFlight> flights = layer_flights(s.t, s.bottom, s.plate);
  const std::vector<ApogeeAgainstPlate> apogees = apogees_against_plate(flights, s.t, phase, T, b.A);
  const std::vector<Flight> ref = landed(b, s);
  ASSERT_EQ(apogees.size(), flights.size());
  ASSERT_GE(apogees.size(), 5u);
  for (std::size_t k = 0; k < apogees.size(); ++k) {
    const double u = ref[k + 1].apogee_time / T - std::floor(ref[k + 1].apogee_time / T) - 0.75;
    EXPECT_NEAR(apogees[k].offset, u - std::floor(u + 0.5), 1e-9) << "flight " << k;
    EXPECT_GE(apogees[k].offset, -0.5);
    EXPECT_LT(apogees[k].offset, 0.5);
    EXPECT_NEAR(apogees[k].height, (ref[k + 1].apogee_height + b.A) / b.A, 1e-9) << "flight " << k;
  }
}

// Hand-placed apogees on a two-sample series whose phase starts at 0.1 (T = 4):
// the phase is carried from the last sample at or before the apogee (the first
// one for an apogee before the series), and the offset wraps into [-1/2, 1/2).
TEST(LayerFlight, ApogeeOffsetsWrapAroundThePlatesLowestPoint) {
  const std::vector<double> times = {0.0, 1.0}, phase = {0.1, 0.35};
  const double T = 4.0, A = 2.0;
  const auto at = [](double t_apogee, double height) {
    LayerFlight f;
    f.t_apogee = t_apogee;
    f.apogee_height = height;
    return f;
  };
  const std::vector<LayerFlight> flights = {at(0.4, 0.0), at(3.0, 3.0), at(-1.0, -2.0), at(1.6, 1.0)};
  const std::vector<ApogeeAgainstPlate> a = apogees_against_plate(flights, times, phase, T, A);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_NEAR(a[0].offset, 0.45, 1e-12);   // phase 0.2: 0.05 past the lowest point of the cycle before
  EXPECT_NEAR(a[1].offset, 0.1, 1e-12);    // phase 0.35 + 0.5 = 0.85
  EXPECT_NEAR(a[2].offset, 0.1, 1e-12);    // phase 0.1 - 0.25, i.e. 0.85
  EXPECT_NEAR(a[3].offset, -0.25, 1e-12);  // phase 0.5, a quarter cycle early
  EXPECT_DOUBLE_EQ(a[0].height, 1.0);      // at the plate's mean position: A above its lowest
  EXPECT_DOUBLE_EQ(a[1].height, 2.5);
  EXPECT_DOUBLE_EQ(a[2].height, 0.0);      // at the plate's lowest point
  EXPECT_DOUBLE_EQ(a[3].height, 1.5);
  // Their means, and the standard errors: deviations (0.35, 0, 0, -0.35) and
  // (-0.25, 1.25, -1.25, 0.25), over n - 1 = 3, the root over sqrt(4).
  const ApogeeSummary sum = summarize_apogees(a);
  EXPECT_EQ(sum.apogees, 4u);
  EXPECT_NEAR(sum.offset, 0.1, 1e-12);
  EXPECT_NEAR(sum.offset_error, std::sqrt(0.245 / 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(sum.height, 1.25, 1e-12);
  EXPECT_NEAR(sum.height_error, std::sqrt(3.25 / 3.0) / 2.0, 1e-12);
  const ApogeeSummary one = summarize_apogees(std::span(a).first(1)), none = summarize_apogees({});
  EXPECT_EQ(one.offset_error, 0.0);
  EXPECT_NEAR(one.offset, 0.45, 1e-12);
  EXPECT_EQ(none.apogees, 0u);
  EXPECT_EQ(none.height, 0.0);
  const std::vector<double> one_phase = {0.1}, no_samples;
  EXPECT_THROW(apogees_against_plate(flights, times, one_phase, T, A), std::invalid_argument);
  EXPECT_THROW(apogees_against_plate(flights, no_samples, no_samples, T, A), std::invalid_argument);
  EXPECT_THROW(apogees_against_plate(flights, times, phase, 0.0, A), std::invalid_argument);
  EXPECT_THROW(apogees_against_plate(flights, times, phase, T, -1.0), std::invalid_argument);
  EXPECT_THROW(apogees_against_plate(flights, times, phase, T, std::nan("")), std::invalid_argument);
}

TEST(LayerFlight, NoisyBottomGivesTheSameFlightsWithinDerivedBounds) {
  // Uniform noise of +-a on the layer bottom, as the percentile's jitter: a < delta,
  // so the ball at rest never leaves the contact band, and a << the flight gap.
  const double T = std::sqrt(5.42) / 0.27, a = 0.01;
  const InelasticBall b = inelastic_ball(3.0, T, 9.0 * T);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Series s = sample(b, 8, 0.37, a, seed);
    expect_collisions_bounded(b, s, a);
    const std::vector<Flight> ref = landed(b, s);
    const std::vector<LayerFlight> flights = layer_flights(s.t, s.bottom, s.plate);
    ASSERT_EQ(flights.size(), ref.size() - 1);
    // ApogeeNoiseBounds: the highest noisy sample is within tau_m of the apex,
    // (t_m - t*)^2 <= (2/g)(2a + g dt^2/8); the vertex is within dt/2 of it; its
    // height within a + (2a + g (tau_m + dt)^2 / 2) / 4 above and a + g dt^2 / 8 below.
    const double tau_m = std::sqrt((2.0 / gravity) * (2.0 * a + gravity * s.dt * s.dt / 8.0));
    const double up = a + (2.0 * a + 0.5 * gravity * (tau_m + s.dt) * (tau_m + s.dt)) / 4.0;
    const double down = a + gravity * s.dt * s.dt / 8.0;
    for (std::size_t k = 0; k < flights.size(); ++k) {
      EXPECT_NEAR(flights[k].t_apogee, ref[k + 1].apogee_time, tau_m + s.dt / 2.0) << "seed " << seed;
      EXPECT_LE(flights[k].apogee_height - ref[k + 1].apogee_height, up);
      EXPECT_GE(flights[k].apogee_height - ref[k + 1].apogee_height, -down);
    }
    const FlightSummary sum = summarize_flights(flights, T);
    EXPECT_NEAR(sum.periods_between_collisions, 1.0, 2.0 * s.dt / T);
  }
}

TEST(LayerFlight, NoFlightWithoutTwoCollisions) {
  const double T = 8.0, w = 2.0 * pi / T;
  std::vector<double> t, b, p;
  // At Gamma = 0.5 the ball never leaves the plate.
  for (int j = 0; j < 5 * samples_per_cycle; ++j) {
    t.push_back(j * T / samples_per_cycle);
    p.push_back(0.5 / (w * w) * std::sin(w * t.back()));
    b.push_back(p.back());
  }
  EXPECT_TRUE(layer_collisions(t, b, p).empty());
  EXPECT_TRUE(layer_flights(t, b, p).empty());
  // Thrown high, it does not come back within the series.
  for (std::size_t j = 0; j < t.size(); ++j) b[j] = p[0] + 30.0 * t[j] - 0.5 * t[j] * t[j];
  EXPECT_TRUE(layer_collisions(t, b, p).empty());
  // One landing is a collision, but not a flight.
  for (std::size_t j = 0; j < t.size(); ++j) b[j] = std::max(p[j], p[j] + 20.0 - 0.5 * t[j] * t[j]);
  EXPECT_EQ(layer_collisions(t, b, p).size(), 1u);
  EXPECT_TRUE(layer_flights(t, b, p).empty());
  EXPECT_EQ(summarize_flights({}, T).flights, 0u);
  // Empty and one-sample series.
  EXPECT_TRUE(layer_flights({}, {}, {}).empty());
  const std::vector<double> one{0.0};
  EXPECT_TRUE(layer_flights(one, one, one).empty());
}

TEST(LayerFlight, JitterNearThePlateOrAHopBelowTheFlightGapIsNoCollision) {
  std::vector<double> t, b, p;
  for (int j = 0; j < 200; ++j) {
    t.push_back(0.1 * j);
    p.push_back(0.0);
    b.push_back(j % 2 ? 0.06 : 0.04);  // across delta = 0.05, never above the flight gap
  }
  for (int j = 100; j < 110; ++j) b[j] = 0.2;  // a hop of 0.2 D < 0.25 D
  EXPECT_TRUE(layer_collisions(t, b, p).empty());
  // The same hop counts with a lower flight gap (and a rest gap the jitter reaches).
  const std::vector<LayerCollision> hits = layer_collisions(t, b, p, {0.05, 0.15, 0.04});
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].sample, 110u);
  EXPECT_NEAR(hits[0].time, 10.9 + (0.2 - 0.05) / (0.2 - 0.04) * 0.1, 1e-12);
}

// A falling layer that grazes the plate's crest (within delta, not to rest) and
// flies on is a near miss; its landing half a cycle later is the collision.
TEST(LayerFlight, ANearMissAtThePlatesCrestIsNoCollision) {
  std::vector<double> t, b, p;
  for (int j = 0; j < 60; ++j) {
    t.push_back(0.1 * j);
    p.push_back(0.0);
    b.push_back(0.0);
  }
  for (int j = 5; j < 20; ++j) b[j] = 2.0;        // a flight
  b[20] = 0.03;                                    // grazes: within delta, above the rest gap
  for (int j = 21; j < 30; ++j) b[j] = 0.4;        // flies on
  b[30] = 0.02;                                    // lands, compacting over two samples
  b[31] = 0.005;                                   // and rests (b = 0 after)
  for (int j = 40; j < 50; ++j) b[j] = 1.0;        // flies again, lands at 50
  const std::vector<LayerCollision> hits = layer_collisions(t, b, p);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].sample, 30u);
  EXPECT_NEAR(hits[0].time, 2.9 + (0.4 - 0.05) / (0.4 - 0.02) * 0.1, 1e-12);
  EXPECT_EQ(hits[1].sample, 50u);
  // A landing the series ends before deciding is not counted.
  const std::vector<double> t2(t.begin(), t.begin() + 31), b2(b.begin(), b.begin() + 31), p2(p.begin(), p.begin() + 31);
  EXPECT_TRUE(layer_collisions(t2, b2, p2).empty());
}

TEST(LayerFlight, ApogeeIsTheVertexThroughTheTopThreeSamplesAtUnevenSpacing) {
  // A hop to make the first collision (at t = 1), then the parabola
  // z = 8 - 2 (t - 3.3)^2 from t = 1.3 to 5.3, sampled unevenly; rule delta = 0.
  const std::vector<double> t{0.0, 0.5, 1.0, 1.3, 1.9, 2.6, 3.05, 3.6, 4.4, 5.3, 6.0};
  std::vector<double> b;
  for (double x : t) b.push_back(x < 1.2 ? (x == 0.5 ? 1.0 : 0.0) : std::max(0.0, 8.0 - 2.0 * (x - 3.3) * (x - 3.3)));
  const std::vector<double> p(t.size(), 0.0);
  const std::vector<LayerFlight> f = layer_flights(t, b, p, {0.0, 0.5, 0.0});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_DOUBLE_EQ(f[0].t_collision, 1.0);
  EXPECT_NEAR(f[0].t_next_collision, 5.3, 1e-12);
  EXPECT_NEAR(f[0].t_apogee, 3.3, 1e-12);
  EXPECT_NEAR(f[0].apogee_height, 8.0, 1e-12);
  EXPECT_NEAR(f[0].t_d, 2.3, 1e-12);
  EXPECT_NEAR(f[0].t_g, 2.0, 1e-12);
  EXPECT_NEAR(f[0].fall, 8.0, 1e-12);
}

TEST(LayerFlight, SummaryMeansAndSampleStandardDeviations) {
  std::vector<LayerFlight> f(3);
  const double td[] = {1.0, 2.0, 3.0}, tg[] = {3.0, 2.0, 1.0};
  for (int k = 0; k < 3; ++k) {
    f[k].t_collision = 10.0 * k;
    f[k].t_d = td[k];
    f[k].t_g = tg[k];
    f[k].t_apogee = f[k].t_collision + td[k];
    f[k].t_next_collision = f[k].t_apogee + tg[k];
    f[k].apogee_height = k;
    f[k].fall = 2.0 * k;
  }
  const FlightSummary s = summarize_flights(f, 2.0);
  EXPECT_EQ(s.flights, 3u);
  EXPECT_DOUBLE_EQ(s.td_mean, 1.0);
  EXPECT_DOUBLE_EQ(s.tg_mean, 1.0);
  EXPECT_DOUBLE_EQ(s.td_std, 0.5);  // sample std of {0.5, 1, 1.5}
  EXPECT_DOUBLE_EQ(s.tg_std, 0.5);
  EXPECT_DOUBLE_EQ(s.periods_between_collisions, 2.0);
  EXPECT_DOUBLE_EQ(s.periods_std, 0.0);
  EXPECT_DOUBLE_EQ(s.apogee_height, 1.0);
  EXPECT_DOUBLE_EQ(s.fall, 2.0);
  EXPECT_DOUBLE_EQ(s.td_minus_tg, 0.0);                     // (t_d - t_g) / T = -1, 0, 1
  EXPECT_DOUBLE_EQ(s.td_minus_tg_error, 1.0 / std::sqrt(3.0));  // sample std 1 over sqrt(3)
  const FlightSummary one = summarize_flights(std::span<const LayerFlight>(f.data(), 1), 2.0);
  EXPECT_DOUBLE_EQ(one.td_std, 0.0);
  EXPECT_DOUBLE_EQ(one.td_minus_tg, -1.0);
  EXPECT_DOUBLE_EQ(one.td_minus_tg_error, 0.0);
}

TEST(LayerFlight, BadInputIsRefused) {
  const std::vector<double> t{0, 1, 2}, b{0, 1, 0}, p{0, 0, 0}, short_p{0, 0};
  EXPECT_THROW(layer_flights(t, b, short_p), std::invalid_argument);
  EXPECT_THROW(layer_collisions(t, std::vector<double>{0, 1}, p), std::invalid_argument);
  EXPECT_THROW(layer_flights(std::vector<double>{0, 1, 1}, b, p), std::invalid_argument);
  EXPECT_THROW(layer_flights(std::vector<double>{0, 2, 1}, b, p), std::invalid_argument);
  EXPECT_THROW(layer_flights(t, std::vector<double>{0, std::nan(""), 0}, p), std::invalid_argument);
  EXPECT_THROW(layer_flights(t, b, p, {0.3, 0.25}), std::invalid_argument);
  EXPECT_THROW(layer_flights(t, b, p, {-0.1, 0.25}), std::invalid_argument);
  EXPECT_THROW(layer_flights(t, b, p, {0.05, 0.25, 0.06}), std::invalid_argument);  // rest gap above delta
  EXPECT_THROW(layer_flights(t, b, p, {0.05, 0.25, -0.01}), std::invalid_argument);
  EXPECT_THROW(layer_flights(t, b, p, {0.05, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  EXPECT_THROW(summarize_flights({}, 0.0), std::invalid_argument);
  EXPECT_THROW(summarize_flights({}, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace granular
