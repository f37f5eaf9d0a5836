// Reference (test oracle) kinetic theory for monodisperse hard spheres. Independent of
// the simulation engine.
//
// Units: sphere diameter sigma = 1, particle mass m = 1. Temperature means the
// granular temperature T = k_B T = m <c^2> / 3 (energy units), with c the peculiar
// velocity (velocity minus the local mean flow). Number density n, packing fraction
// phi = n pi sigma^3 / 6.
//
// Sources
//   [CS]  N. F. Carnahan and K. E. Starling, J. Chem. Phys. 51, 635 (1969).
//   [CC]  S. Chapman and T. G. Cowling, The Mathematical Theory of Non-Uniform Gases,
//         3rd ed. (Cambridge, 1970), ch. 16 (Enskog dense-gas theory; collision rate).
//   [H]   P. K. Haff, J. Fluid Mech. 134, 401 (1983) (homogeneous cooling, T ~ t^-2).
//   [BP]  N. V. Brilliantov and T. Poeschel, Kinetic Theory of Granular Gases
//         (Oxford, 2004), ch. 6 (Enskog frequency and Haff's law for constant e).
//
// Haff coefficient, derived (smooth spheres, constant restitution e, 3-D):
//   A collision with unit normal n and relative velocity g = v1 - v2 (approaching:
//   g.n > 0) changes v1 -> v1 - (1+e)/2 (g.n) n, v2 -> v2 + (1+e)/2 (g.n) n; the
//   kinetic energy lost is that of the relative normal motion with reduced mass m/2:
//       dE = (1 - e^2) (m/4) (g.n)^2.
//   Collisions sample (g, n) with weight Theta(g.n) (g.n) times the Maxwellian of g.
//   In a Maxwellian each Cartesian component of g is Gaussian with variance
//   s^2 = 2T/m, and for isotropic n the projection x = g.n has that same 1-D
//   distribution, so the mean over collisions is
//       <(g.n)^2>_coll = int_0^inf x^3 e^{-x^2/2s^2} dx / int_0^inf x e^{-x^2/2s^2} dx
//                      = 2 s^4 / s^2 = 2 s^2 = 4 T/m,
//   hence <dE>_coll = (1 - e^2) T. The number of collision events per particle per unit
//   time is omega_E/2 (omega_E counts each collision for both partners), so with the
//   energy per particle 3T/2:
//       d(3T/2)/dt = -(omega_E/2) (1 - e^2) T   =>   dT/dt = -(1 - e^2) omega_E(T) T / 3.
//   Since omega_E ~ sqrt(T): omega_E(T) = omega_E(T0) sqrt(T/T0), the solution is
//       T(t) = T0 / (1 + t/tau)^2,    1/tau = (1 - e^2) omega_E(T0) / 6.
#pragma once

namespace granular::reference {

inline constexpr double hard_sphere_diameter = 1.0;  // sigma
inline constexpr double hard_sphere_mass = 1.0;      // m

// phi = n pi sigma^3 / 6.
double packing_fraction_from_number_density(double number_density);

// n = 6 phi / (pi sigma^3).
double number_density_from_packing_fraction(double packing_fraction);

// Carnahan-Starling equation of state [CS]: Z = p/(n T) = (1 + phi + phi^2 - phi^3)/(1 - phi)^3.
// Valid for 0 <= phi < 1 (fluid branch; physically meaningful below freezing, phi ~ 0.494).
double carnahan_starling_compressibility_factor(double packing_fraction);

// Contact value of the pair correlation function consistent with [CS] through the
// virial route Z = 1 + 4 phi g(sigma): g(sigma) = (1 - phi/2)/(1 - phi)^3.
double carnahan_starling_contact_value(double packing_fraction);

// T = m <c^2> / 3, with <c^2> the mean squared peculiar velocity per particle.
double temperature_from_mean_square_velocity(double mean_square_velocity);

// Pressure p = n T Z(phi) [CS], with phi from n.
double carnahan_starling_pressure(double number_density, double temperature);

// Collisional (virial) part p - n T = n T (Z - 1) = 4 phi g(sigma) n T.
double carnahan_starling_collisional_pressure(double number_density, double temperature);

// Enskog collision frequency per particle [CC], [BP]:
//   omega_E = 4 sigma^2 n g(sigma) sqrt(pi T / m),
// from omega = n g(sigma) sigma^2 <int dn Theta(g.n) g.n> = n g(sigma) sigma^2 pi <|g|>
// with <|g|> = 4 sqrt(T/(pi m)). Each collision is counted once for each of the two
// participating particles (it is the rate at which one given particle collides).
double enskog_collision_frequency(double number_density, double temperature);

// Total number of collision events per unit volume and time: n omega_E / 2 (each
// event counted once), i.e. N omega_E / 2 per volume V = N/n.
double enskog_collision_rate_per_volume(double number_density, double temperature);

// Haff time tau of homogeneous cooling at constant restitution e [H], [BP]
// (derivation above): 1/tau = (1 - e^2) omega_E(T0) / 6. Returns +infinity for e = 1.
double haff_time(double restitution, double number_density, double initial_temperature);

// Haff's law T(t) = T0 / (1 + t/tau)^2; solves dT/dt = -(1 - e^2) omega_E(T) T / 3, T(0) = T0.
double haff_temperature(double time, double restitution, double number_density, double initial_temperature);

// Collisions per particle up to time t, int_0^t omega_E(T(t')) dt' = omega_E(T0) tau ln(1 + t/tau)
// (counting convention of omega_E: each collision counts for both partners, so the
// number of collision events is N/2 times this). Equals omega_E(T0) t for e = 1.
double haff_collisions_per_particle(double time, double restitution, double number_density,
                                    double initial_temperature);

}  // namespace granular::reference
