// The engine's clock (simulation.hpp, "The clock"): the stored times are
// counted from an origin that moves on in exact steps, so that their round-off
// does not grow with the run, and the plate is carried by its phase at the
// origin (PlateDrive::at_origin). Checked here: the phase against an exact
// reference, a shift that changes no bit of a run, the clock held below its
// span, and a checkpoint written after a shift that resumes exactly. The
// physics a million cycles in is checked in test_hard_cases.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "model/run/checkpoint.hpp"
#include "support.hpp"

namespace granular {
namespace {

// omega t for omega of 53 bits and t = m 2^13 with m < 2^11 has at most 64
// bits, so it is exact in an x87 (or wider) long double, whose sinl and cosl
// then give the reference to ~1e-19.
static_assert(std::numeric_limits<long double>::digits >= 64, "the reference needs a 64-bit significand");

TEST(PlatePhase, IsOmegaTModuloTwoPiToAFewUlpsOfPi) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> omega_of(0.3, 3.0);
  double worst_reduced = 0.0, worst_plain = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double omega = omega_of(rng);
    const double t = static_cast<double>(1 + rng() % 2047) * Simulation::clock_step;
    const long double exact = static_cast<long double>(omega) * static_cast<long double>(t);
    const double phase = PlateDrive::reduced_phase(omega, t);
    ASSERT_LE(std::abs(phase), std::acos(-1.0) * (1.0 + 1e-15)) << omega << " " << t;
    const double error = std::max(std::abs(std::sin(phase) - static_cast<double>(sinl(exact))),
                                  std::abs(std::cos(phase) - static_cast<double>(cosl(exact))));
    worst_reduced = std::max(worst_reduced, error);
    worst_plain = std::max(worst_plain, std::abs(std::sin(omega * t) - static_cast<double>(sinl(exact))));
  }
  std::printf("worst |sin| error: reduced phase %.2e, sin(omega t) %.2e\n", worst_reduced, worst_plain);
  EXPECT_LE(worst_reduced, 4e-16);
  EXPECT_GT(worst_plain, 1e-13);  // what one absolute clock would carry at these times
  EXPECT_EQ(PlateDrive::reduced_phase(1.3, 0.0), 0.0);
}

TEST(PlatePhase, APlateOnAShiftedClockIsTheSamePlate) {
  const PlateDrive d = PlateDrive::from_gamma_frequency(3.0, 0.19);
  const double t0 = Simulation::clock_step;  // small enough that the absolute phase is good to ~1e-12
  const PlateDrive shifted = d.at_origin(t0);
  for (const double s : {0.0, 0.37, 1.5, 100.25, 8000.0}) {
    EXPECT_NEAR(shifted.height(s), d.height(t0 + s), 1e-11 * d.amplitude) << s;
    EXPECT_NEAR(shifted.velocity(s), d.velocity(t0 + s), 1e-11 * d.amplitude * d.omega) << s;
  }
  EXPECT_EQ(d.at_origin(0.0).height(0.3), d.height(0.3));
}

// A few elastic, smooth spheres thrown about over a still plate (Gamma = 0, so
// the plate is the same on every clock; elastic, so that they never come to
// rest and chatter at the rebound floor), started at t0 and at t0 + 3 clock steps: the later
// start shifts its clock by exactly 3 steps at once, so both run the same bits
// on the same local clock, through the shifts that both then make.
Particles thrown_spheres(double t0) {
  Particles ps;
  for (int k = 0; k < 6; ++k) {
    Particle p = testing::sphere(Vec3(0.8 + 0.9 * k, 1.0 + 0.5 * k, 1.0 + 0.7 * k),
                                 Vec3(0.9 - 0.3 * k, 0.2 * k - 0.5, 0.4 * k));
    p.time = t0;
    ps.push_back(p);
  }
  return ps;
}

Scene still_plate_scene() {
  Scene s = testing::small_scene(6, 6.0, 0.0, 0.3);
  s.contact.restitution.epsilon = 1.0;
  s.contact.mu = 0.0;
  return s;
}

void expect_same_states(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.local_time(), b.local_time());
  EXPECT_EQ(a.positions_now(), b.positions_now());  // on the local clock: the same bits, whatever the origin
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles()[i].position, b.particles()[i].position) << i;
    EXPECT_EQ(a.particles()[i].velocity, b.particles()[i].velocity) << i;
    EXPECT_EQ(a.particles()[i].spin, b.particles()[i].spin) << i;
    EXPECT_EQ(a.particles()[i].time, b.particles()[i].time) << i;
  }
}

TEST(Clock, AShiftChangesNoBitOfTheRun) {
  const Scene s = still_plate_scene();
  const double t0 = 9000.25, later = 3.0 * Simulation::clock_step;
  Simulation a(s, thrown_spheres(t0), t0);
  Simulation b(s, thrown_spheres(t0 + later), t0 + later);
  EXPECT_EQ(a.clock_origin(), 0.0);
  EXPECT_EQ(b.clock_origin(), later);
  const double duration = 2.0 * Simulation::clock_span;  // both shift on the way, at the same events
  std::uint64_t origins_seen = 0;
  double origin = a.clock_origin();
  for (int k = 1; k <= 200; ++k) {
    a.run_until(t0 + k * duration / 200);
    b.run_until(t0 + later + k * duration / 200);
    ASSERT_LT(a.local_time(), Simulation::clock_span);
    ASSERT_EQ(b.clock_origin() - a.clock_origin(), later);
    if (a.clock_origin() != origin) ++origins_seen, origin = a.clock_origin();
  }
  EXPECT_GE(origins_seen, 3u);
  EXPECT_EQ(std::fmod(a.clock_origin(), Simulation::clock_step), 0.0);
  EXPECT_GT(a.counts().plate, 1000u);
  expect_same_states(a, b);
  EXPECT_EQ(b.time() - a.time(), later);
}

TEST(Clock, ACheckpointWrittenAfterAShiftResumesExactly) {
  testing::TempFolder tmp;
  const Scene s = still_plate_scene();
  const double t0 = 16000.5, t1 = 16500.0, t2 = 17000.0;
  Simulation straight(s, thrown_spheres(t0), t0);
  straight.run_until(t1);
  ASSERT_GT(straight.clock_origin(), 0.0);
  const std::string path = tmp.str("checkpoint.h5");
  save_checkpoint(path, straight, {});
  Restored resumed = load_checkpoint(path, s);
  EXPECT_EQ(resumed.simulation.clock_origin(), straight.clock_origin());
  EXPECT_EQ(resumed.simulation.time(), straight.time());
  straight.run_until(t2);
  resumed.simulation.run_until(t2);
  expect_same_states(straight, resumed.simulation);
}

}  // namespace
}  // namespace granular
