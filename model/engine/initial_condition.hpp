#pragma once
// The initial condition of the authors' code (docs/model.md): loose layers
// on a jittered square lattice above the plate's highest point, diameters
// uniform in [1 - spread, 1 + spread], small random vertical velocities with zero
// total momentum, no spin, every stamp at t = 0. There is no settling stage: the
// drive starts at once, the plate at mid-stroke moving up.
//
// Lattice: columns of width w = L / floor(L / a), a = d_max (1 + gap); layers of
// height a starting at the plate's top A; every coordinate jittered by up to
// (w - d_max)/2, so no two spheres overlap. Throws SceneError if the box is too
// small for one column.
#include "model/engine/particles.hpp"
#include "model/engine/scene.hpp"

namespace granular {

[[nodiscard]] Particles make_initial_layer(const Scene& scene);

// Mass and moment of inertia of a sphere of diameter d under the scene's mass law
// (I = m d^2 / 10, a solid sphere).
void set_mass(Particle& p, double diameter, MassLaw law);

}  // namespace granular
