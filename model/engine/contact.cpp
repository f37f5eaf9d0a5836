#include "model/engine/contact.hpp"

#include <algorithm>
#include <cmath>

namespace granular {

ContactOutcome resolve_contact(ContactBody& one, ContactBody& two, const Vec3& n,
                               const ContactLaw& law, bool elastic) {
  const double inv_m12 = one.inv_mass + two.inv_mass;
  const double inv_mt = inv_m12 + one.radius * one.radius * one.inv_inertia +
                        two.radius * two.radius * two.inv_inertia;

  const Vec3 u = one.velocity - two.velocity - (one.radius * one.spin + two.radius * two.spin).cross(n);
  const double un = u.dot(n);
  const Vec3 ut = u - un * n;

  ContactOutcome out;
  out.approach_speed = -un;
  out.restitution = (elastic || un >= 0.0) ? 1.0 : law.restitution(-un);
  // Rebound speed: -e u.n on approach; a contact accepted while already separating
  // (a grazing plate touch) keeps its speed. Either is lifted to the floor.
  const double natural = un < 0.0 ? -out.restitution * un : un;
  const double rebound = std::max(natural, law.min_rebound_speed);
  out.floored = rebound > natural;
  if (out.floored) out.floor_energy = 0.5 * (rebound * rebound - natural * natural) / inv_m12;
  const double jn = (rebound - un) / inv_m12;  // >= 0

  // 1 + beta = min(1 + beta0, mu |J_n| / (m_t |u_t|)), formed directly: going
  // through beta = -1 + ... would lose the sliding impulse to cancellation.
  const double ut_norm = ut.norm();
  const double sticking_factor = 1.0 + law.beta0;
  const double sliding_factor = ut_norm > 0.0 ? law.mu * jn * inv_mt / ut_norm : sticking_factor;
  out.sticking = sticking_factor <= sliding_factor;
  const double one_plus_beta = out.sticking ? sticking_factor : sliding_factor;
  const Vec3 jt = ut_norm > 0.0 && !elastic ? Vec3(-one_plus_beta / inv_mt * ut) : Vec3::Zero();

  out.impulse = jn * n + jt;
  // u' = u + J_n/m12 + J_t/m_t: the normal and tangential mobilities of the contact point.
  const Vec3 u_after = u + inv_m12 * jn * n + inv_mt * jt;
  out.energy_loss = -0.5 * out.impulse.dot(u + u_after);
  const Vec3 n_cross_j = n.cross(out.impulse);
  one.velocity += one.inv_mass * out.impulse;
  two.velocity -= two.inv_mass * out.impulse;
  one.spin -= one.radius * one.inv_inertia * n_cross_j;
  two.spin -= two.radius * two.inv_inertia * n_cross_j;
  return out;
}

double kinetic_energy(const ContactBody& b) {
  double e = 0.0;
  if (b.inv_mass > 0.0) e += 0.5 * b.velocity.squaredNorm() / b.inv_mass;
  if (b.inv_inertia > 0.0) e += 0.5 * b.spin.squaredNorm() / b.inv_inertia;
  return e;
}

}  // namespace granular
