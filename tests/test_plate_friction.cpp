// Friction through the whole engine: a ball thrown sideways onto a still plate
// (Gamma = 0). Walton's operator (model/engine/contact.hpp) leaves the contact
// point's tangential velocity at -beta0 times its value when the contact sticks,
// and takes mu |J_n| of tangential impulse when it slides; the spin is what that
// impulse's torque gives. The expected numbers are worked out here from the
// paper's law (docs/model.md), not from the engine's code.
#include <gtest/gtest.h>

#include <cmath>

#include "model/engine/simulation.hpp"
#include "model/engine/units.hpp"
#include "support.hpp"

namespace granular {
namespace {

struct Bounce {
  double t = 0.0;            // the contact's time
  Vec3 before, after, spin;  // velocity just before and after, spin after
};

// The ball starts 1e-3 D above a still plate, moving at (vx, 0, vz), spinning at wy about y.
Bounce first_plate_contact(double vx, double vz, double wy = 0.0) {
  Scene s = testing::small_scene(1, 40.0, 0.0, 0.3);
  Particle ball = testing::sphere(Vec3(20.0, 20.0, 0.5 + 1e-3), Vec3(vx, 0.0, vz));
  ball.spin = Vec3(0.0, wy, 0.0);
  Simulation sim(s, {ball});
  while (sim.counts().plate == 0) {
    EXPECT_LT(sim.counts().all(), 1000u) << "no plate contact";
    if (sim.counts().all() >= 1000u) return {};
    sim.step();
  }
  const Particle& p = sim.particles()[0];
  return {sim.time(), Vec3(vx, 0.0, vz - gravity * sim.time()), p.velocity_at(sim.time(), gravity), p.spin};
}

// The paper's normal restitution at approach speed v (alpha 0.75, v0 1, epsilon 0.7).
double paper_restitution(double v) { return v < 1.0 ? 1.0 - 0.3 * std::pow(v, 0.75) : 0.7; }

TEST(PlateFriction, ASlowSidewaysBallSticksAndLeavesWithMinusBeta0OfItsContactVelocity) {
  const Bounce b = first_plate_contact(1.0, -2.0);
  ASSERT_GT(b.t, 0.0);
  const double R = 0.5, inertia = 0.1;  // m = 1, I = m d^2 / 10
  const double u_n = -b.before.z();
  // Sticking needs beta0 <= -1 + mu |J_n| / (m_t |u_t|) with 1/m_t = 1/m + R^2/I = 3.5:
  // 1.35 <= 0.5 * 1.7 * 3.5 * u_n / 1, true for u_n = 2.
  ASSERT_LE(1.35, 0.5 * (1.0 + paper_restitution(u_n)) * 3.5 * u_n);
  EXPECT_NEAR(b.after.z(), paper_restitution(u_n) * u_n, 1e-12);
  // The contact point's velocity, v + w x (-R n) with n = z: u_t = v_x - R w_y.
  const double u_t_after = b.after.x() - R * b.spin.y();
  EXPECT_NEAR(u_t_after, -0.35 * 1.0, 1e-12);
  // J_t = -m_t (1 + beta0) u_t on the ball; its torque about the centre, (-R n) x J_t, spins it about +y.
  const double J_t = -(1.0 / 3.5) * 1.35 * 1.0;
  EXPECT_NEAR(b.after.x(), 1.0 + J_t, 1e-12);
  EXPECT_NEAR(b.spin.y(), -R * J_t / inertia, 1e-12);
  EXPECT_NEAR(b.spin.x(), 0.0, 1e-15);
  EXPECT_NEAR(b.spin.z(), 0.0, 1e-15);
  EXPECT_NEAR(b.after.y(), 0.0, 1e-15);
}

// Backspin larger than the roll: the contact point moves backwards (u_t = 1 - 0.5 * 4 = -1),
// so the impulse pushes the ball forwards and the spin falls, and the sign of the spin's
// part of the contact velocity is tested too.
TEST(PlateFriction, ABallWithBackspinSticksAndItsContactPointReverses) {
  const Bounce b = first_plate_contact(1.0, -2.0, 4.0);
  ASSERT_GT(b.t, 0.0);
  const double R = 0.5, inertia = 0.1;
  const double u_t = 1.0 - R * 4.0;  // -1
  EXPECT_NEAR(b.after.x() - R * b.spin.y(), -0.35 * u_t, 1e-12);
  const double J_t = -(1.0 / 3.5) * 1.35 * u_t;  // +0.386: forwards
  EXPECT_NEAR(b.after.x(), 1.0 + J_t, 1e-12);
  EXPECT_NEAR(b.spin.y(), 4.0 - R * J_t / inertia, 1e-12);
}

TEST(PlateFriction, AFastSidewaysBallSlidesWithMuTimesTheNormalImpulse) {
  const Bounce b = first_plate_contact(10.0, -2.0);
  ASSERT_GT(b.t, 0.0);
  const double R = 0.5, inertia = 0.1;
  const double u_n = -b.before.z(), e = paper_restitution(u_n);
  ASSERT_GT(1.35, 0.5 * (1.0 + e) * 3.5 * u_n / 10.0);  // not sticking
  const double J_n = (1.0 + e) * u_n, J_t = -0.5 * J_n;  // Coulomb: |J_t| = mu |J_n|, against u_t
  EXPECT_NEAR(b.after.z(), e * u_n, 1e-12);
  EXPECT_NEAR(b.after.x(), 10.0 + J_t, 1e-12);
  EXPECT_NEAR(b.spin.y(), -R * J_t / inertia, 1e-12);
  // Still sliding forward after it: the contact point keeps its direction.
  EXPECT_GT(b.after.x() - R * b.spin.y(), 0.0);
}

}  // namespace
}  // namespace granular
