#pragma once
// Helpers shared by the tests: small scenes, hand-placed spheres, invariants.
#include <vector>

#include "model/particles.hpp"
#include "model/scene.hpp"
#include "model/simulation.hpp"

namespace granular::testing {

// A scene of the paper's model with a small box and the given drive.
Scene small_scene(std::int64_t particles, double box, double gamma, double f_star);

// A sphere of diameter d at r with velocity v (equal-mass law).
Particle sphere(const Vec3& r, const Vec3& v, double diameter = 1.0);

// Total kinetic energy (translation + rotation), in m g D.
double kinetic_energy(const Particles& particles, const std::vector<Vec3>& velocities);

// The deepest overlap among all pairs, by brute force over every pair at time t.
double brute_force_deepest_overlap(const Simulation& sim, double t);

}  // namespace granular::testing
