// Physics validation: the engine against published results and an independent
// solution, each with its source and tolerance beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "reference/bouncing_ball.hpp"
#include "reference/hard_sphere_theory.hpp"
#include "support.hpp"

namespace granular {
namespace {

double kinetic_energy(const Simulation& sim) {
  double e = 0.0;
  for (const Vec3& v : sim.velocities_at(sim.time())) e += 0.5 * v.squaredNorm();
  return e;
}

void run_pair_collisions(Simulation& sim, std::uint64_t collisions) {
  const std::uint64_t target = sim.counts().pair + collisions;
  while (sim.counts().pair < target) sim.step();
}

// The same spheres, brought to the current time, under another scene.
Simulation continue_under(const Simulation& sim, const Scene& scene) {
  Particles ps = sim.particles();
  for (Particle& p : ps) p.advance_to(sim.time(), 0.0);
  return Simulation(scene, std::move(ps), sim.time());
}

TEST(Validation, ElasticHardSpheresConserveEnergyOverAMillionCollisions) {
  auto gas = testing::make_gas(8, 0.3, 1.0, 3);
  Simulation sim(gas.scene, gas.particles);
  const double before = kinetic_energy(sim);
  run_pair_collisions(sim, 1'000'000);
  std::ostringstream change;
  change << std::scientific << kinetic_energy(sim) / before - 1.0;
  ::testing::Test::RecordProperty("relative_energy_change", change.str());
  EXPECT_NEAR(kinetic_energy(sim) / before, 1.0, 1e-10);
  testing::expect_sound(sim);
}

// Collisional pressure of elastic hard spheres against Carnahan & Starling,
// J. Chem. Phys. 51, 635 (1969): p - n kT = n kT (Z - 1). The virial theorem gives
// the collisional part from the contacts, p_c = sum(r_12 . J_1) / (3 V t).
// Tolerance 1%: CS agrees with simulation to about 0.3% up to phi = 0.4, the
// finite-size correction at N = 1000 is O(1/N), and 2e6 contacts make the
// statistical error about 0.2%.
void expect_carnahan_starling(double phi) {
  auto gas = testing::make_gas(10, phi, 1.0, 5);
  Simulation sim(gas.scene, gas.particles);
  run_pair_collisions(sim, 200'000);  // melt the lattice
  const double t0 = sim.time(), w0 = sim.diagnostics().pair_virial;
  run_pair_collisions(sim, 2'000'000);
  const double volume = std::pow(gas.scene.box, 3);
  const double measured = (sim.diagnostics().pair_virial - w0) / (3.0 * volume * (sim.time() - t0));
  const double n = 1000 / volume;
  const double expected = reference::carnahan_starling_collisional_pressure(n, 1.0);
  EXPECT_NEAR(measured / expected, 1.0, 0.01) << "phi = " << phi;
  ::testing::Test::RecordProperty("relative_error_phi_" + std::to_string(phi), std::to_string(measured / expected - 1.0));
}

TEST(Validation, CollisionalPressureMatchesCarnahanStarlingAtPhi02) { expect_carnahan_starling(0.2); }
TEST(Validation, CollisionalPressureMatchesCarnahanStarlingAtPhi04) { expect_carnahan_starling(0.4); }

// Homogeneous cooling of smooth spheres at constant e = 0.9 (dilute, phi = 0.05):
// Haff's law T(t) = T0 / (1 + t/tau)^2 with 1/tau = (1 - e^2) omega_E(T0) / 6,
// omega_E the Enskog collision frequency with the Carnahan-Starling contact value
// (P. K. Haff, J. Fluid Mech. 134, 401 (1983); derivation in
// tests/reference/hard_sphere_theory.hpp). Tolerance 3% on T at t = tau and
// t = 2 tau: the Sonine correction shifts the cooling rate by about 0.3% at e = 0.9
// (van Noije & Ernst, Granular Matter 1, 57 (1998)), and over 4 seeds of 1000
// spheres the mean temperature fluctuates by about 1.5%.
TEST(Validation, HomogeneousCoolingFollowsHaffsLaw) {
  const double e = 0.9, phi = 0.05;
  double ratio_tau = 0.0, ratio_2tau = 0.0, collisions_ratio = 0.0;
  const int seeds = 4;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto gas = testing::make_gas(10, phi, 1.0, 100 + seed);
    Simulation elastic(gas.scene, gas.particles);
    run_pair_collisions(elastic, 20'000);  // melt the lattice into a homogeneous gas
    Scene cooling = gas.scene;
    cooling.contact.restitution = {e, 1.0, 1e-12};  // e(v) = epsilon at every speed
    Simulation sim = continue_under(elastic, cooling);
    const double t_start = sim.time();
    const double T0 = 2.0 * kinetic_energy(sim) / (3.0 * 1000);
    const double n = 1000 / std::pow(gas.scene.box, 3);
    const double tau = reference::haff_time(e, n, T0);
    const std::uint64_t c0 = sim.counts().pair;
    sim.run_until(t_start + tau);
    ratio_tau += 2.0 * kinetic_energy(sim) / 3000 / reference::haff_temperature(tau, e, n, T0);
    sim.run_until(t_start + 2 * tau);
    ratio_2tau += 2.0 * kinetic_energy(sim) / 3000 / reference::haff_temperature(2 * tau, e, n, T0);
    collisions_ratio += 2.0 * (sim.counts().pair - c0) / 1000.0 /
                        reference::haff_collisions_per_particle(2 * tau, e, n, T0);
  }
  ::testing::Test::RecordProperty("T_over_haff_at_tau", std::to_string(ratio_tau / seeds));
  ::testing::Test::RecordProperty("T_over_haff_at_2tau", std::to_string(ratio_2tau / seeds));
  ::testing::Test::RecordProperty("collisions_over_enskog", std::to_string(collisions_ratio / seeds));
  EXPECT_NEAR(ratio_tau / seeds, 1.0, 0.03);
  EXPECT_NEAR(ratio_2tau / seeds, 1.0, 0.03);
  EXPECT_NEAR(collisions_ratio / seeds, 1.0, 0.03);  // the Enskog rate, integrated
}

// One ball on the vibrated plate at constant e and mu = 0: every bounce equals
// the bouncing-ball map solved independently (tests/reference, GSL root
// finding), to 1e-9 over 100 bounces. Gamma = 1.05, e = 0.8 is inside the
// window 0.35 = pi(1-e)/(1+e) < Gamma < 1.07 where the map's period-one orbit is
// stable, so the comparison is not spoiled by chaos amplifying round-off, and
// above 1, so the ball never comes to rest.
TEST(Validation, OneBallMatchesTheBouncingBallMapOverHundredBounces) {
  Scene s = testing::small_scene(1, 3.0, 1.05, 0.3);
  s.contact.restitution = {0.8, 1.0, 1e-12};
  s.contact.mu = 0.0;
  s.contact.min_rebound_speed = 0.0;
  const double z0 = 1.5;
  Simulation sim(s, {testing::sphere(Vec3(1.5, 1.5, z0), Vec3::Zero())});

  reference::BouncingBallParameters ref;
  ref.plate_amplitude = sim.drive().amplitude;
  ref.plate_angular_frequency = sim.drive().omega;
  ref.restitution = 0.8;
  ref.rest_speed_threshold = 0.0;
  const auto impacts = reference::compute_bouncing_ball_impacts(ref, {0.0, z0 - 0.5, 0.0}, 100).impacts;
  ASSERT_EQ(impacts.size(), 100u);
  for (std::size_t k = 0; k < impacts.size(); ++k) {
    while (sim.counts().plate == k) sim.step();
    const Particle& p = sim.particles()[0];
    EXPECT_NEAR(p.time, impacts[k].time, 1e-9) << "bounce " << k;
    EXPECT_NEAR(p.velocity.z(), impacts[k].ball_velocity_after, 1e-9) << "bounce " << k;
  }
}

}  // namespace
}  // namespace granular
