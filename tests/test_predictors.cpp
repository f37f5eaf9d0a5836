// Oracle tests of the prediction kernels: pairs (pair_prediction.hpp), side
// walls and lid (wall_prediction.hpp), the vibrating plate (plate_prediction.hpp)
// and the cell grid (cell_grid.hpp), against hand-placed answers and brute force.
//
// The brute force (FirstRootOracle) finds the first tau in [0, T] at which a
// function f with |f''| <= M is <= 0, given f(0) > 0. It evaluates f in long
// double and proves intervals free of roots with the interpolation bound
//   f(t) >= min(f(a), f(b)) - M (b - a)^2 / 8   on [a, b]
// (valid also for a minimum of several such functions), subdividing every
// interval it cannot clear, left half first, down to a width of a few ulps of
// a double. So no root pair can hide between samples, and the answer is the
// first root to that width, independently of the predictors' formulas.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "model/engine/cell_grid.hpp"
#include "model/engine/drive.hpp"
#include "model/engine/pair_prediction.hpp"
#include "model/engine/plate_prediction.hpp"
#include "model/engine/plate_reach.hpp"
#include "model/engine/units.hpp"
#include "model/engine/wall_prediction.hpp"
#include "support.hpp"

namespace granular {
namespace {

using ld = long double;
constexpr double inf = std::numeric_limits<double>::infinity();

struct OracleRoot {
  bool found = false;
  ld time = 0;  // the first point found with f <= 0 (right end of a width-resolution bracket)
};

template <class F>
class FirstRootOracle {
 public:
  FirstRootOracle(F f, ld curvature_bound) : f_(f), m_(curvature_bound * (1 + 1e-12L)) {}

  OracleRoot first_root(ld horizon, ld grid = 1e-2L) {
    OracleRoot r;
    ld ta = 0, fa = f_(ta);
    if (fa <= 0) return {true, 0};
    for (long i = 1; ta < horizon; ++i) {
      const ld tb = std::min<ld>(i * grid, horizon);
      const ld fb = f_(tb);
      if (find(ta, fa, tb, fb, r.time)) {
        r.found = true;
        return r;
      }
      ta = tb;
      fa = fb;
    }
    return r;
  }

 private:
  // First point with f <= 0 in (ta, tb], given f(ta) > 0.
  bool find(ld ta, ld fa, ld tb, ld fb, ld& out) {
    const ld h = tb - ta;
    if (fb > 0 && std::min(fa, fb) > m_ * h * h / 8) return false;
    if (h <= 2e-16L * std::max<ld>(1, std::fabs(tb))) {
      if (fb <= 0) {
        out = tb;
        return true;
      }
      return false;
    }
    const ld tm = ta + h / 2, fm = f_(tm);
    if (find(ta, fa, tm, fm, out)) return true;
    if (fm <= 0) {
      out = tm;
      return true;
    }
    return find(tm, fm, tb, fb, out);
  }

  F f_;
  ld m_;
};

template <class F>
FirstRootOracle<F> oracle(F f, ld m) {
  return FirstRootOracle<F>(f, m);
}

// Failures recorded so far in the running test (to stop after a few).
int failure_count() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
}

// Draws are made one statement at a time (support.hpp, draw3): f() * g() would
// leave the order of the two draws to the compiler.
using granular::testing::draw3;

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v;
  do v = draw3([&] { return g(rng); });
  while (v.norm() < 1e-3);
  return v.normalized();
}

// ======================================================================= pairs

TEST(PredictPair, HeadOnAtKnownDistanceGivesExactTime) {
  EXPECT_EQ(predict_pair(Vec3(3, 0, 0), Vec3(-2, 0, 0), 1.0), 1.0);  // c = 8, b = -6, disc = 4
  EXPECT_EQ(predict_pair(Vec3(0, 0, -5), Vec3(0, 0, 0.5), 1.0), 8.0);
  // Off-axis: |(3, 0.6, 0) + (-1, 0, 0) t| = 1 at t = 3 - 0.8.
  EXPECT_NEAR(predict_pair(Vec3(3, 0.6, 0), Vec3(-1, 0, 0), 1.0), 2.2, 1e-15);
}

TEST(PredictPair, RecedingOrMissingPairsNeverTouch) {
  EXPECT_EQ(predict_pair(Vec3(3, 0, 0), Vec3(2, 0, 0), 1.0), inf);
  EXPECT_EQ(predict_pair(Vec3(3, 0, 0), Vec3(0, 1, 0), 1.0), inf);   // b = 0
  EXPECT_EQ(predict_pair(Vec3(3, 2, 0), Vec3(-1, 0, 0), 1.0), inf);  // passes at distance 2
  EXPECT_EQ(predict_pair(Vec3(3, 1.0000001, 0), Vec3(-1, 0, 0), 1.0), inf);
  EXPECT_EQ(predict_pair(Vec3(3, 0, 0), Vec3(0, 0, 0), 1.0), inf);
}

TEST(PredictPair, OverlappingPairCollidesAtOnceIfApproachingElseNever) {
  const double sigma = 1.0;
  const Vec3 dr(sigma - 1e-12, 0, 0);
  EXPECT_EQ(predict_pair(dr, Vec3(-1e-3, 0, 0), sigma), 0.0);
  EXPECT_EQ(predict_pair(dr, Vec3(1e-3, 0, 0), sigma), inf);
  EXPECT_EQ(predict_pair(dr, Vec3(0, 1, 0), sigma), inf);
  // Exactly touching and approaching: now.
  EXPECT_EQ(predict_pair(Vec3(0, 0, 1), Vec3(0, 0.5, -1), 1.0), 0.0);
}

// Never late, in the sense the engine relies on. A late prediction shows as an
// overlap at the predicted time. The engine absorbs an overlap of round-off
// size: a pair found inside each other collides at once if approaching and is
// left alone if separating (pair_prediction.hpp), a pair event is applied at its
// time whatever the gap, and the hard-case tests allow 1e-9 D. So the contract is
// on the gap g(tau) = |dr + dv tau|^2 - sigma^2 at the predicted tau: g(tau) >= -E,
// E the rounding of predict_pair's own arithmetic. A bound on the time itself
// cannot be promised: near a graze g'(tau) = -2 sqrt(b^2 - |dv|^2 c) -> 0, and a
// gap error E moves the root by E / |g'(tau)|, any number of ulps of tau (pair
// 3965 of this loop: 1.6e-14 of its time late, at g' = -0.03, with an overlap
// of 8e-16 D; it failed the former bound of 1e-14 of the time under clang 14,
// the one compiler that drew it before the draws were sequenced, draw3).
// E, with u = 2^-53, to first order in u. predict_pair's tau is the exact first
// root of a nearby quadratic c' + 2 b' t + a t^2 times (1 + theta):
//   |c' - c| <= 3u |dr|^2 + u sigma^2 + u |c| <= 4u |dr|^2 + 2u sigma^2;
//   |b' - b| <= 3u |dr||dv| (a dot product of three terms);
//   a = |dv|^2 (1 +- 3u) - Delta / c', Delta <= 3u b^2 the discriminant's
//     rounding written into the t^2 coefficient, which at t = tau <= c / |b|
//     shifts the quadratic by <= 3u |b| tau;
//   |theta| <= 3u (square root, sum, quotient), which by convexity lowers the
//     quadratic by <= |g'(tau)| 3u tau <= 6u |b| tau.
// So -g(tau) <= u (4 |dr|^2 + 2 sigma^2 + 15 |dr||dv| tau + 3 |dv|^2 tau^2)
// <= 8u S, S = (|dr| + |dv| tau)^2 + sigma^2, the factor 8 leaving room for the
// second-order terms and this test's long-double g (error ~2^-64 S). As a depth,
// -g / (|dr + dv tau| + sigma) ~ -g / (2 sigma): 2e-14 D for pair 3965.
TEST(PredictPair, AgreesWithBruteForceOnRandomPairsAndIsNeverLate) {
  std::mt19937_64 rng(31415);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  int hits = 0, misses = 0;
  double worst_error = 0, worst_late = -inf, worst_overlap = -inf;
  for (int i = 0; i < 10000; ++i) {
    const double sigma = 0.5 * ((0.99 + 0.02 * unit(rng)) + (0.99 + 0.02 * unit(rng)));
    // Half aimed roughly at each other (many hits), half random directions.
    const double distance = sigma * (1.0 + 1e-6 + 4.0 * unit(rng));
    const Vec3 dr = distance * random_unit(rng);
    const double speed = 2.0 * unit(rng);
    Vec3 dv = speed * random_unit(rng);
    if (i % 2 == 0) {
      const double approach = 0.1 + 2.0 * unit(rng), scatter = 0.7 * unit(rng);
      dv = -dr.normalized() * approach + scatter * random_unit(rng);
    }
    const double tau = predict_pair(dr, dv, sigma);

    const ld b = ld(dr.x()) * dv.x() + ld(dr.y()) * dv.y() + ld(dr.z()) * dv.z();
    const ld v2 = ld(dv.x()) * dv.x() + ld(dv.y()) * dv.y() + ld(dv.z()) * dv.z();
    const ld closest = v2 > 0 ? std::max<ld>(0, -b / v2) : 0;
    auto f = [&](ld t) {
      const ld x = dr.x() + dv.x() * t, y = dr.y() + dv.y() * t, z = dr.z() + dv.z() * t;
      return x * x + y * y + z * z - ld(sigma) * sigma;
    };
    const OracleRoot truth = oracle(f, 2 * v2).first_root(closest + 1, 1e-2L);
    if (!truth.found) {
      ++misses;
      EXPECT_EQ(tau, inf) << "pair " << i << ": predicted " << tau << ", brute force: no contact";
      continue;
    }
    ++hits;
    ASSERT_TRUE(std::isfinite(tau)) << "pair " << i << ": missed a contact at " << double(truth.time);
    const double err = std::abs(tau - double(truth.time));
    worst_error = std::max(worst_error, err);
    worst_late = std::max(worst_late, (tau - double(truth.time)) / std::max(1.0, double(truth.time)));
    EXPECT_LE(err, 1e-9) << "pair " << i;
    // Never late: the overlap at tau is within the rounding of the prediction (above).
    const double reach = dr.norm() + dv.norm() * tau;
    const double bound = 8.0 * u * (reach * reach + sigma * sigma);
    const ld gap = f(tau);
    worst_overlap = std::max(worst_overlap, double(-gap) / bound);
    EXPECT_GE(gap, -bound) << "pair " << i << ": tau " << tau << ", first root " << double(truth.time)
                           << ", g'(root) " << double(2 * (b + v2 * truth.time));
  }
  std::printf("pairs: %d hits, %d misses, worst |dt| %.2e, worst lateness (relative) %.2e, "
              "worst overlap %.2f of its bound\n",
              hits, misses, worst_error, worst_late, worst_overlap);
  EXPECT_GT(hits, 3000);
  EXPECT_GT(misses, 1000);
}

// ================================================================ walls and lid

TEST(PredictSideWall, HandCases) {
  EXPECT_EQ(predict_side_wall(2.0, 0.5), 4.0);
  EXPECT_EQ(predict_side_wall(0.0, 0.5), 0.0);
  EXPECT_EQ(predict_side_wall(-1e-12, 0.5), 0.0);  // a hair past, approaching: now
  EXPECT_EQ(predict_side_wall(-1e-12, -0.5), inf);  // a hair past, leaving: never
  EXPECT_EQ(predict_side_wall(2.0, 0.0), inf);
  EXPECT_EQ(predict_side_wall(2.0, -1.0), inf);
}

TEST(PredictLid, HandCases) {
  // Lid at 10, sphere of radius 0.5 at 5: gap 4.5.
  EXPECT_EQ(predict_lid(10.0, 5.0, 5.0, 0.5), 1.0);  // 5 + 5 - 1/2 = 9.5
  EXPECT_EQ(predict_lid(10.0, 5.0, 3.0, 0.5), 3.0);  // apex exactly at the lid
  EXPECT_EQ(predict_lid(10.0, 5.0, 2.9, 0.5), inf);  // apex below
  EXPECT_EQ(predict_lid(10.0, 5.0, -1.0, 0.5), inf);
  EXPECT_EQ(predict_lid(10.0, 5.0, 0.0, 0.5), inf);
  EXPECT_EQ(predict_lid(10.0, 9.5 + 1e-12, 0.1, 0.5), 0.0);
  EXPECT_EQ(predict_lid(10.0, 9.5 + 1e-12, -0.1, 0.5), inf);
}

TEST(PredictLid, AgreesWithBruteForceOnRandomParabolas) {
  std::mt19937_64 rng(2718);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int hits = 0, misses = 0;
  for (int i = 0; i < 10000; ++i) {
    const double radius = 0.495 + 0.01 * unit(rng);
    const double z = 10.0 * unit(rng), lid = z + radius + 1e-9 + 5.0 * unit(rng);
    const double vz = -2.0 + 6.0 * unit(rng);
    const double tau = predict_lid(lid, z, vz, radius);
    auto f = [&](ld t) { return ld(lid) - radius - (z + vz * t - t * t / 2); };
    const OracleRoot truth = oracle(f, 1.0L).first_root(std::max(0.0, vz) + 1.0);
    if (!truth.found) {
      ++misses;
      EXPECT_EQ(tau, inf) << "parabola " << i;
      continue;
    }
    ++hits;
    ASSERT_TRUE(std::isfinite(tau)) << "parabola " << i << ": missed " << double(truth.time);
    EXPECT_NEAR(tau, double(truth.time), 1e-9) << "parabola " << i;
    EXPECT_LE(tau, double(truth.time) + 1e-14 * std::max(1.0, double(truth.time))) << "parabola " << i;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
}

// ======================================================================= plate

TEST(PredictPlate, FallOntoPlateAtRestIsExact) {
  const PlateDrive still{0.0, 0.0};
  // Dropped from gap 2 at rest: tau = 2.
  const PlatePrediction p = predict_plate(0.0, 2.5, 0.0, 0.5, still, inf);
  ASSERT_TRUE(p.contact);
  EXPECT_NEAR(p.time, 2.0, 1e-12);
  // Thrown up at 1 from gap 1.5: 1.5 + tau - tau^2/2 = 0 at tau = 1 + 2 = 3.
  const PlatePrediction q = predict_plate(0.0, 2.0, 1.0, 0.5, still, inf);
  ASSERT_TRUE(q.contact);
  EXPECT_NEAR(q.time, 3.0, 1e-12);
  // The horizon: nothing before tau = 2.5.
  const PlatePrediction r = predict_plate(0.0, 2.0, 1.0, 0.5, still, 2.5);
  EXPECT_FALSE(r.contact);
  EXPECT_GT(r.time, 2.5);
}

TEST(PredictPlate, PlateGapMatchesItsDefinition) {
  const PlateDrive drive = PlateDrive::from_gamma_frequency(3.0, 0.4);
  EXPECT_NEAR(drive.gamma(), 3.0, 1e-14);
  const double t0 = 1.3, z = 2.0, vz = 0.7, r = 0.5, tau = 0.37;
  const PlateGap g = plate_gap(t0, z, vz, r, drive, tau);
  EXPECT_NEAR(g.gap, z + vz * tau - 0.5 * tau * tau - r - drive.amplitude * std::sin(drive.omega * (t0 + tau)),
              1e-15);
  EXPECT_NEAR(g.rate, vz - tau - drive.amplitude * drive.omega * std::cos(drive.omega * (t0 + tau)), 1e-15);
}

enum class PlateCase { generic, resting, late_resting, grazing };

struct PlateState {
  double t0, z, vz, radius;
  PlateDrive drive;
  double graze_tau = -1;  // the constructed minimum, if any
  double graze_gap = 0;
};

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
  return std::exp(u(rng));
}

ld plate_gap_ld(const PlateState& s, ld tau);

PlateState random_plate_state_once(std::mt19937_64& rng, PlateCase kind) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PlateState s;
  s.radius = 0.495 + 0.01 * unit(rng);
  const double gamma = kind == PlateCase::grazing ? 1.2 + 6.8 * unit(rng) : 8.0 * unit(rng);
  const double f = 0.05 + 0.95 * unit(rng);
  s.drive = PlateDrive::from_gamma_frequency(gamma, f);
  const double period = 1.0 / f;
  s.t0 = kind == PlateCase::late_resting ? 1e4 + 9e4 * unit(rng) : 200.0 * unit(rng);
  const double plate_z = s.drive.height(s.t0), plate_v = s.drive.velocity(s.t0);
  switch (kind) {
    case PlateCase::generic:
      s.z = plate_z + s.radius + log_uniform(rng, 1e-6, 10.0);
      s.vz = plate_v + (-5.0 + 10.0 * unit(rng));
      break;
    case PlateCase::resting:
    case PlateCase::late_resting: {
      // Just above the plate, moving relative to it at 1e-9 .. 1e-6 either way.
      s.z = plate_z + s.radius + log_uniform(rng, 1e-13, 1e-8);
      const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
      s.vz = plate_v + sign * log_uniform(rng, 1e-9, 1e-6);
      break;
    }
    case PlateCase::grazing: {
      // h has a minimum at tau_m: h(tau_m) = h_min, h'(tau_m) = 0, h''(tau_m) > 0,
      // which needs the plate decelerating faster than g: sin(omega t_m) > 1/Gamma.
      const double s_min = 1.0 / gamma;
      // Down to a curvature h'' = Gamma sine - 1 of 1e-6 (Gamma - 1): the slowest grazes.
      const double sine = s_min + (1.0 - s_min) * log_uniform(rng, 1e-6, 1.0);
      const double phase = unit(rng) < 0.5 ? std::asin(sine) : pi - std::asin(sine);
      const double tm = (phase + 2.0 * pi * std::floor(4.0 * unit(rng))) / s.drive.omega + period * 2.0;
      const double tau_m = period * (0.002 + 0.1 * unit(rng));
      const double h_min = unit(rng) < 0.6 ? log_uniform(rng, 1e-10, 1e-6) : -log_uniform(rng, 1e-11, 1e-8);
      s.t0 = tm - tau_m;
      const double zm = s.drive.height(tm) + s.radius + h_min, vm = s.drive.velocity(tm);
      s.vz = vm + gravity * tau_m;
      s.z = zm - s.vz * tau_m + 0.5 * gravity * tau_m * tau_m;
      s.graze_tau = tau_m;
      s.graze_gap = h_min;
      break;
    }
  }
  return s;
}

ld plate_gap_ld(const PlateState& s, ld tau) {
  return ld(s.z) + (ld(s.vz) - tau / 2) * tau - s.radius -
         ld(s.drive.amplitude) * std::sin(ld(s.drive.omega) * (ld(s.t0) + tau));
}

// States start above the plate (a constructed graze may cross it earlier when
// traced back; such a state is drawn again).
PlateState random_plate_state(std::mt19937_64& rng, PlateCase kind) {
  for (;;) {
    const PlateState s = random_plate_state_once(rng, kind);
    if (plate_gap_ld(s, 0) > 0) return s;
  }
}

// The round-off of the gap as a double evaluates it at t0 + tau: a few ulps of
// its largest terms, the plate's phase omega (t0 + tau) carrying ulp(t0 + tau).
double gap_round_off(const PlateState& s, double tau) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double a = s.drive.amplitude;
  return 4.0 * eps *
         (std::abs(s.z) + std::abs(s.vz) * tau + 0.5 * tau * tau + s.radius + a +
          a * s.drive.omega * (std::abs(s.t0) + tau));
}

// What the caller does: re-predict where the step budget ran out.
struct PlateAnswer {
  PlatePrediction p;
  int restarts = 0;
};

PlateAnswer predict_plate_with_restarts(const PlateState& s, double horizon) {
  PlateAnswer a;
  double t0 = s.t0, z = s.z, vz = s.vz, elapsed = 0.0;
  for (;;) {
    const PlatePrediction p = predict_plate(t0, z, vz, s.radius, s.drive, horizon - elapsed);
    if (p.contact || !std::isfinite(p.time) || a.restarts >= 1000) {
      a.p = {elapsed + p.time, p.contact};
      return a;
    }
    ++a.restarts;
    elapsed += p.time;
    z = z + (vz - 0.5 * gravity * p.time) * p.time;
    vz = vz - gravity * p.time;
    t0 = s.t0 + elapsed;
  }
}

void check_plate_kind(PlateCase kind, int count, std::uint64_t seed, const char* name) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int restarts = 0, at_graze = 0, past_graze = 0, cut_by_horizon = 0, within_tolerance = 0;
  double worst_dt = 0, worst_below = 0, worst_round_off = 0;
  int after_root = 0, missed_within_round_off = 0;
  int failures = 0;
  for (int i = 0; i < count && failures < 10; ++i) {
    const PlateState s = random_plate_state(rng, kind);
    const double m = gravity * (1.0 + s.drive.gamma());
    // By tau_bound the centre is below R - A: the gap is <= 0 whatever the phase.
    const double drop = s.z - s.radius + s.drive.amplitude;
    const double tau_bound = s.vz + std::sqrt(s.vz * s.vz + 2.0 * gravity * drop) + 1e-6;
    auto f = [&](ld t) { return plate_gap_ld(s, t); };
    const OracleRoot truth = oracle(f, m).first_root(tau_bound, 1e-2L);
    ASSERT_TRUE(truth.found) << name << " " << i;
    const double tstar = double(truth.time);

    double horizon = inf;
    const double pick = unit(rng);
    if (pick < 0.3) horizon = tstar * (0.5 + unit(rng));
    else if (pick < 0.5) horizon = tau_bound * unit(rng);
    const PlateAnswer a = predict_plate_with_restarts(s, horizon);
    restarts += a.restarts;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  " [t0 %.17g z %.17g vz %.17g R %.17g A %.17g w %.17g horizon %.17g] true root %.17g",
                  s.t0, s.z, s.vz, s.radius, s.drive.amplitude, s.drive.omega, horizon, tstar);
    const std::string state = buf;
    const int before = failure_count();

    // The gap as a double is known to +-delta only (round-off, growing with t0);
    // a verdict within delta of the truth cannot be wrong.
    const double delta = gap_round_off(s, tau_bound);
    worst_round_off = std::max(worst_round_off, delta);
    if (tstar > horizon) {
      ++cut_by_horizon;
      if (a.p.contact) {
        // Only acceptable for a touch within the contact tolerance before the horizon.
        EXPECT_LE(a.p.time, horizon) << name << " " << i << state;
        EXPECT_LE(double(plate_gap_ld(s, a.p.time)), plate_contact_tolerance + delta)
            << name << " " << i << ": contact " << a.p.time << " reported before the true root" << state;
      } else {
        EXPECT_GT(a.p.time, horizon) << name << " " << i << state;
      }
    } else if (!a.p.contact) {
      // A miss is acceptable only if the gap stays above -delta up to the horizon.
      auto f_deep = [&](ld t) { return plate_gap_ld(s, t) + delta; };
      const OracleRoot deep = oracle(f_deep, m).first_root(tau_bound, 1e-2L);
      if (deep.found && double(deep.time) <= horizon) {
        ADD_FAILURE() << name << " " << i << ": missed contact, returned " << a.p.time << "; the gap is below -"
                      << delta << " at " << double(deep.time) << state;
      } else {
        ++missed_within_round_off;
      }
    } else {
      {
        const double gap = double(plate_gap_ld(s, a.p.time));
        const double round_off = delta;
        const double dt = a.p.time - tstar;
        worst_dt = std::max(worst_dt, std::abs(dt));
        worst_below = std::max(worst_below, -gap);
        // Within 1e-9 of the true root in time, or within the contact tolerance
        // (plus the gap's own round-off) in gap, before or at the root.
        const bool close_in_time = std::abs(dt) <= 1e-9;
        const bool close_in_gap = gap <= plate_contact_tolerance + round_off && gap >= -round_off;
        if (!close_in_time && close_in_gap) ++within_tolerance;
        EXPECT_TRUE(close_in_time || close_in_gap)
            << name << " " << i << ": predicted " << a.p.time << " gap there " << gap << state;
        // Never after the first root, unless by less than the gap's round-off.
        if (dt > 0) ++after_root;
        EXPECT_TRUE(dt <= 1e-12 * std::max(1.0, tstar) || gap >= -round_off)
            << name << " " << i << ": late by " << dt << ", gap there " << gap << state;
        EXPECT_GE(gap, -1e-9) << name << " " << i << ": below the plate" << state;
      }
      if (kind == PlateCase::grazing) {
        // A minimum h_min < 0 with curvature c is crossed at tau_m - sqrt(2 |h_min| / c).
        const double tm = s.t0 + s.graze_tau;
        const double c = -gravity + s.drive.amplitude * s.drive.omega * s.drive.omega * std::sin(s.drive.omega * tm);
        const double half_width = s.graze_gap < 0 ? std::sqrt(2.0 * -s.graze_gap / c) : 0.0;
        if (tstar < s.graze_tau - 3.0 * half_width - 1e-6) {
          // an earlier contact
        } else if (tstar <= s.graze_tau + 1e-6) {
          ++at_graze;
          EXPECT_LT(s.graze_gap, 0.0) << name << " " << i << ": contact at a minimum above the plate" << state;
        } else {
          ++past_graze;  // the graze above the tolerance was (rightly) skipped
        }
      }
    }
    if (failure_count() > before) ++failures;
  }
  std::printf("%s: %d states, %d restarts after the step budget, %d cut by the horizon, %d accepted within "
              "the gap tolerance, %d a hair after the root, %d missed within round-off, worst |dt| %.2e, "
              "deepest %.2e (round-off bound up to %.2e); grazing: %d contacts at the minimum, %d minima "
              "skipped\n",
              name, count, restarts, cut_by_horizon, within_tolerance, after_root, missed_within_round_off,
              worst_dt, worst_below, worst_round_off, at_graze, past_graze);
  EXPECT_LE(worst_below, 1e-9) << name;
  if (kind == PlateCase::grazing) {
    EXPECT_GT(at_graze, count / 10);
    EXPECT_GT(past_graze, count / 10);
  }
}

TEST(PredictPlate, FindsFirstRootOfRandomStatesLikeBruteForce) {
  check_plate_kind(PlateCase::generic, 3000, 4242, "generic");
}

TEST(PredictPlate, FindsFirstRootOfNearlyRestingStatesLikeBruteForce) {
  check_plate_kind(PlateCase::resting, 2000, 4343, "resting");
}

TEST(PredictPlate, FindsFirstRootOfNearlyRestingStatesLateInTheRun) {
  // t0 in [1e4, 1e5]: the plate's phase omega t0 carries ulp(t0) ~ 1e-12, so the
  // gap is known only to A omega ulp(t0) ~ 1e-10; contacts must still be found and
  // no sphere left deeper than 1e-9.
  check_plate_kind(PlateCase::late_resting, 1000, 4545, "late resting");
}

TEST(PredictPlate, GrazingMinimaAboveToleranceAreNoContactsAndBelowZeroAreFound) {
  check_plate_kind(PlateCase::grazing, 2000, 4444, "grazing");
}

// A hair inside the plate after a contact (round-off), leaving. The reference
// is the plate's surface, not the start depth: the next contact is the gap's
// return to zero, found like any other root.
TEST(PredictPlate, StartingAHairInsideAndLeavingIsNeitherRecollidedNorLetDeeper) {
  std::mt19937_64 rng(4646);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int failures = 0, restarts = 0, drawn = 0;
  for (int i = 0; i < 2000 && failures < 10; ++i) {
    PlateState s;
    s.radius = 0.495 + 0.01 * unit(rng);
    const double gamma = 8.0 * unit(rng), frequency = 0.05 + 0.95 * unit(rng);
    s.drive = PlateDrive::from_gamma_frequency(gamma, frequency);
    s.t0 = i % 2 == 0 ? 200.0 * unit(rng) : 1e3 + 1.9e4 * unit(rng);  // early, and as late as a paper run
    const double h0 = -log_uniform(rng, 1e-15, 1e-12);
    const double rate = log_uniform(rng, 1e-9, 1.0);
    s.z = s.drive.height(s.t0) + s.radius + h0;
    s.vz = s.drive.velocity(s.t0) + rate;
    const ld h_start = plate_gap_ld(s, 0);
    const double m = gravity * (1.0 + s.drive.gamma());
    // Hops higher than 4 times the depth leave the plate by tau_e = 2 |h0| / rate
    // (lower ones: the next test); the contact is the first root of h after it.
    if (!(h_start < 0) || rate * rate < 8.0 * m * -h0) continue;
    ++drawn;
    const double tau_e = 2.0 * -double(h_start) / rate;
    if (!(plate_gap_ld(s, tau_e) > 0)) continue;
    auto f = [&](ld t) { return plate_gap_ld(s, tau_e + t); };
    const double drop = s.z - s.radius + s.drive.amplitude;
    const double tau_bound = s.vz + std::sqrt(s.vz * s.vz + 2.0 * gravity * drop) + 1e-6;
    const OracleRoot truth = oracle(f, m).first_root(tau_bound, 1e-2L);
    ASSERT_TRUE(truth.found);
    const double tstar = tau_e + double(truth.time);
    const PlateAnswer a = predict_plate_with_restarts(s, inf);
    restarts += a.restarts;
    const int before = failure_count();
    ASSERT_TRUE(a.p.contact) << "state " << i;
    EXPECT_GT(a.p.time, tau_e) << "state " << i << ": re-collided before leaving, h0 " << h0 << " rate " << rate;
    const double gap = double(plate_gap_ld(s, a.p.time));
    // As in check_plate_kind: the gap as a double is known to +-delta only.
    const double delta = gap_round_off(s, tau_bound);
    // Never after the root, unless by the gap's round-off (as in check_plate_kind);
    // the old rule, measured from the start depth, landed down to h_start.
    EXPECT_TRUE(a.p.time - tstar <= 1e-12 * std::max(1.0, tstar) || gap >= -delta)
        << "state " << i << ": late by " << a.p.time - tstar << ", inside the plate by " << -gap;
    EXPECT_GE(gap, -1e-9) << "state " << i << ": below the plate";
    EXPECT_TRUE(std::abs(a.p.time - tstar) <= 1e-9 || gap <= plate_contact_tolerance + delta)
        << "state " << i << ": predicted " << a.p.time << " true " << tstar << " gap " << gap;
    if (failure_count() > before) ++failures;
  }
  EXPECT_GT(drawn, 500);
  std::printf("hair inside: %d states, %d restarts\n", drawn, restarts);
}

// A hop lower than its depth never reaches the surface: it touches where it
// turns back (h' = 0, at rate / a for a relative deceleration a), no deeper
// than it started, never at once. Early in a run, where the gap's round-off
// (~1e-13 D) is far below the depths drawn.
TEST(PredictPlate, AHopLowerThanItsStartDepthTouchesWhereItTurnsBack) {
  std::mt19937_64 rng(4747);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int drawn = 0;
  for (int i = 0; i < 400; ++i) {
    PlateState s;
    s.radius = 0.5;
    const double gamma = 8.0 * unit(rng), frequency = 0.05 + 0.95 * unit(rng);
    s.drive = PlateDrive::from_gamma_frequency(gamma, frequency);
    s.t0 = 200.0 * unit(rng);
    const double h0 = -log_uniform(rng, 1e-11, 1e-9);
    s.z = s.drive.height(s.t0) + s.radius + h0;
    // A relative deceleration a = g + a_plate of at least g/2, and a hop of h0 / 100.
    const double a_rel = gravity + s.drive.acceleration(s.t0);
    if (a_rel < 0.5 * gravity) continue;
    ++drawn;
    const double rate = std::sqrt(2.0 * a_rel * -h0 / 100.0);
    s.vz = s.drive.velocity(s.t0) + rate;
    const PlatePrediction p = predict_plate(s.t0, s.z, s.vz, s.radius, s.drive, inf);
    ASSERT_TRUE(p.contact) << "state " << i;
    // The turn within 1e-4 of it: a changes by omega tau ~ 1e-6 relative over the hop.
    const double turn = rate / a_rel;
    EXPECT_NEAR(p.time, turn, 1e-4 * turn) << "state " << i << ": not at the turn";
    // The state as stored, not as drawn: placing z next to the plate has the gap's round-off.
    const double h_start = double(plate_gap_ld(s, 0)), h = double(plate_gap_ld(s, p.time));
    const double round_off = gap_round_off(s, p.time);
    EXPECT_GE(h, h_start - round_off) << "state " << i << ": let deeper";
    EXPECT_LE(h, 0.0) << "state " << i << ": a hop lower than its depth came out";
    EXPECT_LT(round_off, 0.1 * -h0) << "state " << i << ": the round-off hides the depth";
  }
  EXPECT_GT(drawn, 100);
}

// ================================================================= plate reach

// A drive of Gamma in [0.5, 8], f in [0.05, 1] sqrt(g/D).
PlateDrive random_drive(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double gamma = 0.5 + 7.5 * unit(rng), frequency = 0.05 + 0.95 * unit(rng);
  return PlateDrive::from_gamma_frequency(gamma, frequency);
}

TEST(PlateReach, BoundsThePlateOverEveryIntervalAndNeverExceedsTheAmplitude) {
  std::mt19937_64 rng(5151);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double slack_sum = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const PlateDrive drive = random_drive(rng);
    PlateReach reach(drive);
    const double t_scale = 2e4 * unit(rng);
    const double t = t_scale * unit(rng);  // early and late in a run
    const double horizon = i % 10 == 0 ? 0.0 : log_uniform(rng, 1e-8, drive.period());
    const double top = reach.highest(t, horizon);
    ASSERT_LE(top, drive.amplitude) << "state " << i;
    double highest_sample = -inf;
    for (int k = 0; k <= 400; ++k) {  // the plate as the engine computes it, at and between the ends
      const double height = drive.height(t + horizon * k / 400.0);
      highest_sample = std::max(highest_sample, height);
      ASSERT_LE(height, top) << "state " << i << " t " << t << " horizon " << horizon << " sample " << k;
    }
    slack_sum += (top - highest_sample) / drive.amplitude;
  }
  // Useful, not just A: on average well under the stroke (2 A) above the plate's true highest point.
  EXPECT_LT(slack_sum / 2000, 0.25);
}

TEST(PlateReach, AtTheStartOfAReferenceIntervalIsTheTaylorBoundOfItsOwnSpacing) {
  // Just after a reference, the bound exceeds the plate by at most A omega^2 s^2
  // (its own s^2 term, and the plate's curving the other way at worst).
  const PlateDrive drive = PlateDrive::from_gamma_frequency(3.0, 0.44 / std::sqrt(5.42));
  PlateReach reach(drive);
  const double spacing = drive.period() / PlateReach::references_per_period;
  for (int k = 1; k < 200; ++k) {
    const double t = k * spacing * 1.000001, s = t - k * spacing;
    const double excess = reach.highest(t, 0.0) - drive.height(t);
    EXPECT_GE(excess, -1e-15) << k;
    EXPECT_LE(excess, drive.amplitude * drive.omega * drive.omega * s * s + 1e-13) << k;
  }
}

TEST(PlateReach, IsTheSameWhateverTimesWereAskedBefore) {
  // The cache holds one reference; a bound must not depend on which one, so a
  // run restarted from a checkpoint (a fresh cache) rejects what the straight run did.
  std::mt19937_64 rng(5252);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const PlateDrive drive = random_drive(rng);
  PlateReach warm(drive);
  double t = 0.0;
  for (int i = 0; i < 5000; ++i) {
    t += 0.01 * drive.period() * unit(rng);
    const double horizon = log_uniform(rng, 1e-8, 0.1);
    const double asked = warm.highest(t, horizon);
    PlateReach fresh(drive);
    ASSERT_EQ(asked, fresh.highest(t, horizon)) << "t " << t;
  }
}

TEST(PredictPlate, AReachBoundChangesNoPredictionOnlyWhetherTheStepsRun) {
  // With the reach bound as the caller passes it, every prediction keeps its
  // bits; a share of the searches that pass the bound at A are rejected at once.
  std::mt19937_64 rng(5353);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int rejected_by_reach = 0, contacts = 0;
  const int count = 20000;
  for (int i = 0; i < count; ++i) {
    const PlateDrive drive = random_drive(rng);
    PlateReach reach(drive);
    const double t_scale = 2e4 * unit(rng);
    const double t0 = t_scale * unit(rng), radius = 0.495 + 0.01 * unit(rng);
    const double z0 = drive.amplitude * (2.0 * unit(rng) - 1.0) + radius, lift = 0.3 * unit(rng);
    const double z = z0 + lift * unit(rng);
    if (z - radius < drive.height(t0)) continue;  // only states that start above the plate
    const double vz = 2.0 * unit(rng) - 1.0;
    const double horizon = log_uniform(rng, 1e-6, 1.0);
    const PlatePrediction plain = predict_plate(t0, z, vz, radius, drive, horizon);
    const double top = reach.highest(t0, horizon);
    const PlatePrediction bounded = predict_plate(t0, z, vz, radius, drive, horizon, top);
    ASSERT_EQ(plain.time, bounded.time) << "state " << i;
    ASSERT_EQ(plain.contact, bounded.contact) << "state " << i;
    contacts += plain.contact;
    const double z_end = z + (vz - 0.5 * gravity * horizon) * horizon;
    const double low = std::min(z, z_end) - radius;
    rejected_by_reach += low <= drive.amplitude + plate_contact_tolerance && low > top + plate_contact_tolerance;
  }
  EXPECT_GT(contacts, count / 50);
  EXPECT_GT(rejected_by_reach, count / 10);
}

// =================================================================== cell grid

struct GridSetup {
  double box = 10.0, min_side = 1.01, z_floor = -1.5, z_ceiling = 9.0;
  // Expected layout, derived here: 9 columns of 10/9 (>= 1.01), layers of 1.01.
  int n_xy = 9;
  double side_xy = 10.0 / 9.0, side_z = 1.01;
  int n_z = 11;  // ceil(10.5 / 1.01)
};

TEST(CellGrid, LayoutCoversTheBoxWithCellsNoSmallerThanTheLargestDiameter) {
  const GridSetup g;
  const CellGrid grid(g.box, g.min_side, g.z_floor, g.z_ceiling, 10);
  EXPECT_EQ(grid.nx(), g.n_xy);
  EXPECT_EQ(grid.ny(), g.n_xy);
  EXPECT_EQ(grid.nz(), g.n_z);
  EXPECT_GE(grid.side_x(), g.min_side);
  EXPECT_NEAR(grid.side_x() * grid.nx(), g.box, 1e-12);
  EXPECT_EQ(grid.cell_of(Vec3(0.5, 0.5, 1e6)), grid.index(0, 0, g.n_z - 1));  // thrown high: top layer
  EXPECT_EQ(grid.cell_of(Vec3(9.99, 9.99, g.z_floor + 1e-9)), grid.index(8, 8, 0));
}

TEST(CellGrid, NextCrossingAgreesWithBruteForce) {
  const GridSetup g;
  const CellGrid grid(g.box, g.min_side, g.z_floor, g.z_ceiling, 10);
  std::mt19937_64 rng(8080);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const char* names[] = {"x_down", "x_up", "y_down", "y_up", "z_down", "z_up"};
  int never = 0, crossings = 0, failures = 0;
  for (int i = 0; i < 4000 && failures < 10; ++i) {
    // Boundary cells often: each coordinate is 0, the last, or interior.
    auto pick = [&](int n) {
      const double u = unit(rng);
      return u < 0.3 ? 0 : u < 0.6 ? n - 1 : 1 + static_cast<int>((n - 2) * unit(rng));
    };
    const int cx = pick(g.n_xy), cy = pick(g.n_xy), cz = pick(g.n_z);
    const double x0 = cx * g.side_xy, y0 = cy * g.side_xy, z0 = g.z_floor + cz * g.side_z;
    const double x_lo = cx == 0 ? -inf : x0, x_hi = cx == g.n_xy - 1 ? inf : x0 + g.side_xy;
    const double y_lo = cy == 0 ? -inf : y0, y_hi = cy == g.n_xy - 1 ? inf : y0 + g.side_xy;
    const double z_lo = cz == 0 ? -inf : z0, z_hi = cz == g.n_z - 1 ? inf : z0 + g.side_z;
    const double z_extent = cz == g.n_z - 1 ? 5.0 : g.side_z;
    const double rx = x0 + g.side_xy * unit(rng), ry = y0 + g.side_xy * unit(rng);
    const Vec3 r(rx, ry, z0 + z_extent * unit(rng));
    Vec3 v = draw3([&] { return -3.0 + 6.0 * unit(rng); });
    if (unit(rng) < 0.15) v.x() = 0.0;
    if (unit(rng) < 0.15) v.y() = 0.0;
    if (unit(rng) < 0.05) v.z() = 0.0;
    const std::int32_t cell = grid.index(cx, cy, cz);
    ASSERT_EQ(grid.cell_of(r), cell);

    auto margins = [&](ld t) {
      const ld x = r.x() + v.x() * t, y = r.y() + v.y() * t, z = r.z() + v.z() * t - t * t / 2;
      return std::array<ld, 6>{x - x_lo, x_hi - x, y - y_lo, y_hi - y, z - z_lo, z_hi - z};
    };
    auto f = [&](ld t) {
      const auto m = margins(t);
      return *std::min_element(m.begin(), m.end());  // infinite for open faces
    };
    const double window = 50.0;
    const OracleRoot truth = oracle(f, ld(gravity)).first_root(window, 2e-2L);
    const CellGrid::Crossing c = grid.next_crossing(cell, r, v, gravity);
    const int before = failure_count();
    if (!truth.found) {
      ++never;
      EXPECT_GT(c.time, window) << "case " << i;
    } else {
      ++crossings;
      const auto m = margins(truth.time);
      const int face = static_cast<int>(std::min_element(m.begin(), m.end()) - m.begin());
      const CellGrid::Direction expected[] = {CellGrid::x_down, CellGrid::x_up,   CellGrid::y_down,
                                              CellGrid::y_up,   CellGrid::z_down, CellGrid::z_up};
      EXPECT_NEAR(c.time, double(truth.time), 1e-9 * std::max(1.0, double(truth.time)))
          << "case " << i << " cell (" << cx << "," << cy << "," << cz << ") r " << r.transpose() << " v "
          << v.transpose();
      EXPECT_EQ(c.direction, expected[face]) << "case " << i << ": " << names[c.direction] << " vs "
                                             << names[face];
      // Just past the crossing the sphere is in the neighbour the direction names.
      const double after = double(truth.time) + 1e-9;
      const Vec3 beyond(r.x() + v.x() * after, r.y() + v.y() * after, r.z() + (v.z() - 0.5 * gravity * after) * after);
      EXPECT_EQ(grid.cell_of(beyond), grid.neighbour(cell, c.direction)) << "case " << i;
    }
    if (failure_count() > before) ++failures;
  }
  std::printf("cells: %d crossings, %d never\n", crossings, never);
  EXPECT_GT(never, 50);
}

TEST(CellGrid, EverySphereWithinContactRangeIsAmongTheVisitedNeighbours) {
  const GridSetup g;
  std::mt19937_64 rng(9090);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 3000;
  CellGrid grid(g.box, g.min_side, g.z_floor, g.z_ceiling, n);
  auto random_position = [&]() {
    const double u = unit(rng);
    // Most in the bulk, some thrown high, some packed near the floor.
    const double z = u < 0.8 ? g.z_floor + (g.z_ceiling - g.z_floor) * unit(rng)
                   : u < 0.9 ? g.z_ceiling + 40.0 * unit(rng)
                             : g.z_floor + 0.5 * unit(rng);
    const double x = g.box * unit(rng), y = g.box * unit(rng);
    return Vec3(x, y, z);
  };
  std::vector<Vec3> r(n);
  std::vector<std::int32_t> cell(n, -1);
  for (int i = 0; i < n; ++i) {
    r[i] = random_position();
    cell[i] = grid.cell_of(r[i]);
    grid.insert(i, cell[i]);
  }
  auto verify = [&](const char* stage) {
    long pairs = 0;
    int failures = 0;
    for (int i = 0; i < n && failures < 10; ++i) {
      if (cell[i] < 0) continue;
      std::vector<char> seen(n, 0);
      int visits = 0;
      grid.for_each_neighbour(grid.cell_of(r[i]), [&](std::int32_t j) {
        ++seen[j];
        ++visits;
      });
      for (int j = 0; j < n; ++j) {
        if (seen[j] > 1) {
          ADD_FAILURE() << stage << ": sphere " << j << " visited twice from " << i;
          ++failures;
        }
        if (cell[j] < 0) {
          if (seen[j]) {
            ADD_FAILURE() << stage << ": removed sphere " << j << " visited from " << i;
            ++failures;
          }
          continue;
        }
        if ((r[i] - r[j]).norm() <= 1.01) {
          ++pairs;
          if (!seen[j]) {
            ADD_FAILURE() << stage << ": sphere " << j << " at " << r[j].transpose() << " within 1.01 of " << i
                          << " at " << r[i].transpose() << " not visited";
            ++failures;
          }
        }
      }
    }
    return pairs;
  };
  EXPECT_GT(verify("inserted"), 3 * n);
  // Move some spheres (remove, insert elsewhere), take some out entirely.
  for (int k = 0; k < 1000; ++k) {
    const int i = static_cast<int>(rng() % n);
    if (cell[i] < 0) continue;
    grid.remove(i, cell[i]);
    if (k % 3 == 0) {
      cell[i] = -1;
    } else {
      r[i] = unit(rng) < 0.5 ? random_position() : Vec3(r[(i + 1) % n] + 0.9 * random_unit(rng));
      r[i].x() = std::clamp(r[i].x(), 0.0, std::nextafter(g.box, 0.0));
      r[i].y() = std::clamp(r[i].y(), 0.0, std::nextafter(g.box, 0.0));
      r[i].z() = std::max(r[i].z(), g.z_floor);
      cell[i] = grid.cell_of(r[i]);
      grid.insert(i, cell[i]);
    }
  }
  EXPECT_GT(verify("moved"), 2 * n);
}

// The gather (interior cells take a branch-free walk of each cell's first
// spheres) lists exactly the spheres the plain walk visits, in its order: the
// order decides ties between events, so it keeps the engine's bits. Cells hold
// 0 to 7 spheres, so both the unrolled part and the rest of a list are taken.
TEST(CellGrid, GatherListsTheVisitedNeighboursInTheirOrder) {
  const GridSetup g;
  std::mt19937_64 rng(4242);
  CellGrid grid(g.box, g.min_side, g.z_floor, g.z_ceiling, 4000);
  std::int32_t next_sphere = 0;
  std::vector<int> histogram(8, 0);
  for (std::int32_t cell = 0; cell < static_cast<std::int32_t>(grid.cells()); ++cell) {
    const int count = static_cast<int>(rng() % 8);
    ++histogram[count];
    for (int k = 0; k < count; ++k) grid.insert(next_sphere++, cell);
  }
  ASSERT_LE(next_sphere, 4000);
  for (int count = 0; count < 8; ++count) EXPECT_GT(histogram[count], 20) << count << " spheres per cell";
  std::vector<std::int32_t> gathered(1, -7);  // too small: the gather must grow it
  for (std::int32_t cell = 0; cell < static_cast<std::int32_t>(grid.cells()); ++cell) {
    std::vector<std::int32_t> visited;
    grid.for_each_neighbour(cell, [&](std::int32_t j) { visited.push_back(j); });
    const std::size_t count = grid.gather_neighbours(cell, gathered);
    ASSERT_EQ(count, visited.size()) << "cell " << cell;
    EXPECT_TRUE(std::equal(visited.begin(), visited.end(), gathered.begin())) << "cell " << cell;
  }
  // Emptied again (removal keeps the end's own successor at -1), nothing is gathered.
  for (std::int32_t cell = 0; cell < static_cast<std::int32_t>(grid.cells()); ++cell)
    while (grid.first(cell) >= 0) grid.remove(grid.first(cell), cell);
  for (std::int32_t cell = 0; cell < static_cast<std::int32_t>(grid.cells()); ++cell)
    EXPECT_EQ(grid.gather_neighbours(cell, gathered), 0u) << "cell " << cell;
}

}  // namespace
}  // namespace granular
