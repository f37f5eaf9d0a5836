#include "model/run/continuation.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "model/run/checkpoint.hpp"
#include "model/run/scene_file.hpp"

namespace granular {

namespace {

// The keys of [layer] that the spheres and the box come from.
bool same_layer(const Scene& a, const Scene& b) {
  return a.particles == b.particles && a.box == b.box && a.diameter_spread == b.diameter_spread &&
         a.mass_law == b.mass_law;
}

}  // namespace

void write_continuation(const std::string& from, const Scene& scene, const std::string& checkpoint,
                        const std::function<void(H5File&)>& extra) {
  const Scene before = parse_scene(H5File::open_read(from).read_attribute<std::string>("/", "scene"), from);
  if (!same_layer(before, scene))
    throw std::runtime_error("cannot continue from " + from + ": its [layer] (spheres, box) differs from the scene of " +
                             checkpoint);
  const Restored restored = load_checkpoint(from, before);
  const Simulation& old = restored.simulation;
  const double t = old.time();
  const double periods = t / before.period();
  if (!(periods >= 1.0) || std::abs(periods - std::round(periods)) > 1e-9 * periods)
    throw std::runtime_error("cannot continue from " + from + ": its final time " + std::to_string(t) +
                             " is not a whole number of drive periods (the plate would not be at mid-stroke)");
  const std::vector<Vec3> r = old.positions_at(t), v = old.velocities_at(t);
  Particles spheres = old.particles();
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    Particle& p = spheres[i];
    p.position = r[i];
    p.velocity = v[i];
    p.time = 0.0;
    p.last_contact -= old.local_time();  // its stamps are on the old run's local clock
  }
  const Simulation start(scene, std::move(spheres), 0.0);
  std::filesystem::create_directories(std::filesystem::path(checkpoint).parent_path());
  save_checkpoint(checkpoint, start, RunRecord{}, [&](H5File& f) {
    f.set_attribute("/", "continued_from", from);
    f.set_attribute("/", "continued_from_time", t);
    if (extra) extra(f);
  });
}

}  // namespace granular
