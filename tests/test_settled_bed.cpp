// The worst case of a hard-sphere code: a settled bed on a still plate
// (docs/testing.md), 2000 spheres about 5.5 layers deep for 100 time units. The depth
// sets the load on the bottom layer, where the chatter is worst; the width only
// how many cages chatter at once, so the box is as narrow as keeps a bed of
// many spheres across (19 D; with 5000 spheres in 30 D the test took four
// minutes of a core of the 2-core machine). Every sphere chatters in a cage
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

TEST(SettledBed, SettledBedOfTwoThousandSpheresOnAStillPlateForHundredTimeUnits) {
  constexpr std::int64_t n = 2000;
  Scene s = testing::small_scene(n, 19.0, 0.0, 0.3);  // 5.5 spheres per D^2, as 5000 in 30 D
  s.tc_duration = 1e-2;
  Simulation sim(s, make_initial_layer(s));
  const auto budget = static_cast<std::uint64_t>(12.0 * n * 100.0 / s.tc_duration);
  ASSERT_TRUE(run_within_budget(sim, 100.0, budget));
  expect_sound(sim);
  double top = 0.0, kinetic = 0.0;
  for (const Vec3& r : sim.positions_at(sim.time())) top = std::max(top, r.z());
  for (const Vec3& v : sim.velocities_at(sim.time())) kinetic += 0.5 * v.squaredNorm();
  EXPECT_LT(top, 7.0);             // settled: the lattice started up to 9.2 D high
  EXPECT_LT(kinetic / n, 1e-2);  // and nearly still
}

}  // namespace
}  // namespace granular
