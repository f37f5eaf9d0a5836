#pragma once
// The spheres, with delayed states: each sphere stores its position, velocity
// and spin at its own time stamp `time`, and is brought forward (flight.hpp)
// only when it takes part in an event.
#include <cstdint>
#include <vector>

#include "model/engine/flight.hpp"
#include "model/engine/vec3.hpp"

namespace granular {

// The first cache line holds what a pair prediction reads of a candidate
// (position, stamp, velocity, radius); the second what a contact needs besides.
struct alignas(64) Particle {
  Vec3 position = Vec3::Zero();
  double time = 0.0;  // the time stamp of position and velocity
  Vec3 velocity = Vec3::Zero();
  double radius = 0.5;
  Vec3 spin = Vec3::Zero();
  double inv_mass = 1.0;
  double inv_inertia = 10.0;  // 1/I, I = m d^2 / 10 (solid sphere)
  double last_contact = -1e300;  // time of the sphere's latest contact (TC regularisation)
  std::uint64_t contacts = 0;    // changes whenever the velocity changes: invalidates events
  std::int32_t cell = -1;
  std::int32_t id = -1;  // the sphere's identity: its index in the initial condition

  [[nodiscard]] Vec3 position_at(double t, double g) const { return flight_position(position, velocity, t - time, g); }
  [[nodiscard]] Vec3 velocity_at(double t, double g) const { return flight_velocity(velocity, t - time, g); }
  void advance_to(double t, double g) {
    const double dt = t - time;
    position = flight_position(position, velocity, dt, g);
    velocity = flight_velocity(velocity, dt, g);
    time = t;
  }
};

using Particles = std::vector<Particle>;

}  // namespace granular
