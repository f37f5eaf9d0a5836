// The whole engine against brute force: at every step, the next physical
// contact the engine takes (through cells, the tournament tree, delayed states
// and stale-event invalidation) must be the earliest contact found by an O(N^2)
// search over every pair, every wall and the plate, computed independently.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "model/engine/initial_condition.hpp"
#include "model/engine/random.hpp"
#include "support.hpp"

namespace granular {
namespace {

struct Contact {
  double time = std::numeric_limits<double>::infinity();
  EventKind kind = EventKind::none;
  std::size_t a = 0, b = 0;
};

// Earliest root of |dr + dv t| = sigma on approach, by the textbook quadratic.
double pair_time(const Vec3& dr, const Vec3& dv, double sigma) {
  const double A = dv.squaredNorm(), B = 2.0 * dr.dot(dv), C = dr.squaredNorm() - sigma * sigma;
  if (B >= 0.0) return std::numeric_limits<double>::infinity();
  if (C <= 0.0) return 0.0;
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  return (-B - std::sqrt(disc)) / (2.0 * A);
}

// First time the gap to the plate closes: fine sampling (1e-4) plus bisection.
double plate_time(double t0, const Vec3& r, const Vec3& v, double R, const PlateDrive& d, double horizon) {
  const auto gap = [&](double tau) {
    return r.z() + v.z() * tau - 0.5 * tau * tau - R - d.height(t0 + tau);
  };
  // A sphere touching the plate counts only if approaching; one that has just
  // left it (gap 0 up to round-off, opening) is searched from the next sample on.
  if (gap(0.0) <= 0.0 && v.z() < d.velocity(t0)) return 0.0;
  const double h = 1e-4;
  for (double lo = 0.0; lo < horizon; lo += h) {
    double hi = lo + h;
    if (gap(hi) > 0.0 || gap(lo) <= 0.0) continue;
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      (gap(mid) > 0.0 ? lo : hi) = mid;
    }
    return hi;
  }
  return std::numeric_limits<double>::infinity();
}

// In the periodic cube (no walls, plate or gravity) every pair is taken
// through its nearest image, by the rounding formula (the engine shifts by one
// box at most); within the horizons checked a contact is always between
// nearest images, the cube being at least three cells of a diameter wide.
Contact brute_force_next_contact(const Simulation& sim, double horizon) {
  const double t0 = sim.time();
  const auto r = sim.positions_at(t0);
  const auto v = sim.velocities_at(t0);
  const auto& ps = sim.particles();
  const double L = sim.scene().box;
  const bool periodic = sim.scene().container == Container::periodic_gas;
  Contact best;
  const auto consider = [&](double tau, EventKind kind, std::size_t a, std::size_t b) {
    if (t0 + tau < best.time) best = {t0 + tau, kind, a, b};
  };
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double R = ps[i].radius;
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      Vec3 dr = r[i] - r[j];
      if (periodic)
        for (int k = 0; k < 3; ++k) dr[k] -= L * std::round(dr[k] / L);
      consider(pair_time(dr, v[i] - v[j], R + ps[j].radius), EventKind::pair, i, j);
    }
    if (periodic) continue;
    for (int axis = 0; axis < 2; ++axis) {
      if (v[i][axis] < 0.0) consider((r[i][axis] - R) / -v[i][axis], EventKind::side_wall, i, i);
      if (v[i][axis] > 0.0) consider((L - R - r[i][axis]) / v[i][axis], EventKind::side_wall, i, i);
    }
    consider(plate_time(t0, r[i], v[i], R, sim.drive(), std::min(horizon, best.time - t0)), EventKind::plate, i, i);
  }
  return best;
}

// Steps the engine through bookkeeping and stale events up to its next contact.
Contact engine_next_contact(Simulation& sim) {
  for (;;) {
    const Event e = sim.next_event();
    const std::size_t i = sim.next_particle();
    const bool stale = e.kind == EventKind::pair &&
                       sim.particles()[static_cast<std::size_t>(e.partner)].contacts != e.partner_contacts;
    if ((e.kind == EventKind::pair && !stale) || e.kind == EventKind::side_wall || e.kind == EventKind::plate) {
      Contact c{sim.next_event_time(), e.kind, i, e.kind == EventKind::pair ? static_cast<std::size_t>(e.partner) : i};
      if (c.a > c.b) std::swap(c.a, c.b);
      return c;
    }
    sim.step();
  }
}

void check_against_brute_force(Simulation& sim, int contacts) {
  for (int k = 0; k < contacts; ++k) {
    const Contact engine = engine_next_contact(sim);
    const Contact oracle = brute_force_next_contact(sim, engine.time - sim.time() + 1.0);
    ASSERT_NEAR(engine.time, oracle.time, 1e-9) << "contact " << k << ": engine " << to_string(engine.kind)
                                                << " of " << engine.a << " vs brute force " << to_string(oracle.kind) << " of " << oracle.a;
    ASSERT_EQ(engine.kind, oracle.kind) << "contact " << k;
    ASSERT_EQ(engine.a, oracle.a) << "contact " << k;
    ASSERT_EQ(engine.b, oracle.b) << "contact " << k;
    sim.step();
    // No pair overlapping at the contact just made, over all pairs.
    ASSERT_LE(testing::brute_force_deepest_overlap(sim, sim.time()), testing::overlap_limit) << "contact " << k;
  }
}

TEST(EngineOracle, NextContactEqualsBruteForceInAVibratedBox) {
  Scene s = testing::small_scene(60, 5.0, 3.0, 0.4);
  s.initial_speed = 1.0;
  Simulation sim(s, make_initial_layer(s));
  check_against_brute_force(sim, 3000);
  EXPECT_GT(sim.counts().pair, 500u);
  EXPECT_GT(sim.counts().plate, 50u);
  EXPECT_GT(sim.counts().side_wall, 50u);
  EXPECT_GT(sim.counts().cell_cross, 100u);
}

// Three spheres on a line, in flight alike above a still plate: k reaches m at
// t = 0.64, and i would reach k at t = 1.5 if k kept its course, before
// either leaves its cell (cells of 10/9 D; the apex stays in its layer of
// cells, and the fall leaves it at t = 1.89). i's search leaves that pair to
// k, whose own event comes first and after which k searches again (a pair
// event kept by i would be stale by then). The contacts that follow are
// still those of brute force.
TEST(EngineOracle, APairWhosePartnerHasAnEarlierEventOfItsOwnIsLeftToThePartner) {
  const Scene s = testing::small_scene(3, 10.0, 0.0, 0.3);
  const std::size_t k = 1, i = 2;  // m = 0
  const Vec3 up(0, 0, 0.7);
  Simulation sim(s, {testing::sphere(Vec3(2.9, 5.0, 4.5), up),
                     testing::sphere(Vec3(4.22, 5.0, 4.5), up + Vec3(-0.5, 0, 0)),
                     testing::sphere(Vec3(5.52, 5.0, 4.5), up + Vec3(-0.7, 0, 0))});
  EXPECT_NEAR(sim.events()[k].time, 0.64, 1e-12);  // k's contact with m
  EXPECT_EQ(sim.events()[i].kind, EventKind::cell_cross) << "i kept a pair event that k's own event makes stale";
  EXPECT_GT(sim.events()[i].time, 1.5);
  check_against_brute_force(sim, 3);
  EXPECT_EQ(sim.counts().pair, 3u);
}

// The elastic gas in the periodic cube, with the engine's cells (6 a side) and
// with cells of a third of the cube (scene.min_cell_side), where every sphere
// is a candidate of every search and separations reach across the whole cube:
// the nearest image, the wrap at a crossing and the grid's independence.
TEST(EngineOracle, NextContactEqualsBruteForceInThePeriodicGas) {
  for (const double cell_side : {0.0, 2.0}) {
    auto gas = testing::make_gas(5, 0.3, 1.0, 11);
    gas.scene.min_cell_side = cell_side;
    Simulation sim(gas.scene, gas.particles);
    EXPECT_EQ(sim.grid().cells(), cell_side == 0.0 ? 216u : 27u);
    check_against_brute_force(sim, 2000);
    EXPECT_GT(sim.counts().cell_cross, 100u) << "cells of " << cell_side;
  }
}

TEST(Scene, ACellSideBelowTheLargestDiameterOrAboveAThirdOfTheBoxIsRefused) {
  auto gas = testing::make_gas(5, 0.3, 1.0, 11);
  for (const double bad : {0.5, 0.999, 2.5, -1.0}) {
    gas.scene.min_cell_side = bad;
    try {
      gas.scene.validate();
      ADD_FAILURE() << bad << " accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("min_cell_side"), std::string::npos) << e.what();
    }
  }
}

TEST(EngineOracle, NextContactEqualsBruteForceForFastSpinningPolydisperseSpheres) {
  Scene s = testing::small_scene(40, 4.5, 4.5, 0.8);
  s.diameter_spread = 0.1;
  s.mass_law = MassLaw::volume;
  s.initial_speed = 3.0;
  Particles ps = make_initial_layer(s);
  Random random(7);
  for (Particle& p : ps) {
    p.velocity += Vec3(random.uniform(-2, 2), random.uniform(-2, 2), 0.0);
    p.spin = Vec3(random.uniform(-5, 5), random.uniform(-5, 5), random.uniform(-5, 5));
  }
  Simulation sim(s, std::move(ps));
  check_against_brute_force(sim, 3000);
}

}  // namespace
}  // namespace granular
