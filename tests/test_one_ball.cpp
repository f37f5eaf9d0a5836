// The one-ball model of the paper's heuristics (model/theory/one_ball.hpp),
// against answers found independently of it:
//   - closed forms: the take-off phase asin(1/Gamma) / (2 pi), the apogee of a
//     parabola, free fall from rest, and the marginal Gammas sqrt(1 + n^2 pi^2)
//     (a flight of exactly n cycles) and asin(1/Gamma) + sqrt(Gamma^2 - 1) = 3 pi / 2
//     (the apogee at the plate's lowest point), used here only as checks;
//   - a landing search written here: a fine scan of the plain (uncompensated) gap
//     and bisection, and the bouncing-ball reference (tests/reference/bouncing_ball,
//     e = 0), which shares no code with the model;
//   - a time-stepping integration of the same ball, with its own event location
//     (take-off and landing by bisection inside the step), for the period of the
//     motion.
// Units as in the model: phases in drive cycles, heights in A, velocities in
// A omega; where the reference needs dimensions, T = 1 and g = 1, so A = Gamma / (2 pi)^2.
//
// Published numbers (Bizon et al., Phys. Rev. Lett. 80, 57 (1998), "Transitions")
// appear beside the model's with the tolerance of the paper's own rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "model/theory/one_ball.hpp"
#include "reference/bouncing_ball.hpp"

namespace granular::theory {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * pi;

// ---- An independent landing search ----

// The gap written plainly, in absolute phase theta (radians), for a take-off at theta_s.
double plain_gap(double gamma, double theta_s, double theta) {
  const double d = theta - theta_s;
  return std::sin(theta_s) + std::cos(theta_s) * d - d * d / (2.0 * gamma) - std::sin(theta);
}

// Bisection of [lo, hi] (radians) with plain_gap(lo) > 0 >= plain_gap(hi), to the last bit.
double bisect_landing(double gamma, double theta_s, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (plain_gap(gamma, theta_s, mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The first landing (phase, cycles) after a take-off at phase phi_s: a scan in steps
// of 1e-5 cycles from 1e-4 cycles after take-off (the gap grows as delta^3 or delta^2
// there, so it is positive and well above rounding), then bisection.
double scanned_landing_phase(double gamma, double phi_s) {
  const double theta_s = two_pi * phi_s;
  const double step = two_pi * 1e-5;
  double lo = theta_s + two_pi * 1e-4;
  if (!(plain_gap(gamma, theta_s, lo) > 0.0)) throw std::runtime_error("scan: gap not positive after take-off");
  for (int i = 0; i < 2'000'000; ++i) {
    const double hi = lo + step;
    if (plain_gap(gamma, theta_s, hi) <= 0.0) return bisect_landing(gamma, theta_s, lo, hi) / two_pi;
    lo = hi;
  }
  throw std::runtime_error("scan: no landing");
}

// The reference bouncing ball (e = 0) with T = 1, g = 1: handed the ball a little after
// take-off (as tests/test_layer_flight.cpp does), where the gap is strictly positive.
double reference_landing_phase(double gamma, double phi_s) {
  const double omega = two_pi, amplitude = gamma / (omega * omega);
  const reference::BouncingBallParameters p{amplitude, omega, 1.0, 0.0, 1e-9};
  const double z0 = amplitude * std::sin(omega * phi_s), v0 = amplitude * omega * std::cos(omega * phi_s);
  const double s = 0.01;
  const reference::BallState start{phi_s + s, z0 + v0 * s - 0.5 * s * s, v0 - s};
  const auto result = reference::compute_bouncing_ball_impacts(p, start, 1);
  if (result.impacts.empty()) throw std::runtime_error("reference: no landing");
  return result.impacts.front().time;
}

// ---- An independent time stepping of the same ball ----

struct Stepped {
  std::vector<double> landings;  // phases, cycles
};

// The ball from rest on the plate at phase 0, stepped in drive phase by 2 pi / 4000;
// events located by bisection inside the step. On the plate it leaves when sin theta
// rises through 1/Gamma; a landing where sin theta > 1/Gamma leaves at once.
Stepped step_ball(double gamma, int cycles) {
  const double h = two_pi / 4000.0, k = 1.0 / gamma, end = two_pi * cycles;
  Stepped out;
  double theta = 0.0;
  bool flying = false;
  double theta_s = 0.0;
  while (theta < end) {
    const double next = theta + h;
    if (!flying) {
      if (std::sin(next) - k > 0.0) {
        double lo = theta, hi = next;  // sin - k <= 0 at lo, > 0 at hi
        for (int i = 0; i < 200 && lo < hi; ++i) {
          const double mid = 0.5 * (lo + hi);
          if (mid <= lo || mid >= hi) break;
          (std::sin(mid) - k > 0.0 ? hi : lo) = mid;
        }
        theta_s = hi;
        flying = true;
        theta = theta_s;
        continue;
      }
      theta = next;
      continue;
    }
    // Skip the first 1e-4 cycles of a flight: the gap starts at zero.
    const double lo = std::max(theta, theta_s + two_pi * 1e-4);
    const double hi = std::max(next, lo + 1e-9);
    if (plain_gap(gamma, theta_s, hi) <= 0.0) {
      const double landing = bisect_landing(gamma, theta_s, lo, hi);
      out.landings.push_back(landing / two_pi);
      if (std::sin(landing) - k > 0.0) {
        theta_s = landing;  // leaves at once, with the plate
      } else {
        flying = false;
      }
      theta = landing;
      continue;
    }
    theta = hi;
  }
  return out;
}

struct StepPeriod {
  int cycles = 0;
  int landings = 0;
};

// The least number m of landings after which the last landings repeat, n cycles on.
StepPeriod stepped_period(const Stepped& s, double tolerance) {
  const std::size_t tail = 24;
  for (int m = 1; m <= 8; ++m) {
    if (s.landings.size() < tail + static_cast<std::size_t>(m)) break;
    const std::size_t from = s.landings.size() - tail - static_cast<std::size_t>(m);
    const double n = std::round(s.landings[from + m] - s.landings[from]);
    bool repeats = n >= 1.0;
    for (std::size_t j = from; j + m < s.landings.size() && repeats; ++j)
      repeats = std::abs(s.landings[j + m] - s.landings[j] - n) < tolerance;
    if (repeats) return {static_cast<int>(n), m};
  }
  return {};
}

double fractional(double x) { return x - std::floor(x); }

// ---- Take-off ----

TEST(OneBallTakeoff, LeavesWherePlateAccelerationFallsBelowMinusG) {
  for (const double gamma : {1.0001, 1.2, 1.5, 2.0, 2.4674, 3.0, 4.0, 5.81, 7.0, 8.0, 100.0}) {
    const auto phi_0 = takeoff_phase(gamma);
    ASSERT_TRUE(phi_0.has_value()) << gamma;
    EXPECT_NEAR(*phi_0, std::asin(1.0 / gamma) / two_pi, 1e-16) << gamma;
    EXPECT_GE(*phi_0, 0.0);
    EXPECT_LT(*phi_0, 0.25);
    // The plate's acceleration there, in g: -Gamma sin(2 pi phi_0) = -1.
    EXPECT_NEAR(-gamma * std::sin(two_pi * *phi_0), -1.0, 1e-14) << gamma;
    EXPECT_TRUE(plate_leaves_ball(gamma, *phi_0));
    EXPECT_TRUE(plate_leaves_ball(gamma, *phi_0 + 1e-9));
    EXPECT_FALSE(plate_leaves_ball(gamma, *phi_0 - 1e-9));
    EXPECT_FALSE(plate_leaves_ball(gamma, 0.5 - *phi_0));  // acceleration rising back through -g
    // From rest anywhere, the next take-off is the next phi_0 + k, or at once inside the window.
    EXPECT_DOUBLE_EQ(*next_takeoff_phase(gamma, 0.0), *phi_0);
    EXPECT_DOUBLE_EQ(*next_takeoff_phase(gamma, 0.9), 1.0 + *phi_0);
    EXPECT_DOUBLE_EQ(*next_takeoff_phase(gamma, 2.0 + *phi_0), 2.0 + *phi_0);
    const double inside = 0.5 * (*phi_0 + 0.5 - *phi_0);
    EXPECT_DOUBLE_EQ(*next_takeoff_phase(gamma, 3.0 + inside), 3.0 + inside);
  }
}

TEST(OneBallTakeoff, NoTakeoffAtOrBelowGammaOne) {
  for (const double gamma : {0.0, 0.5, 0.999, 1.0}) {
    EXPECT_FALSE(takeoff_phase(gamma).has_value()) << gamma;
    EXPECT_FALSE(next_takeoff_phase(gamma, 0.3).has_value()) << gamma;
    EXPECT_FALSE(plate_leaves_ball(gamma, 0.25)) << gamma;
    EXPECT_THROW((void)ball_flight(gamma, 0.25), std::invalid_argument) << gamma;
    EXPECT_THROW((void)flight_from_rest(gamma), std::invalid_argument) << gamma;
    const OneBallResponse r = one_ball_response(gamma);
    EXPECT_FALSE(r.leaves_plate);
    EXPECT_EQ(r.period_cycles, 1);  // rides the plate
    EXPECT_TRUE(r.flights.empty());
  }
}

TEST(OneBallTakeoff, RejectsBadInput) {
  EXPECT_THROW((void)takeoff_phase(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)ball_flight(2.0, 0.45), std::invalid_argument);  // past 1/2 - phi_0 = 5/12: the plate holds the ball
  EXPECT_THROW((void)ball_flight(2.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)one_ball_response(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)td_minus_tg(2.0, 0), std::invalid_argument);
  EXPECT_THROW((void)fstar_where_fall_equals_depth(3.0, -1.0), std::invalid_argument);
}

// ---- Landing ----

TEST(OneBallLanding, AgreesWithScanAndBisectionTo1e12) {
  for (const double gamma : {1.05, 1.3, 1.7048, 2.0, 2.4674, 3.0, 3.5, 4.0, 4.8, 5.81, 6.0, 7.0, 8.0}) {
    const double phi_0 = *takeoff_phase(gamma);
    // From rest, and from take-offs inside the leave window (the ball leaving at once
    // after a landing there), including one with the plate already moving down.
    std::vector<double> starts{phi_0, phi_0 + 0.3 * (0.5 - 2.0 * phi_0), 2.0 + phi_0 + 0.7 * (0.5 - 2.0 * phi_0)};
    for (const double start : starts) {
      const double model = landing_phase(gamma, start);
      const double scanned = scanned_landing_phase(gamma, start - std::floor(start)) + std::floor(start);
      EXPECT_NEAR(model, scanned, 1e-12) << "Gamma " << gamma << " take-off " << start;
      EXPECT_GT(model, start);
    }
  }
}

TEST(OneBallLanding, AgreesWithBouncingBallReference) {
  for (const double gamma : {1.2, 2.0, 2.4674, 3.0, 3.3, 4.7, 5.5, 6.0, 6.3}) {
    const double phi_0 = *takeoff_phase(gamma);
    EXPECT_NEAR(landing_phase(gamma, phi_0), reference_landing_phase(gamma, phi_0), 1e-12) << gamma;
  }
}

TEST(OneBallLanding, FlightIdentities) {
  for (const double gamma : {1.1, 1.7, 2.5, 3.0, 3.6, 4.2, 5.0, 6.0, 7.3, 8.0}) {
    const double phi_0 = *takeoff_phase(gamma);
    for (const double start : {phi_0, phi_0 + 0.2 * (0.5 - 2.0 * phi_0), phi_0 + 0.9 * (0.5 - 2.0 * phi_0)}) {
      const BallFlight f = ball_flight(gamma, start);
      const double theta_s = two_pi * start;
      const double u_s = std::cos(theta_s), y_s = std::sin(theta_s);
      EXPECT_DOUBLE_EQ(f.takeoff_height, y_s);
      EXPECT_DOUBLE_EQ(f.takeoff_velocity, u_s);
      EXPECT_NEAR(f.flight_time, f.landing_phase - f.takeoff_phase, 1e-15);
      // The ball meets the plate at the landing: its parabola there equals the plate's height.
      const double d_l = two_pi * f.flight_time;
      EXPECT_NEAR(y_s + u_s * d_l - d_l * d_l / (2.0 * gamma), f.landing_height, 1e-12);
      EXPECT_NEAR(f.landing_height, std::sin(two_pi * f.landing_phase), 1e-12);
      // Impact velocity: ball u_s - delta / Gamma minus plate cos theta_L; never separating.
      const double ball_velocity = u_s - d_l / gamma;
      EXPECT_NEAR(f.impact_velocity, ball_velocity - std::cos(two_pi * f.landing_phase), 1e-12);
      EXPECT_LE(f.impact_velocity, 1e-12);
      // Energy: u_L^2 = u_s^2 - (2 / Gamma)(y_L - y_s), i.e. v^2 = v_s^2 - 2 g (z - z_s).
      EXPECT_NEAR(ball_velocity * ball_velocity, u_s * u_s - 2.0 / gamma * (f.landing_height - y_s), 1e-12);
      if (u_s > 0.0) {
        // Apogee at the vertex, v_s^2 / 2g above the take-off point: Gamma u_s^2 / 2 in A.
        EXPECT_NEAR(f.apogee_height - y_s, gamma * u_s * u_s / 2.0, 1e-12);
        EXPECT_NEAR(f.apogee_phase - f.takeoff_phase, gamma * u_s / two_pi, 1e-14);
        // Free fall from rest from apogee to landing: fall = g t_g^2 / 2 = (2 pi t_g)^2 / (2 Gamma) A.
        const double t_g = f.landing_phase - f.apogee_phase;
        EXPECT_NEAR(f.fall, std::pow(two_pi * t_g, 2) / (2.0 * gamma), 1e-11);
        // ... so f* where it equals H is t_g / sqrt(2) (t_g in T).
        EXPECT_NEAR(fstar_where_fall_equals_depth(gamma, f.fall), t_g / std::sqrt(2.0), 1e-12);
      } else {
        EXPECT_DOUBLE_EQ(f.apogee_phase, f.takeoff_phase);  // leaves moving down: highest at take-off
      }
      EXPECT_NEAR(f.apogee_above_plate, f.apogee_height - std::sin(two_pi * f.apogee_phase), 1e-14);
      EXPECT_NEAR(f.fall, f.apogee_height - f.landing_height, 1e-15);
      EXPECT_EQ(f.sticks, !plate_leaves_ball(gamma, f.landing_phase));
    }
  }
}

TEST(OneBallLanding, PaperFallsGiveThePaperFrequencies) {
  // g T^2 / 8 and g T^2 / 2 in units of A are pi^2 / (2 Gamma) and 2 pi^2 / Gamma.
  for (const double gamma : {2.0, 3.0, 6.0}) {
    EXPECT_NEAR(fstar_where_fall_equals_depth(gamma, pi * pi / (2.0 * gamma)), 1.0 / std::sqrt(8.0), 1e-15);
    EXPECT_NEAR(fstar_where_fall_equals_depth(gamma, 2.0 * pi * pi / gamma), 1.0 / std::sqrt(2.0), 1e-15);
  }
}

// ---- The sequence of flights and its period ----

TEST(OneBallResponse, PeriodAgreesWithTimeStepping) {
  struct Case {
    double gamma;
    int cycles, flights;
  };
  // Period 1 (sticking, and non-sticking at 3.5), the period-doubled f/2 orbit (4.0),
  // one flight every two cycles (5.0, 6.0), and its doubling (6.8).
  for (const Case c : {Case{1.5, 1, 1}, Case{2.5, 1, 1}, Case{3.0, 1, 1}, Case{3.5, 1, 1}, Case{4.0, 2, 2},
                       Case{5.0, 2, 1}, Case{6.0, 2, 1}, Case{6.8, 4, 2}}) {
    const Stepped s = step_ball(c.gamma, 400);
    const StepPeriod p = stepped_period(s, 1e-8);
    EXPECT_EQ(p.cycles, c.cycles) << "stepping, Gamma " << c.gamma;
    EXPECT_EQ(p.landings, c.flights) << "stepping, Gamma " << c.gamma;

    const OneBallResponse r = one_ball_response(c.gamma);
    EXPECT_TRUE(r.leaves_plate);
    EXPECT_EQ(r.period_cycles, p.cycles) << "Gamma " << c.gamma;
    ASSERT_EQ(r.flights.size(), static_cast<std::size_t>(p.landings)) << "Gamma " << c.gamma;
    // Each landing of the orbit is one of the stepped landings (mod 1), to 1e-9.
    for (const ResponseFlight& f : r.flights) {
      double nearest = 1.0;
      for (std::size_t j = s.landings.size() - 8; j < s.landings.size(); ++j) {
        const double d = fractional(f.flight.landing_phase) - fractional(s.landings[j]);
        nearest = std::min(nearest, std::abs(d - std::round(d)));
      }
      EXPECT_LT(nearest, 1e-9) << "Gamma " << c.gamma;
    }
    // t_d + t_g spans the cycles between landings; together the period.
    double total = 0.0;
    for (const ResponseFlight& f : r.flights) total += f.t_d + f.t_g;
    EXPECT_NEAR(total, static_cast<double>(r.period_cycles), 1e-9) << "Gamma " << c.gamma;
  }
}

TEST(OneBallResponse, OrbitStartsWithTheFlightFromRest) {
  for (const double gamma : {2.0, 4.0, 5.0, 6.8}) {
    const OneBallResponse r = one_ball_response(gamma);
    ASSERT_FALSE(r.flights.empty());
    const BallFlight& first = r.flights.front().flight;
    EXPECT_NEAR(first.takeoff_phase, *takeoff_phase(gamma), 1e-12) << gamma;
  }
}

TEST(OneBallResponse, NonStickingPeriodOneIsSymmetric) {
  // Between sqrt(1 + pi^2) and the period doubling the ball never sticks: each flight
  // lasts one cycle between equal plate heights, so its apogee is halfway.
  for (const double gamma : {3.35, 3.5, 3.65}) {
    const OneBallResponse r = one_ball_response(gamma);
    ASSERT_EQ(r.period_cycles, 1);
    ASSERT_EQ(r.flights.size(), 1u);
    EXPECT_FALSE(r.flights[0].flight.sticks);
    EXPECT_NEAR(r.flights[0].flight.flight_time, 1.0, 1e-10);
    EXPECT_NEAR(r.flights[0].t_d, 0.5, 1e-10);
    EXPECT_NEAR(r.flights[0].t_g, 0.5, 1e-10);
  }
}

TEST(OneBallResponse, ChaosHasNoPeriod) {
  // Gamma = 7.44 lies between orbits of 13 cycles (7.43) and 3 cycles (7.45): no
  // repeat of up to 64 flights within the cap (chaos, or a longer period), and none
  // of up to 8 landings in the stepped ball; the last flights are kept.
  const OneBallResponse r = one_ball_response(7.44);
  EXPECT_EQ(r.period_cycles, 0);
  EXPECT_EQ(r.flights.size(), ResponseOptions{}.chaotic_flights_kept);
  const Stepped s = step_ball(7.44, 400);
  EXPECT_EQ(stepped_period(s, 1e-8).cycles, 0);
}

// ---- The marginal trajectories ----

TEST(OneBallMarginal, GammaCIsWhereTdEqualsTg) {
  const MarginalTrajectory m = marginal_gamma_c();
  const double phi_0 = *takeoff_phase(m.root.gamma);
  // The definition: t_d = t_g on the period-1 orbit (the paper's marginal criterion).
  EXPECT_EQ(m.orbit_cycles, 1);
  EXPECT_NEAR(td_minus_tg(m.root.gamma, 1), 0.0, 1e-10);
  EXPECT_NEAR(m.t_d, 0.5, 1e-10);
  EXPECT_NEAR(m.t_g, 0.5, 1e-10);
  // Its form: the flight from rest lasts exactly one cycle, apogee halfway.
  EXPECT_NEAR(m.flight.landing_phase, 1.0 + phi_0, 1e-12);
  EXPECT_NEAR(m.flight.apogee_phase, 0.5 + phi_0, 1e-12);
  // Closed form: Gamma u_s = pi with u_s = sqrt(1 - 1/Gamma^2), i.e. Gamma^2 = 1 + pi^2.
  EXPECT_NEAR(m.root.gamma, std::sqrt(1.0 + pi * pi), 1e-12);
  // Just below it t_d > t_g (patterns decay), and the fall over T/2 is the paper's g T^2 / 8.
  EXPECT_GT(td_minus_tg(m.root.gamma - 0.3, 1), 0.0);
  EXPECT_NEAR(m.flight.fall, pi * pi / (2.0 * m.root.gamma), 1e-10);
  // Not the paper's Gamma_c = pi^2/4 ~ 2.47 (Bizon et al. 1998): the model's apogee
  // is never at the plate's top (next test), so its fall over T/2 is not 2A.
  EXPECT_GT(m.root.gamma - pi * pi / 4.0, 0.8);
}

TEST(OneBallMarginal, LandingAtThePlateMinimum) {
  const MarginalTrajectory m = marginal_landing_at_plate_minimum();
  EXPECT_EQ(m.orbit_cycles, 1);
  EXPECT_NEAR(fractional(m.flight.landing_phase), 0.75, 1e-10);
  EXPECT_NEAR(m.flight.landing_height, -1.0, 1e-10);
  // The independent search lands there too.
  EXPECT_NEAR(scanned_landing_phase(m.root.gamma, *takeoff_phase(m.root.gamma)), 0.75, 1e-10);
  // Here t_d > t_g: the apogee is late (phase 0.32, not 1/4).
  EXPECT_GT(m.t_d, m.t_g);
  EXPECT_GT(m.flight.apogee_phase, 0.25 + 0.05);
}

TEST(OneBallMarginal, ApogeeNeverAtThePlateTop) {
  // The second half of the paper's Gamma_c picture (apogee at the plate's highest
  // point) is never met: phi_a = (asin(1/Gamma) + sqrt(Gamma^2 - 1)) / (2 pi) > 1/4
  // and increasing for Gamma > 1.
  double previous = 0.25;
  for (double gamma = 1.001; gamma < 3.7; gamma += 0.01) {
    const BallFlight f = flight_from_rest(gamma);
    EXPECT_GT(f.apogee_phase, previous) << gamma;
    EXPECT_NEAR(f.apogee_phase, (std::asin(1.0 / gamma) + std::sqrt(gamma * gamma - 1.0)) / two_pi, 1e-14);
    previous = f.apogee_phase;
  }
}

TEST(OneBallMarginal, GammaC2IsWhereTheApogeeMeetsThePlateMinimum) {
  const MarginalTrajectory m = marginal_gamma_c2();
  // The definition: apogee at phase 3/4, on an orbit of period 2.
  EXPECT_NEAR(m.flight.apogee_phase, 0.75, 1e-10);
  EXPECT_NEAR(std::sin(two_pi * m.flight.apogee_phase), -1.0, 1e-10);
  EXPECT_EQ(m.orbit_cycles, 2);
  EXPECT_EQ(one_ball_response(m.root.gamma + 1e-6).period_cycles, 2);
  EXPECT_EQ(one_ball_response(m.root.gamma + 1e-6).flights.size(), 1u);
  // Closed form: theta_0 + sqrt(Gamma^2 - 1) = 3 pi / 2; apogee (Gamma^2 + 1) / (2 Gamma) A
  // above mid-stroke, so one A more above the plate at its lowest.
  const double g = m.root.gamma;
  EXPECT_NEAR(std::asin(1.0 / g) + std::sqrt(g * g - 1.0), 1.5 * pi, 1e-12);
  EXPECT_NEAR(m.flight.apogee_height, (g * g + 1.0) / (2.0 * g), 1e-12);
  EXPECT_NEAR(m.flight.apogee_above_plate, m.flight.apogee_height + 1.0, 1e-12);
  // By symmetry it lands back at its take-off height as the leave window closes
  // (phase 3/2 - phi_0), grazing; earlier apogees land inside the window.
  EXPECT_NEAR(m.flight.landing_phase, 1.5 - *takeoff_phase(g), 1e-6);
  EXPECT_NE(one_ball_response(g - 0.01).flights.size(), 1u);
  // Bizon et al. (1998): "the bottom of the layer reaches a height of about 3.4A";
  // given to two figures, +-0.05 A.
  EXPECT_NEAR(m.flight.apogee_above_plate, 3.4, 0.05);
  // Their Gamma_c2 = (2 pi)^2 / (2 h / A) ~ 5.81 with the model's h: within the
  // +-0.05 A of h carried through (+-0.09). The model's own root is far lower,
  // because it falls 0.72 T from apogee, not T.
  EXPECT_NEAR(4.0 * pi * pi / (2.0 * m.flight.apogee_above_plate), 4.0 * pi * pi / 6.8, 0.09);
  EXPECT_NEAR(m.t_g, 0.75 - *takeoff_phase(g), 1e-6);
}

TEST(OneBallMarginal, SquareStripeFrequencies) {
  // Bizon et al. (1998): f*_ss = 1/sqrt(8) ~ 0.35 and f*_ss2 = 1/sqrt(2) ~ 0.71, printed
  // to two decimals: +-0.005. The model's fall from apogee to landing, set equal to H,
  // at Gamma = 3 (period 1) and Gamma = 6 (one flight in two cycles).
  const OneBallResponse at3 = one_ball_response(3.0), at6 = one_ball_response(6.0);
  ASSERT_EQ(at3.period_cycles, 1);
  ASSERT_EQ(at6.period_cycles, 2);
  ASSERT_EQ(at3.flights.size(), 1u);
  ASSERT_EQ(at6.flights.size(), 1u);
  const double fss = fstar_where_fall_equals_depth(3.0, at3.flights[0].flight.fall);
  const double fss2 = fstar_where_fall_equals_depth(6.0, at6.flights[0].flight.fall);
  EXPECT_NEAR(fss, 1.0 / std::sqrt(8.0), 0.005);
  EXPECT_NEAR(fss2, 1.0 / std::sqrt(2.0), 0.005);
  EXPECT_NEAR(fss, at3.flights[0].t_g / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(fss2, at6.flights[0].t_g / std::sqrt(2.0), 1e-12);
}

TEST(OneBallMarginal, RootFinderRejectsABracketWithoutSignChange) {
  EXPECT_FALSE(find_gamma_root([](double g) { return g * g + 1.0; }, 1.0, 2.0, 0.1).has_value());
  const auto root = find_gamma_root([](double g) { return g - 1.2345678901234; }, 1.0, 2.0, 0.01);
  ASSERT_TRUE(root.has_value());
  EXPECT_NEAR(root->gamma, 1.2345678901234, 1e-13);
  EXPECT_THROW((void)find_gamma_root([](double g) { return g; }, 2.0, 1.0, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace granular::theory
