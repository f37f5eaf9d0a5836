#pragma once
// The elastic hard-sphere gas in the periodic cube (Container::periodic_gas):
// the workload every event-driven code runs, on which the engine is validated
// against kinetic theory (tests/test_validation.cpp) and timed beside other
// codes (bench/engine_bench.cpp --gas). No gravity, plate or walls; elastic,
// smooth spheres (e = 1, mu = 0, no rebound floor).
#include <cstdint>

#include "model/engine/particles.hpp"
#include "model/engine/scene.hpp"

namespace granular {

struct HardSphereGas {
  Scene scene;
  Particles particles;
};

// per_side^3 spheres of diameter 1 on a simple cubic lattice filling the cube
// at packing fraction phi (< pi/6), Maxwellian velocities at temperature T
// (m = 1) drawn from `seed`, zero total momentum, scaled to T exactly. The
// lattice must melt before the gas is measured.
HardSphereGas make_hard_sphere_gas(int per_side, double phi, double temperature, std::uint64_t seed);

}  // namespace granular
