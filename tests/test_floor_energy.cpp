// The energy counters of Diagnostics. The energy the rebound floor adds
// (regularisation.min_rebound_speed), floor_energy, the sum over its kicks of
// 1/2 m12 (s^2 - s_natural^2), checked on a hand-placed head-on pair whose
// natural rebound is below the floor; and the energy the contacts dissipate,
// collision_loss, checked against the kinetic energy an inelastic gas loses.
// Both kept in the checkpoint (NaN in a checkpoint written before they were
// counted).
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>

#include "model/io/hdf5_file.hpp"
#include "model/run/checkpoint.hpp"
#include "support.hpp"

namespace granular {
namespace {

// Two equal spheres in the periodic cube (no gravity, no plate, no walls),
// approaching head-on along x at relative speed u, centres 1.2 D apart.
struct Pair {
  Scene scene;
  Particles particles;
};

Pair head_on_pair(double u, double floor) {
  Pair p;
  Scene& s = p.scene;
  s.container = Container::periodic_gas;
  s.box = 8.0;
  s.particles = 2;
  s.diameter_spread = 0.0;
  s.gamma = 0.0;
  s.contact.min_rebound_speed = floor;
  p.particles = {testing::sphere(Vec3(3.0, 4.0, 4.0), Vec3(0.5 * u, 0.0, 0.0)),
                 testing::sphere(Vec3(4.2, 4.0, 4.0), Vec3(-0.5 * u, 0.0, 0.0))};
  return p;
}

TEST(FloorEnergy, AHeadOnPairBelowTheFloorGainsExactlyHalfM12TimesTheDifferenceOfSquares) {
  const double u = 0.002, floor = 0.01;
  const Pair pair = head_on_pair(u, floor);
  Simulation sim(pair.scene, pair.particles);
  const double before = testing::kinetic_energy(sim.particles(), sim.velocities_at(0.0));
  sim.run_until(0.2 / u + 1.0);  // the contact at t = 100, then separation
  ASSERT_EQ(sim.counts().pair, 1u);
  ASSERT_EQ(sim.diagnostics().floor_kicks, 1u);

  const double natural = pair.scene.contact.restitution(u) * u;  // e(u) u < floor: the floor lifts it
  ASSERT_LT(natural, floor);
  const double m12 = 0.5;  // two spheres of mass 1
  const double expected = 0.5 * m12 * (floor * floor - natural * natural);
  EXPECT_NEAR(sim.diagnostics().floor_energy, expected, 1e-15 * expected);
  // The kinetic energy after the contact is that of the law's rebound plus it
  // (head-on: no spin, no tangential impulse): before, 1/2 m12 u^2.
  const double after = testing::kinetic_energy(sim.particles(), sim.velocities_at(sim.time()));
  const double natural_after = 0.5 * m12 * natural * natural;
  EXPECT_NEAR(after - (before - 0.5 * m12 * u * u + natural_after), expected, 1e-12 * expected);
  // And the spheres separate at the floor's speed.
  const std::vector<Vec3> v = sim.velocities_at(sim.time());
  EXPECT_NEAR(v[1].x() - v[0].x(), floor, 1e-15);
}

TEST(FloorEnergy, ARecoilAboveTheFloorAddsNothing) {
  const double u = 0.1;
  const Pair pair = head_on_pair(u, 0.01);
  Simulation sim(pair.scene, pair.particles);
  sim.run_until(0.2 / u + 1.0);
  ASSERT_EQ(sim.counts().pair, 1u);
  EXPECT_EQ(sim.diagnostics().floor_kicks, 0u);
  EXPECT_EQ(sim.diagnostics().floor_energy, 0.0);
}

TEST(FloorEnergy, IsKeptInTheCheckpointAndUnknownInOneWrittenBeforeIt) {
  testing::TempFolder tmp;
  const Pair pair = head_on_pair(0.002, 0.01);
  Simulation sim(pair.scene, pair.particles);
  sim.run_until(101.0);
  ASSERT_GT(sim.diagnostics().floor_energy, 0.0);
  const std::string path = tmp.str("checkpoint.h5");
  save_checkpoint(path, sim, {});
  EXPECT_EQ(read_diagnostics(H5File::open_read(path)).floor_energy, sim.diagnostics().floor_energy);
  EXPECT_EQ(load_checkpoint(path, pair.scene).simulation.diagnostics().floor_energy,
            sim.diagnostics().floor_energy);

  // The attribute removed, as a checkpoint of an older build lacks it.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Adelete(file, "floor_energy"), 0);
  H5Fclose(file);
  EXPECT_TRUE(std::isnan(read_diagnostics(H5File::open_read(path)).floor_energy));
}

// An inelastic, frictional gas in the periodic cube (no gravity, no plate):
// every joule it loses is lost at a contact, so the kinetic energy it has lost
// is the collision loss, to round-off; with the floor on, net of what it added.
TEST(CollisionLoss, IsTheKineticEnergyAnInelasticGasLoses) {
  for (const double floor : {0.0, 0.05}) {
    testing::Gas gas = testing::make_gas(6, 0.3, 1.0, 7);
    gas.scene.contact.restitution.epsilon = 0.7;
    gas.scene.contact.mu = 0.5;
    gas.scene.contact.min_rebound_speed = floor;
    Simulation sim(gas.scene, gas.particles);
    const double before = testing::kinetic_energy(sim.particles(), sim.velocities_at(0.0));
    sim.run_until(5.0);
    ASSERT_GT(sim.counts().pair, 1000u) << "floor " << floor;
    const double after = testing::kinetic_energy(sim.particles(), sim.velocities_at(sim.time()));
    ASSERT_LT(after, 0.5 * before) << "floor " << floor;  // it has cooled: the loss is no round-off
    EXPECT_NEAR(sim.diagnostics().collision_loss, before - after, 1e-11 * before) << "floor " << floor;
    if (floor > 0.0) {
      EXPECT_GT(sim.diagnostics().floor_kicks, 0u);
    }
  }
}

TEST(CollisionLoss, IsKeptInTheCheckpointAndUnknownInOneWrittenBeforeIt) {
  testing::TempFolder tmp;
  const Pair pair = head_on_pair(0.1, 0.0);
  Simulation sim(pair.scene, pair.particles);
  sim.run_until(3.0);
  ASSERT_EQ(sim.counts().pair, 1u);
  const double u = 0.1, e = pair.scene.contact.restitution(u), m12 = 0.5;
  EXPECT_NEAR(sim.diagnostics().collision_loss, 0.5 * m12 * (1.0 - e * e) * u * u, 1e-15);
  const std::string path = tmp.str("checkpoint.h5");
  save_checkpoint(path, sim, {});
  EXPECT_EQ(read_diagnostics(H5File::open_read(path)).collision_loss, sim.diagnostics().collision_loss);
  EXPECT_EQ(load_checkpoint(path, pair.scene).simulation.diagnostics().collision_loss,
            sim.diagnostics().collision_loss);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Adelete(file, "collision_loss"), 0);
  H5Fclose(file);
  EXPECT_TRUE(std::isnan(read_diagnostics(H5File::open_read(path)).collision_loss));
}

}  // namespace
}  // namespace granular
