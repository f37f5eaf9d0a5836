// Tests of the collision operator (model/engine/contact.hpp) and the restitution law
// (model/engine/restitution.hpp), against analytic answers and conservation laws.
//
// Everything the operator claims is recomputed here independently: the contact
// velocity from the velocities and spins after the contact, the tangential
// effective mass 1/m_t = 1/m1 + 1/m2 + R1^2/I1 + R2^2/I2, and the angular
// momentum about the contact point L = sum_i (m_i (r_i - c) x v_i + I_i w_i).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "model/engine/contact.hpp"
#include "model/engine/restitution.hpp"
#include "support.hpp"

namespace granular {
namespace {

// A solid sphere of diameter d: mass 1 (equal-mass law) or d^3 (mass ~ d^3),
// I = m d^2 / 10.
ContactBody solid_sphere(double d, bool mass_by_volume, const Vec3& v, const Vec3& w) {
  const double m = mass_by_volume ? d * d * d : 1.0;
  ContactBody b;
  b.velocity = v;
  b.spin = w;
  b.radius = 0.5 * d;
  b.inv_mass = 1.0 / m;
  b.inv_inertia = 1.0 / (m * d * d / 10.0);
  return b;
}

ContactBody wall(const Vec3& v = Vec3::Zero()) {
  ContactBody b;
  b.velocity = v;
  return b;
}

// Contact-point velocity of 1 relative to 2, computed from its definition:
// the surface point of sphere 1 is at -R1 n from its centre, of body 2 at +R2 n.
Vec3 contact_velocity(const ContactBody& one, const ContactBody& two, const Vec3& n) {
  const Vec3 p1 = one.velocity + one.spin.cross(Vec3(-one.radius * n));
  const Vec3 p2 = two.velocity + two.spin.cross(Vec3(two.radius * n));
  return p1 - p2;
}

Vec3 tangential(const Vec3& u, const Vec3& n) { return u - u.dot(n) * n; }

using granular::testing::draw3;

// Coulomb's bound |J_t| <= mu J_n as a test can check it on the returned
// impulse J: |tangential(J, n)| <= mu (J.n) + coulomb_slack(mu, J). The slack is
// the rounding of the engine's J and of this file's extraction of J_t, not a
// tolerance of the law. With u = 2^-53, to first order in u, |J_n| <= |J|,
// |J_t| <= |J| and 1 + beta0 <= 2:
//  engine (contact.cpp): |jt| <= mu jn (1 + 7.5u) (five roundings from mu jn to
//    the components of jt, 2.5u in |u_t|); J = fl(jn n + jt) is off by <= 2u|J|;
//    |n|^2 = 1 +- 7u (n = v/|v|); u_t = u - (u.n) n is orthogonal to n only to
//    12u |u|, so jt leaks into n by <= 12u |jt| |u| / |u_t| <= 12u (|jt| + 2 m_t
//    |u_n|) <= 36u |J| (|jt| / |u_t| <= 2 m_t, m_t <= m12, jn >= m12 |u_n|);
//  extraction J - (J.n) n: it removes jn n only to jn (|n|^2 - 1), 7u|J|; the
//    2u|J| of J; 5u|J| of its own dot, product and difference; the final
//    norm 2.5u |J_t| <= 2.5 mu u |J|: together 14u|J| + 10 mu u|J| over mu jn;
//  J.n differs from the engine's jn by jn (|n|^2 - 1), the leak, the 2u|J| of J
//    and its own 3u|J|: 48u|J|, which mu multiplies.
// Sum: (14 + 58 mu) u |J|; rounded up to (16 + 64 mu) u |J| for the second-order
// terms. When J_n is large beside J_t (a small mu) the 16u|J| dominates: a bound
// relative to mu J_n alone cannot hold, whatever the compiler (contact 10191 of
// the wall test: mu = 2e-5, |J_t| over mu J_n by 0.4 u|J|, 2e-12 of mu J_n; it
// failed the former bound mu J_n (1 + 1e-12) under clang 14, the one compiler
// that drew it before the draws were sequenced, draw3).
double coulomb_slack(double mu, const Vec3& impulse) {
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  return (16.0 + 64.0 * mu) * u * impulse.norm();
}

ContactLaw law_with(double epsilon, double mu, double beta0) {
  ContactLaw law;
  law.restitution.epsilon = epsilon;
  law.mu = mu;
  law.beta0 = beta0;
  return law;
}

// ---------------------------------------------------------------- restitution

TEST(RestitutionLaw, IsOneAtZeroSpeedAndEpsilonAtCrossover) {
  for (double alpha : {0.5, 0.75, 1.0}) {
    RestitutionLaw law{0.7, alpha, 1.0};
    EXPECT_EQ(law(0.0), 1.0);
    EXPECT_EQ(law(1.0), 0.7);
  }
}

TEST(RestitutionLaw, IsContinuousAtCrossover) {
  for (double alpha : {0.5, 0.75, 1.0}) {
    for (double v0 : {0.3, 1.0, 2.5}) {
      RestitutionLaw law{0.7, alpha, v0};
      const double below = law(v0 * (1.0 - 1e-12));
      EXPECT_NEAR(below, 0.7, 1e-11) << "alpha " << alpha << " v0 " << v0;
      EXPECT_EQ(law(v0), 0.7);
    }
  }
}

TEST(RestitutionLaw, DecreasesMonotonicallyBelowCrossoverAndIsConstantAbove) {
  for (double alpha : {0.5, 0.75, 1.0}) {
    RestitutionLaw law{0.6, alpha, 1.3};
    double previous = law(0.0);
    for (int i = 1; i <= 10000; ++i) {
      const double v = 1.3 * i / 10000.0;
      const double e = law(v);
      EXPECT_LT(e, previous) << "alpha " << alpha << " v " << v;
      previous = e;
    }
    for (double v : {1.3, 1.31, 2.0, 10.0, 1e6}) EXPECT_EQ(law(v), 0.6);
  }
}

TEST(RestitutionLaw, LowSpeedBranchIsOneMinusBTimesSpeedToAlpha) {
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double alpha : {0.5, 0.75, 1.0}) {
    const double epsilon = 0.7, v0 = 1.7;
    RestitutionLaw law{epsilon, alpha, v0};
    const double b = (1.0 - epsilon) * std::pow(v0, -alpha);
    for (int i = 0; i < 1000; ++i) {
      const double v = v0 * unit(rng);
      EXPECT_NEAR(law(v), 1.0 - b * std::pow(v, alpha), 1e-15) << "alpha " << alpha << " v " << v;
    }
  }
}

// ------------------------------------------------------------ analytic contacts

TEST(ResolveContact, HeadOnEqualSpheresExchangeVelocityScaledByRestitution) {
  // Sphere 1 on +x of sphere 2, moving along the line of centres.
  const Vec3 n(1.0, 0.0, 0.0);
  for (double a : {-1.0, -0.3, 0.2}) {
    const double b = 1.5;  // a - b < 0: approach
    ContactBody one = solid_sphere(1.0, false, Vec3(a, 0, 0), Vec3::Zero());
    ContactBody two = solid_sphere(1.0, false, Vec3(b, 0, 0), Vec3::Zero());
    const ContactLaw law;  // epsilon 0.7, alpha 0.75, v0 1
    const double e = law.restitution(b - a);
    const ContactOutcome out = resolve_contact(one, two, n, law);
    EXPECT_DOUBLE_EQ(out.restitution, e);
    EXPECT_DOUBLE_EQ(out.approach_speed, b - a);
    const double mean = 0.5 * (a + b);
    EXPECT_NEAR(one.velocity.x(), mean - 0.5 * e * (a - b), 1e-15);
    EXPECT_NEAR(two.velocity.x(), mean + 0.5 * e * (a - b), 1e-15);
    EXPECT_EQ(one.velocity.y(), 0.0);
    EXPECT_EQ(one.velocity.z(), 0.0);
    EXPECT_EQ(one.spin, Vec3::Zero());
    EXPECT_EQ(two.spin, Vec3::Zero());
    // Normal impulse m12 (1 + e) |u_n| with m12 = 1/2.
    EXPECT_NEAR(out.impulse.x(), 0.5 * (1.0 + e) * (b - a), 1e-15);
    EXPECT_EQ(out.impulse.y(), 0.0);
    EXPECT_EQ(out.impulse.z(), 0.0);
  }
}

TEST(ResolveContact, ObliqueSlidingImpulseIsMuTimesNormalOpposingSlip) {
  const Vec3 n(0.0, 0.0, 1.0);  // sphere 1 above sphere 2
  ContactBody one = solid_sphere(1.0, false, Vec3(3.0, 4.0, -1.0), Vec3::Zero());
  ContactBody two = solid_sphere(1.0, false, Vec3::Zero(), Vec3::Zero());
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  const Vec3 u = contact_velocity(one, two, n);
  const Vec3 ut = tangential(u, n);  // (3, 4, 0), |u_t|/|u_n| = 5
  const ContactOutcome out = resolve_contact(one, two, n, law);
  EXPECT_FALSE(out.sticking);
  const double jn = out.impulse.dot(n);
  const Vec3 jt = tangential(out.impulse, n);
  EXPECT_NEAR(jn, 0.5 * 1.7 * 1.0, 1e-15);
  EXPECT_NEAR(jt.norm(), law.mu * jn, 1e-15);
  EXPECT_NEAR(jt.normalized().dot(ut.normalized()), -1.0, 1e-15);
  EXPECT_NEAR(jt.normalized().cross(ut.normalized()).norm(), 0.0, 1e-15);
}

TEST(ResolveContact, StickingBranchReversesSlipScaledByBeta0) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> small(-0.05, 0.05);
  const Vec3 n = Vec3(0.3, -0.2, 0.9).normalized();
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  for (int i = 0; i < 100; ++i) {
    // Slip (from velocities and spins) small compared with the approach.
    const auto small3 = [&] { return draw3([&] { return small(rng); }); };
    const Vec3 v1 = -1.0 * n + small3();
    const Vec3 w1 = small3(), w2 = small3(), v2 = small3();
    ContactBody one = solid_sphere(1.0, false, v1, w1);
    ContactBody two = solid_sphere(1.0, false, v2, w2);
    const Vec3 ut = tangential(contact_velocity(one, two, n), n);
    const ContactOutcome out = resolve_contact(one, two, n, law);
    ASSERT_TRUE(out.sticking);
    const Vec3 ut_after = tangential(contact_velocity(one, two, n), n);
    EXPECT_NEAR((ut_after + law.beta0 * ut).norm(), 0.0, 1e-15) << "slip " << ut.transpose();
  }
}

TEST(ResolveContact, UnequalSpheresWithMassByVolumeUseGeneralTangentialMass) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> vel(-1.0, 1.0);
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  int sticking = 0, sliding = 0;
  for (int i = 0; i < 2000; ++i) {
    const double d1 = 1.01, d2 = 0.99;
    const auto vel3 = [&] { return draw3([&] { return vel(rng); }); };
    const Vec3 n = vel3().normalized();
    const double slip_scale = std::pow(10.0, 2.0 * vel(rng));  // 0.01 .. 100
    const Vec3 v1 = -n + slip_scale * vel3();
    const Vec3 w1 = vel3();
    const Vec3 v2 = vel3() * 0.1;
    const Vec3 w2 = vel3();
    ContactBody one = solid_sphere(d1, true, v1, w1);
    ContactBody two = solid_sphere(d2, true, v2, w2);
    const Vec3 u = contact_velocity(one, two, n);
    if (u.dot(n) >= 0.0) continue;
    const Vec3 ut = tangential(u, n);
    // Independent effective masses: m1 = d1^3, I1 = m1 d1^2 / 10, R1 = d1 / 2.
    const double m1 = d1 * d1 * d1, m2 = d2 * d2 * d2;
    const double i1 = m1 * d1 * d1 / 10.0, i2 = m2 * d2 * d2 / 10.0;
    const double r1 = d1 / 2.0, r2 = d2 / 2.0;
    const double m12 = 1.0 / (1.0 / m1 + 1.0 / m2);
    const double mt = 1.0 / (1.0 / m1 + 1.0 / m2 + r1 * r1 / i1 + r2 * r2 / i2);
    const double e = law.restitution(-u.dot(n));
    // Round-off scale: a few ulps of the largest velocity involved.
    const double tol = 1e-15 * (one.velocity.norm() + two.velocity.norm() + r1 * one.spin.norm() +
                                r2 * two.spin.norm());

    const ContactOutcome out = resolve_contact(one, two, n, law);
    const Vec3 u_after = contact_velocity(one, two, n);
    EXPECT_NEAR(u_after.dot(n), -e * u.dot(n), tol);
    const double jn = out.impulse.dot(n);
    EXPECT_NEAR(jn, m12 * (1.0 + e) * -u.dot(n), 2.0 * m12 * tol);
    const Vec3 jt = tangential(out.impulse, n);
    const bool expect_stick = mt * (1.0 + law.beta0) * ut.norm() <= law.mu * jn;
    // Far from the branch switch, the branch must agree with the independent m_t.
    const double margin = std::abs(mt * (1.0 + law.beta0) * ut.norm() - law.mu * jn);
    if (margin > 1e-12) {
      EXPECT_EQ(out.sticking, expect_stick) << "case " << i;
    }
    if (out.sticking) {
      ++sticking;
      EXPECT_NEAR((jt + mt * (1.0 + law.beta0) * ut).norm(), 0.0, 2.0 * mt * tol);
      EXPECT_NEAR((tangential(u_after, n) + law.beta0 * ut).norm(), 0.0, tol);
    } else {
      ++sliding;
      EXPECT_NEAR(jt.norm(), law.mu * jn, 2.0 * m12 * tol);
      EXPECT_NEAR(jt.normalized().dot(ut.normalized()), -1.0, 1e-14);
      // Slip keeps its direction and shrinks by exactly mu |J_n| / m_t.
      EXPECT_NEAR((tangential(u_after, n) - ut * (1.0 - law.mu * jn / (mt * ut.norm()))).norm(), 0.0, tol);
    }
  }
  EXPECT_GT(sticking, 100);
  EXPECT_GT(sliding, 100);
}

TEST(ResolveContact, SideWallReflectsNormalVelocityAndStaysUnchanged) {
  const Vec3 n(1.0, 0.0, 0.0);  // wall at x = 0, sphere on its +x side
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  for (bool stick : {false, true}) {
    const Vec3 v = stick ? Vec3(-2.0, 0.05, -0.02) : Vec3(-0.5, 3.0, 1.0);
    ContactBody ball = solid_sphere(1.0, false, v, Vec3(0.0, 0.1, -0.05));
    ContactBody w = wall();
    const Vec3 u = contact_velocity(ball, w, n);
    const double e = law.restitution(-u.dot(n));
    const ContactOutcome out = resolve_contact(ball, w, n, law);
    EXPECT_EQ(out.sticking, stick);
    EXPECT_NEAR(ball.velocity.x(), -e * v.x(), 1e-15);
    EXPECT_EQ(w.velocity, Vec3::Zero());
    EXPECT_EQ(w.spin, Vec3::Zero());
    const double jn = out.impulse.dot(n);
    EXPECT_NEAR(jn, (1.0 + e) * -v.x(), 1e-15);  // m12 = m = 1
    const Vec3 ut = tangential(u, n), ut_after = tangential(contact_velocity(ball, w, n), n);
    const double mt = 1.0 / (1.0 + 0.25 / 0.1);  // 1/m + R^2/I = 1 + 2.5: m_t = 2/7
    if (stick) {
      EXPECT_NEAR((ut_after + law.beta0 * ut).norm(), 0.0, 1e-15);
    } else {
      EXPECT_NEAR(tangential(out.impulse, n).norm(), law.mu * jn, 1e-15);
      EXPECT_NEAR((ut_after - ut * (1.0 - law.mu * jn / (mt * ut.norm()))).norm(), 0.0, 1e-15);
    }
  }
}

TEST(ResolveContact, MovingPlateReboundIsRelativeToPlateVelocity) {
  const Vec3 n(0.0, 0.0, 1.0);
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  for (double vp : {-0.4, 0.0, 0.5, 2.0}) {
    const double vz = -1.0;
    ContactBody ball = solid_sphere(1.0, false, Vec3(0.0, 0.0, vz), Vec3::Zero());
    ContactBody plate = wall(Vec3(0.0, 0.0, vp));
    const double approach = vp - vz;
    const double e = law.restitution(approach);
    const ContactOutcome out = resolve_contact(ball, plate, n, law);
    EXPECT_DOUBLE_EQ(out.approach_speed, approach);
    EXPECT_DOUBLE_EQ(out.restitution, e);
    EXPECT_NEAR(ball.velocity.z() - vp, e * approach, 1e-15) << "vp " << vp;
    EXPECT_EQ(plate.velocity, Vec3(0.0, 0.0, vp));
    EXPECT_EQ(plate.spin, Vec3::Zero());
    EXPECT_EQ(ball.spin, Vec3::Zero());
  }
}

// ------------------------------------------------------------------ invariants

struct RandomContact {
  ContactBody one, two;
  Vec3 n;
  ContactLaw law;
};

RandomContact random_contact(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  const auto vec = [&](double s) { return Vec3(s * draw3([&] { return sym(rng); })); };
  RandomContact c;
  const bool by_volume = unit(rng) < 0.5;
  const double d1 = 0.99 + 0.02 * unit(rng), d2 = 0.99 + 0.02 * unit(rng);
  const Vec3 v1 = vec(2.0), w1 = vec(5.0), v2 = vec(2.0), w2 = vec(5.0);
  c.one = solid_sphere(d1, by_volume, v1, w1);
  c.two = solid_sphere(d2, by_volume, v2, w2);
  Vec3 n;
  do n = vec(1.0);
  while (n.norm() < 0.1 || n.norm() > 1.0);
  n.normalize();
  if ((c.one.velocity - c.two.velocity).dot(n) > 0.0) n = -n;  // approach
  c.n = n;
  c.law.restitution.epsilon = 1.0 - unit(rng);  // (0, 1]
  c.law.restitution.alpha = std::array<double, 3>{0.5, 0.75, 1.0}[rng() % 3];
  c.law.restitution.v0 = 0.1 + 2.0 * unit(rng);
  c.law.mu = unit(rng);
  c.law.beta0 = -1.0 + 1.9 * unit(rng);  // [-1, 0.9]
  c.law.min_rebound_speed = 0.0;
  return c;
}

double mass(const ContactBody& b) { return 1.0 / b.inv_mass; }
double inertia(const ContactBody& b) { return 1.0 / b.inv_inertia; }

// Angular momentum about the contact point c = 0: sphere 1 centred at +R1 n,
// sphere 2 at -R2 n.
Vec3 angular_momentum(const ContactBody& one, const ContactBody& two, const Vec3& n) {
  return mass(one) * Vec3(one.radius * n).cross(one.velocity) + inertia(one) * one.spin +
         mass(two) * Vec3(-two.radius * n).cross(two.velocity) + inertia(two) * two.spin;
}

double angular_scale(const ContactBody& one, const ContactBody& two) {
  return mass(one) * one.radius * one.velocity.norm() + inertia(one) * one.spin.norm() +
         mass(two) * two.radius * two.velocity.norm() + inertia(two) * two.spin.norm();
}

TEST(ResolveContact, RandomContactsConserveMomentaNeverGainEnergyAndObeyCoulomb) {
  std::mt19937_64 rng(123456789);
  double worst_p = 0, worst_l = 0, worst_e = 0, worst_coulomb = 0, worst_un = 0;
  int failures = 0;
  for (int i = 0; i < 100000 && failures < 20; ++i) {
    RandomContact c = random_contact(rng);
    const ContactBody one0 = c.one, two0 = c.two;
    const Vec3 u = contact_velocity(c.one, c.two, c.n);
    const double e = c.law.restitution(-u.dot(c.n));
    const Vec3 p0 = mass(c.one) * c.one.velocity + mass(c.two) * c.two.velocity;
    const Vec3 l0 = angular_momentum(c.one, c.two, c.n);
    const double k0 = kinetic_energy(c.one) + kinetic_energy(c.two);
    const double p_scale = mass(c.one) * c.one.velocity.norm() + mass(c.two) * c.two.velocity.norm();
    const double l_scale = angular_scale(c.one, c.two);

    const ContactOutcome out = resolve_contact(c.one, c.two, c.n, c.law);

    const Vec3 p1 = mass(c.one) * c.one.velocity + mass(c.two) * c.two.velocity;
    const Vec3 l1 = angular_momentum(c.one, c.two, c.n);
    const double k1 = kinetic_energy(c.one) + kinetic_energy(c.two);
    const double jn = out.impulse.dot(c.n);
    const double jt = tangential(out.impulse, c.n).norm();
    const double un_after = contact_velocity(c.one, c.two, c.n).dot(c.n);

    const double dp = (p1 - p0).norm() / p_scale, dl = (l1 - l0).norm() / l_scale;
    // u_n' is compared on the scale of the whole contact velocity: u.n is one
    // component of it and carries the round-off of all of it.
    const double u_scale = u.norm() + c.one.radius * (one0.spin.norm() + c.one.spin.norm()) +
                           c.two.radius * (two0.spin.norm() + c.two.spin.norm());
    const double de = (k1 - k0) / k0, dc = jt - c.law.mu * jn, dun = std::abs(un_after + e * u.dot(c.n));
    worst_p = std::max(worst_p, dp);
    worst_l = std::max(worst_l, dl);
    worst_e = std::max(worst_e, de);
    worst_coulomb = std::max(worst_coulomb, dc / coulomb_slack(c.law.mu, out.impulse));
    worst_un = std::max(worst_un, dun / u_scale);
    const bool ok = dp <= 1e-12 && dl <= 1e-12 && de <= 1e-12 && dc <= coulomb_slack(c.law.mu, out.impulse) &&
                    dun <= 1e-12 * u_scale &&
                    std::abs(out.restitution - e) <= 1e-12 && jn >= 0.0;
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "contact " << i << ": dp " << dp << " dl " << dl << " dE/E " << de << " Jt-muJn "
                    << dc << " un' error " << dun << " e " << out.restitution << " vs " << e
                    << "\n v1 " << one0.velocity.transpose() << " w1 " << one0.spin.transpose() << " v2 "
                    << two0.velocity.transpose() << " w2 " << two0.spin.transpose() << " n "
                    << c.n.transpose() << " mu " << c.law.mu << " beta0 " << c.law.beta0;
    }
  }
  std::printf("worst relative errors: momentum %.2e, angular momentum %.2e, energy gain %.2e, "
              "Coulomb excess %.2f of its slack, u_n' %.2e\n",
              worst_p, worst_l, worst_e, worst_coulomb, worst_un);
}

TEST(ResolveContact, RandomWallAndPlateContactsNeverGainEnergyInTheWallFrame) {
  std::mt19937_64 rng(987654321);
  std::uniform_real_distribution<double> sym(-1.0, 1.0);
  double worst_coulomb = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 20000; ++i) {
    RandomContact c = random_contact(rng);
    const Vec3 vw(0.0, 0.0, 2.0 * sym(rng));  // the plate moves vertically; vw = 0 for side walls
    ContactBody w = wall(i % 2 ? vw : Vec3::Zero());
    ContactBody ball = c.one;
    Vec3 n = c.n;
    if ((ball.velocity - w.velocity).dot(n) > 0.0) n = -n;
    const Vec3 u = contact_velocity(ball, w, n);
    const double e = c.law.restitution(-u.dot(n));
    ContactBody ball_rel = ball;
    ball_rel.velocity -= w.velocity;
    const double k0 = kinetic_energy(ball_rel);
    const Vec3 w0 = w.velocity;
    const ContactOutcome out = resolve_contact(ball, w, n, c.law);
    ball_rel = ball;
    ball_rel.velocity -= w.velocity;
    ASSERT_EQ(w.velocity, w0);
    ASSERT_EQ(w.spin, Vec3::Zero());
    EXPECT_LE(kinetic_energy(ball_rel), k0 * (1.0 + 1e-12)) << "contact " << i;
    const double jn = out.impulse.dot(n), jt = tangential(out.impulse, n).norm();
    const double slack = coulomb_slack(c.law.mu, out.impulse);
    worst_coulomb = std::max(worst_coulomb, (jt - c.law.mu * jn) / slack);
    EXPECT_LE(jt, c.law.mu * jn + slack) << "contact " << i << ": mu " << c.law.mu << ", J_n " << jn << ", |J| "
                                         << out.impulse.norm();
    const double u_scale = (ball.velocity - w.velocity).norm() + u.norm() + ball.radius * ball.spin.norm();
    EXPECT_NEAR(contact_velocity(ball, w, n).dot(n), -e * u.dot(n), 1e-12 * u_scale) << "contact " << i;
  }
  std::printf("worst Coulomb excess %.2f of its slack\n", worst_coulomb);
}

// ContactOutcome::energy_loss, -J.(u + u')/2, is what the bodies lose: the
// kinetic energy of a pair before less after, and at a moving wall that of the
// sphere in the wall's frame (the lab frame adds the wall's work); with the
// floor on it may be negative, by exactly the energy the floor added.
TEST(ResolveContact, EnergyLossIsTheKineticEnergyTheBodiesLose) {
  std::mt19937_64 rng(24680);
  std::uniform_real_distribution<double> sym(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    RandomContact c = random_contact(rng);
    if (i % 3 == 0) c.law.min_rebound_speed = 2.0 * (sym(rng) + 1.0);  // often above the natural rebound
    if (i % 2 == 0) {
      const double k0 = kinetic_energy(c.one) + kinetic_energy(c.two);
      const ContactOutcome out = resolve_contact(c.one, c.two, c.n, c.law);
      const double k1 = kinetic_energy(c.one) + kinetic_energy(c.two);
      EXPECT_NEAR(out.energy_loss, k0 - k1, 1e-12 * (k0 + k1)) << "pair " << i;
      if (!out.floored) {
        EXPECT_GE(out.energy_loss, -1e-12 * k0) << "pair " << i;
      }
    } else {
      ContactBody w = wall(Vec3(0.0, 0.0, 2.0 * sym(rng)));
      Vec3 n = c.n;
      if ((c.one.velocity - w.velocity).dot(n) > 0.0) n = -n;
      ContactBody relative = c.one;
      relative.velocity -= w.velocity;
      const double k0 = kinetic_energy(relative);
      const ContactOutcome out = resolve_contact(c.one, w, n, c.law);
      relative = c.one;
      relative.velocity -= w.velocity;
      const double k1 = kinetic_energy(relative);
      EXPECT_NEAR(out.energy_loss, k0 - k1, 1e-12 * (k0 + k1)) << "wall " << i;
    }
  }
  // An elastic (TC) contact loses nothing.
  RandomContact c = random_contact(rng);
  const ContactOutcome out = resolve_contact(c.one, c.two, c.n, c.law, /*elastic=*/true);
  EXPECT_NEAR(out.energy_loss, 0.0, 1e-13 * (kinetic_energy(c.one) + kinetic_energy(c.two)));
}

// A grazing sliding contact (|u_n| << |u_t|): the sliding impulse must be
// mu |J_n| to round-off. beta = -1 + mu |J_n| / (m_t |u_t|) and then (1 + beta)
// cancel catastrophically when mu |J_n| / (m_t |u_t|) is ~1e-6, which lets |J_t|
// exceed mu |J_n| by ~1e-11 relative (found by the random test above).
TEST(ResolveContact, GrazingSlidingContactKeepsTangentialImpulseAtMuTimesNormal) {
  const Vec3 n(0.0, 0.0, 1.0);
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  ContactBody ball = solid_sphere(1.0, false, Vec3(1.0, 0.0, -1.00254e-06), Vec3::Zero());
  ContactBody plate = wall();
  const ContactOutcome out = resolve_contact(ball, plate, n, law);
  ASSERT_FALSE(out.sticking);
  const double jn = out.impulse.dot(n), jt = tangential(out.impulse, n).norm();
  EXPECT_LE(jt, law.mu * jn + coulomb_slack(law.mu, out.impulse))
      << "relative excess " << (jt - law.mu * jn) / (law.mu * jn);
}

// ----------------------------------------------------------- regularisations

TEST(ResolveContact, ReboundFloorLiftsSlowReboundsToExactlyTheFloor) {
  const Vec3 n(0.0, 0.0, 1.0);
  ContactLaw law = law_with(0.7, 0.5, 0.35);
  const double s = 0.1;
  law.min_rebound_speed = s;
  // Slow: e(0.05) |u_n| ~ 0.045 < s.
  for (double approach : {1e-9, 1e-3, 0.05, 0.1}) {
    ASSERT_LT(law.restitution(approach) * approach, s);
    ContactBody ball = solid_sphere(1.0, false, Vec3(0.2, 0.0, -approach), Vec3::Zero());
    ContactBody plate = wall();
    const ContactOutcome out = resolve_contact(ball, plate, n, law);
    EXPECT_TRUE(out.floored) << "approach " << approach;
    EXPECT_DOUBLE_EQ(contact_velocity(ball, plate, n).dot(n), s) << "approach " << approach;
    EXPECT_DOUBLE_EQ(out.impulse.dot(n), s + approach);
  }
  // Fast: e(2) * 2 = 1.4 > s.
  {
    ContactBody ball = solid_sphere(1.0, false, Vec3(0.2, 0.0, -2.0), Vec3::Zero());
    ContactBody plate = wall();
    const ContactOutcome out = resolve_contact(ball, plate, n, law);
    EXPECT_FALSE(out.floored);
    EXPECT_DOUBLE_EQ(contact_velocity(ball, plate, n).dot(n), 0.7 * 2.0);
  }
  // Between two spheres, too.
  {
    ContactBody one = solid_sphere(1.0, false, Vec3(0.0, 0.0, -0.01), Vec3::Zero());
    ContactBody two = solid_sphere(1.0, false, Vec3(0.0, 0.0, 0.01), Vec3::Zero());
    const ContactOutcome out = resolve_contact(one, two, n, law);
    EXPECT_TRUE(out.floored);
    EXPECT_DOUBLE_EQ(contact_velocity(one, two, n).dot(n), s);
  }
}

TEST(ResolveContact, ElasticFlagUsesRestitutionOne) {
  const Vec3 n(0.0, 0.0, 1.0);
  const ContactLaw law = law_with(0.5, 0.5, 0.35);
  ContactBody one = solid_sphere(1.0, false, Vec3(0.3, 0.0, -1.0), Vec3(0.0, 1.0, 0.0));
  ContactBody two = solid_sphere(1.0, false, Vec3(0.0, 0.0, 1.0), Vec3::Zero());
  const Vec3 u = contact_velocity(one, two, n);
  const ContactOutcome out = resolve_contact(one, two, n, law, /*elastic=*/true);
  EXPECT_EQ(out.restitution, 1.0);
  EXPECT_NEAR(contact_velocity(one, two, n).dot(n), -u.dot(n), 1e-15);
  EXPECT_NEAR(out.impulse.dot(n), 0.5 * 2.0 * 2.0, 1e-15);  // m12 (1 + 1) |u_n|
}

// The TC contact (elastic = true) is the smooth elastic sphere: an impulse
// along the normal only, so the spins and the tangential contact velocity are
// untouched and the kinetic energy is conserved, whatever the friction law
// would have done. Random spinning pairs, and a sphere on the moving plate.
TEST(ResolveContact, ElasticFlagGivesNoTangentialImpulseAndConservesEnergy) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> speed(-2.0, 2.0);
  const auto random3 = [&] { return draw3([&] { return speed(rng); }); };
  const ContactLaw law = law_with(0.7, 0.5, 0.35);
  for (int k = 0; k < 200; ++k) {
    const Vec3 n = random3().normalized();
    ContactBody one = solid_sphere(1.01, true, random3(), random3());
    ContactBody two = k % 4 == 0 ? ContactBody{random3(), Vec3::Zero(), 0.0, 0.0, 0.0}  // the plate
                                 : solid_sphere(0.99, true, random3(), random3());
    // Approaching: the normal contact velocity made -1 where it was not negative.
    if (const double un = contact_velocity(one, two, n).dot(n); un >= 0.0) one.velocity -= (un + 1.0) * n;
    const Vec3 u = contact_velocity(one, two, n), w1 = one.spin, w2 = two.spin;
    const double energy = kinetic_energy(one) + kinetic_energy(two);
    const double relative_speed = (one.velocity - two.velocity).norm();
    const ContactOutcome out = resolve_contact(one, two, n, law, /*elastic=*/true);
    const double J = out.impulse.norm(), scale = 1e-14 * (J + u.norm());
    EXPECT_LE((out.impulse - out.impulse.dot(n) * n).norm(), 1e-15 * J) << k;
    EXPECT_LE((one.spin - w1).norm(), scale) << k;
    EXPECT_LE((two.spin - w2).norm(), scale) << k;
    const Vec3 u_after = contact_velocity(one, two, n);
    EXPECT_LE(((u_after - u_after.dot(n) * n) - (u - u.dot(n) * n)).norm(), scale) << k;
    EXPECT_NEAR(u_after.dot(n), -u.dot(n), scale) << k;
    if (two.inv_mass > 0.0)
      EXPECT_NEAR(kinetic_energy(one) + kinetic_energy(two), energy, 1e-14 * energy) << k;
    else  // the driven plate does work in the lab frame; in its own frame the speed is kept
      EXPECT_NEAR((one.velocity - two.velocity).norm(), relative_speed, 1e-14 * relative_speed) << k;
  }
}

}  // namespace
}  // namespace granular
