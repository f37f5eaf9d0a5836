#include "model/contact.hpp"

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
  const double jn = (rebound - un) / inv_m12;  // >= 0

  const double ut_norm = ut.norm();
  double beta = law.beta0;
  if (ut_norm > 0.0) beta = std::min(law.beta0, -1.0 + law.mu * jn * inv_mt / ut_norm);
  out.sticking = beta == law.beta0;
  const Vec3 jt = ut_norm > 0.0 ? Vec3(-(1.0 + beta) / inv_mt * ut) : Vec3::Zero();

  out.impulse = jn * n + jt;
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
