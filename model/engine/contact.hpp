#pragma once
// The collision operator: one instantaneous binary contact between two rigid
// spheres, or a sphere and a wall or the plate (Walton's operator, ref. [10] of
// Bizon et al. 1998, as docs/model.md writes it).
//
// Sphere 1 and body 2 touch with unit normal n pointing from 2 to 1. With radii
// R_i, inverse masses 1/m_i and inverse moments of inertia 1/I_i (all zero for a
// wall or the plate, whose velocity is v2), the contact velocity is
//   u = v1 - v2 - (R1 w1 + R2 w2) x n,   u_n = (u.n) n,   u_t = u - u_n.
// The impulse J on sphere 1 (-J on body 2) is
//   J_n = m12 (s - u.n) n          with s the rebound speed, s = e |u.n| on approach,
//   J_t = -m_t (1 + beta) u_t,     beta = min(beta0, -1 + mu |J_n| / (m_t |u_t|)),
//   1/m12 = 1/m1 + 1/m2,  1/m_t = 1/m12 + R1^2/I1 + R2^2/I2,
// so that u_n' = -e u_n, and u_t' = -beta u_t: sticking (beta = beta0, a rolling
// contact) or sliding (|J_t| = mu |J_n|, Coulomb). For equal solid spheres
// m_t = m12 q/(1+q) with q = 2/5, and the rule is the familiar
// beta = min(beta0, -1 + mu (1+e)(1+1/q)|u_n|/|u_t|).
// Then v1 += J/m1, v2 -= J/m2, w_i -= R_i (n x J)/I_i.
//
// Contract: linear momentum and angular momentum about the contact point are
// conserved; kinetic energy never increases unless a rebound floor lifts a
// slower rebound (see ContactLaw::min_rebound_speed); |J_t| <= mu |J_n|.
#include "model/engine/restitution.hpp"
#include "model/engine/vec3.hpp"

namespace granular {

// One side of a contact. A wall or the plate: inv_mass = inv_inertia = 0,
// radius = 0, spin = 0, velocity = its own velocity.
struct ContactBody {
  Vec3 velocity = Vec3::Zero();
  Vec3 spin = Vec3::Zero();
  double radius = 0.0;
  double inv_mass = 0.0;
  double inv_inertia = 0.0;
};

struct ContactLaw {
  RestitutionLaw restitution;
  double mu = 0.5;      // sliding friction coefficient
  double beta0 = 0.35;  // rotational restitution of a sticking contact
  // Rebound floor, a named regularisation (docs/model.md): the normal
  // separation speed after the contact is at least this (sqrt(gD)). Zero turns it
  // off. It bounds the rate of a Zeno sequence (a sphere resting on the plate) at
  // (1 + Gamma) g / (2 floor) contacts per unit time, where the exact law would
  // need infinitely many.
  double min_rebound_speed = 0.0;
};

struct ContactOutcome {
  Vec3 impulse = Vec3::Zero();  // J on sphere 1
  double approach_speed = 0.0;  // -u.n before the contact (> 0 on approach)
  double restitution = 1.0;     // the e that was used
  bool sticking = false;        // beta = beta0 branch
  bool floored = false;         // the rebound floor lifted the rebound speed
  // What the floor added to the kinetic energy of the normal relative motion,
  // 1/2 m12 (s^2 - s_natural^2) with s the floored rebound speed and s_natural
  // the law's (m g D); 0 when not floored. For a pair or a wall it is the
  // kinetic energy after the contact less that after the law's own rebound
  // (the normal parts: a floored sliding contact's tangential impulse is
  // larger too); at the moving plate the lab frame adds the plate's work on
  // the extra impulse, m (s - s_natural) v_plate.
  double floor_energy = 0.0;
  // The kinetic energy the contact took from the bodies, -J.(u + u')/2 with u
  // and u' the contact velocity before and after (m g D). It depends on u only,
  // not on the frame, so at the moving plate it is the loss the plate's frame
  // sees: what the contact dissipates, net of what the floor added.
  double energy_loss = 0.0;
};

// Applies the contact to both bodies in place. `elastic` makes it dissipate
// nothing, e = 1 and no tangential impulse (the TC regularisation: an energy-
// conserving contact, as the smooth elastic spheres of Luding & McNamara 1998).
ContactOutcome resolve_contact(ContactBody& one, ContactBody& two, const Vec3& normal,
                               const ContactLaw& law, bool elastic = false);

// Kinetic energy (translational + rotational) of one body, for tests and diagnostics.
double kinetic_energy(const ContactBody& body);

}  // namespace granular
