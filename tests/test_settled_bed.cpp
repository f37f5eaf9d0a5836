// The worst case of a hard-sphere code: a settled bed on a still plate (DESIGN.md
// section 4), 5000 spheres for 100 time units. Every sphere chatters in a cage
// that keeps closing, and under the paper's e(v_n) the chatter would reach an
// infinite rate in finite time. The TC rule (Luding & McNamara, Granular Matter
// 1, 113 (1998)) makes a contact within tc_duration of a sphere's previous one
// elastic and smooth, which bounds the rate at about (contacts per sphere) /
// tc_duration. The paper's scenes run without it (tc_duration = 0, the default);
// a static bed needs it, and this test takes tc_duration = 1e-2.
#include <gtest/gtest.h>

#include "model/engine/initial_condition.hpp"
#include "support.hpp"

namespace granular {
namespace {

using testing::expect_sound;
using testing::run_within_budget;

TEST(SettledBed, SettledBedOfFiveThousandSpheresOnAStillPlateForHundredTimeUnits) {
  Scene s = testing::small_scene(5000, 30.0, 0.0, 0.3);  // N = 5.0
  s.tc_duration = 1e-2;
  Simulation sim(s, make_initial_layer(s));
  const auto budget = static_cast<std::uint64_t>(12.0 * 5000 * 100.0 / s.tc_duration);
  ASSERT_TRUE(run_within_budget(sim, 100.0, budget));
  expect_sound(sim);
  double top = 0.0, kinetic = 0.0;
  for (const Vec3& r : sim.positions_at(sim.time())) top = std::max(top, r.z());
  for (const Vec3& v : sim.velocities_at(sim.time())) kinetic += 0.5 * v.squaredNorm();
  EXPECT_LT(top, 7.0);             // settled: the lattice started up to 9.2 D high
  EXPECT_LT(kinetic / 5000, 1e-2);  // and nearly still
}

}  // namespace
}  // namespace granular
