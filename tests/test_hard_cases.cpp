// The hard cases of docs/testing.md. Each fails if the engine stalls (runs
// past an event budget before reaching its end time), aborts (throws), returns
// a non-finite number, or lets spheres overlap anything by more than 1e-9 D.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/engine/initial_condition.hpp"
#include "support.hpp"

namespace granular {
namespace {

using testing::expect_sound;
using testing::overlap_limit;
using testing::run_within_budget;

Scene one_ball_scene(double gamma, double f_star) {
  Scene s = testing::small_scene(1, 3.0, gamma, f_star);
  return s;
}

TEST(HardCases, BallRestingOnThePlateAtGammaHalfForHundredCycles) {
  const Scene s = one_ball_scene(0.5, 0.3);
  Simulation sim(s, {testing::sphere(Vec3(1.5, 1.5, 0.5 + 1e-9), Vec3::Zero())});
  const double T = s.period();
  // The rebound floor bounds the chatter at (1 + Gamma) g / (2 floor) contacts per unit time.
  const double rate_bound = (1.0 + s.gamma) / (2.0 * s.contact.min_rebound_speed);
  const auto budget = static_cast<std::uint64_t>(2.0 * rate_bound * 100 * T);  // the whole run
  const auto per_sample = static_cast<std::uint64_t>(2.0 * rate_bound * T / 64);
  for (int k = 1; k <= 100 * 64; ++k) {
    ASSERT_TRUE(run_within_budget(sim, k * T / 64, per_sample)) << "stalled at sample " << k;
    const Vec3 r = sim.positions_at(sim.time())[0];
    ASSERT_GE(r.z() - 0.5 - sim.drive().height(sim.time()), -overlap_limit) << "below the plate at t = " << sim.time();
  }
  expect_sound(sim);
  EXPECT_GT(sim.counts().plate, 1000u);  // it does chatter: it never leaves the plate at Gamma < 1
  EXPECT_LT(sim.counts().all(), budget);
  RecordProperty("events", static_cast<int>(sim.counts().all()));
}

TEST(HardCases, DenseColumnUnderThePapersRestitutionSettlesOnAStillPlate) {
  Scene s = one_ball_scene(0.0, 0.3);
  s.particles = 10;
  Particles column;
  for (int k = 0; k < 10; ++k) column.push_back(testing::sphere(Vec3(1.5, 1.5, 0.5 + 1.02 * k + 0.3), Vec3::Zero()));
  Simulation sim(s, column);
  const std::uint64_t budget = 20'000'000;
  ASSERT_TRUE(run_within_budget(sim, 100.0, budget)) << "stalled at t = " << sim.time();
  RecordProperty("events", static_cast<int>(sim.counts().all()));
  expect_sound(sim);
  const auto r = sim.positions_at(sim.time());
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(r[k].z(), 0.5 + k, 1e-3) << "sphere " << k << " has not settled";
}

TEST(HardCases, SpheresLeftInsideEachOtherByRoundOffSeparateWithoutDeepening) {
  Scene s = testing::small_scene(2, 6.0, 0.0, 0.3);
  s.container = Container::periodic_gas;
  for (const double approach : {1e-3, 0.0, -1e-3}) {  // approaching, at rest, receding
    const double d = 1.0 - 1e-12;
    Simulation sim(s, {testing::sphere(Vec3(2.0, 3.0, 3.0), Vec3(0.5 * approach, 0, 0)),
                       testing::sphere(Vec3(2.0 + d, 3.0, 3.0), Vec3(-0.5 * approach, 0, 0))});
    ASSERT_TRUE(run_within_budget(sim, 10.0, 100));
    EXPECT_EQ(sim.counts().pair, approach > 0.0 ? 1u : 0u) << "approach " << approach;
    EXPECT_LE(sim.diagnostics().deepest_overlap, 1e-12 * 1.0001);
    const auto r = sim.positions_at(sim.time());
    EXPECT_GE((r[0] - r[1]).norm(), d - 1e-15) << "approach " << approach;
  }
}

// The chatter of panel (f): a ball carried on the plate through the part of the
// stroke where the plate accelerates upward, hopping at the rebound floor,
// tens of thousands of contacts in half a cycle, from the plate's lowest point
// after `cycles` cycles. Late in a run (t ~ 5000) the plate's phase omega t
// carries ulp(t), so the computed gap has a round-off of ~1e-12 D, as large as
// the contact tolerance; a contact rule that took its reference from the
// previous contact's computed depth ratcheted it deeper by that round-off at
// every hop (4.6e-9 D in (f) after 1100 cycles).
void carry_on_the_rising_plate(double cycles) {
  // Panel (f)'s drive, Gamma = 5.79 and f = 0.47 sqrt(g/H) at its depth H, for one ball.
  const Scene paper = testing::small_scene(60000, 100.0, 5.79, 0.47);
  Scene s = one_ball_scene(5.79, 1.0);
  s.f_star = 0.47 * std::sqrt(s.depth() / paper.depth());
  const PlateDrive d = s.drive();
  const double T = s.period();
  const double lowest = (cycles + 0.25) * T + 0.5 * T;  // the plate at the bottom, accelerating up at Gamma g
  Particle p = testing::sphere(Vec3(1.5, 1.5, d.height(lowest) + 0.5), Vec3(0, 0, d.velocity(lowest)));
  p.time = lowest;
  Simulation sim(s, {p}, lowest);
  // The rebound floor bounds the chatter at (1 + Gamma) g / (2 floor) contacts
  // per unit time; twice that per sample of T / 64.
  const double rate_bound = (1.0 + s.gamma) / (2.0 * s.contact.min_rebound_speed);
  const auto budget = static_cast<std::uint64_t>(2.0 * rate_bound * T / 64);
  for (int k = 1; k <= 32; ++k) {
    ASSERT_TRUE(run_within_budget(sim, lowest + k * T / 64, budget)) << "stalled at sample " << k;
    const Vec3 r = sim.positions_at(sim.time())[0];
    ASSERT_GE(r.z() - 0.5 - d.height(sim.time()), -overlap_limit) << "below the plate at t = " << sim.time();
  }
  EXPECT_GT(sim.counts().plate, 10000u);  // it does chatter
  // About three times the gap's round-off at t ~ 5000, A ulp(omega t) ~ 3e-12 D;
  // the old rule's ratchet, ~6e-13 D a hop, passed it within a few dozen hops.
  EXPECT_LE(sim.diagnostics().deepest_overlap, 1e-11);
  expect_sound(sim);
  ::testing::Test::RecordProperty("plate_contacts", static_cast<int>(sim.counts().plate));
  char deepest[32];
  std::snprintf(deepest, sizeof deepest, "%.3e", sim.diagnostics().deepest_overlap);
  ::testing::Test::RecordProperty("deepest_overlap", deepest);
}

TEST(HardCases, BallCarriedOnTheRisingPlateLateInARunNeverSinksIntoIt) { carry_on_the_rising_plate(1000.0); }

// The same a million cycles in (t ~ 5e6 sqrt(D/g), where ulp(t) ~ 1e-9): the
// clock's round-off must not grow with time (simulation.hpp, "the clock"), so
// the same tolerance holds. With one absolute clock the gap's round-off alone
// is A ulp(omega t) ~ 4e-10 D here.
TEST(HardCases, BallCarriedOnTheRisingPlateAMillionCyclesInHasTheSameTolerance) {
  carry_on_the_rising_plate(1e6);
}

// A ball whose flight just grazes the plate near the top of the stroke, where
// the plate falls away faster than gravity, so the gap has a minimum `clearance`.
Simulation grazing(double clearance) {
  const Scene s = one_ball_scene(3.0, 0.3);
  const PlateDrive d = s.drive();
  const double t_min = 0.25 * d.period() + 0.05 * d.period();  // a_p < -g here for Gamma = 3
  const double lead = 0.2;
  const double z = d.height(t_min) + 0.5 + clearance, vz = d.velocity(t_min);
  Particle p = testing::sphere(Vec3(1.5, 1.5, z - vz * lead - 0.5 * lead * lead), Vec3(0, 0, vz + lead));
  p.time = t_min - lead;
  return Simulation(s, {p}, t_min - lead);
}

TEST(HardCases, GrazingPlateContactIsFoundWhenItTouchesAndIgnoredWhenItClears) {
  for (const double clearance : {1e-7, 1e-11, 1e-13, -1e-11, -1e-9}) {
    Simulation sim = grazing(clearance);
    const double t_end = sim.time() + 0.4;
    ASSERT_TRUE(run_within_budget(sim, t_end, 1000));
    expect_sound(sim);
    const bool touches = clearance <= 1e-12;
    EXPECT_EQ(sim.counts().plate > 0, touches) << "clearance " << clearance;
  }
}

TEST(HardCases, SphereThrownFarAboveTheGridComesBackAndLandsOnTime) {
  const Scene s = one_ball_scene(0.0, 0.3);
  const double z0 = 1.0, vz = 100.0;  // apex 5001 D above the plate
  Simulation sim(s, {testing::sphere(Vec3(1.5, 1.5, z0), Vec3(0, 0, vz))});
  const std::size_t cells = sim.grid().cells();
  const double landing = vz + std::sqrt(vz * vz + 2.0 * (z0 - 0.5));
  sim.run_until(landing - 1e-6);
  EXPECT_EQ(sim.counts().plate, 0u);
  EXPECT_EQ(sim.grid().cells(), cells);
  ASSERT_TRUE(run_within_budget(sim, landing + 1e-6, 100));
  EXPECT_EQ(sim.counts().plate, 1u);
  EXPECT_NEAR(sim.particles()[0].time, landing, 1e-9);
  expect_sound(sim);
}

}  // namespace
}  // namespace granular
