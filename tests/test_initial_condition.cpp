// The initial layer (model/engine/initial_condition.hpp): the random stream it
// draws, in the order it draws it, and the invariants a run relies on.
#include "model/engine/initial_condition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/engine/random.hpp"
#include "support.hpp"

namespace granular {
namespace {

Scene layer_scene(std::uint64_t seed) {
  Scene s = testing::small_scene(300, 8.0, 3.0, 0.4);
  s.seed = seed;
  s.initial_speed = 0.5;
  return s;
}

// Replays the stream in the documented order: every diameter first, then per
// sphere its z, y and x jitter and its vertical speed. The same seed must give
// the same layer whichever compiler built it: a draw made inside the argument
// list of one call would be taken in each compiler's own order.
TEST(InitialLayer, DrawsTheStreamInTheDocumentedOrder) {
  const Scene s = layer_scene(17);
  const Particles layer = make_initial_layer(s);
  ASSERT_EQ(layer.size(), 300u);

  Random random(s.seed);
  std::vector<double> diameters(layer.size());
  for (double& d : diameters) d = random.uniform(1.0 - s.diameter_spread, 1.0 + s.diameter_spread);
  const double d_max = s.largest_diameter(), a = s.lattice_spacing();
  const auto columns = s.lattice_columns();
  const double w = s.box / static_cast<double>(columns);
  const double jitter_xy = 0.5 * (w - d_max), jitter_z = 0.5 * (a - d_max);
  double momentum = 0.0, mass = 0.0;
  std::vector<double> vz(layer.size());
  for (std::size_t k = 0; k < layer.size(); ++k) {
    const auto i = static_cast<std::int64_t>(k);
    const auto layer_index = i / (columns * columns), in_layer = i % (columns * columns);
    const double dz = random.uniform(-jitter_z, jitter_z);
    const double dy = random.uniform(-jitter_xy, jitter_xy);
    const double dx = random.uniform(-jitter_xy, jitter_xy);
    vz[k] = random.uniform(-s.initial_speed, s.initial_speed);
    EXPECT_EQ(layer[k].radius, 0.5 * diameters[k]) << k;
    EXPECT_EQ(layer[k].position.x(), (static_cast<double>(in_layer % columns) + 0.5) * w + dx) << k;
    EXPECT_EQ(layer[k].position.y(), (static_cast<double>(in_layer / columns) + 0.5) * w + dy) << k;
    EXPECT_EQ(layer[k].position.z(), s.drive().amplitude + (static_cast<double>(layer_index) + 0.5) * a + dz) << k;
    const double m = 1.0 / layer[k].inv_mass;
    momentum += m * vz[k];
    mass += m;
  }
  for (std::size_t k = 0; k < layer.size(); ++k) EXPECT_EQ(layer[k].velocity.z(), vz[k] - momentum / mass) << k;
}

// No two spheres overlap (all pairs), all lie inside the box and above the
// plate's top, and the layer has no net vertical momentum.
TEST(InitialLayer, IsInsideTheBoxWithoutOverlapsOrNetMomentum) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Scene s = layer_scene(seed);
    const Particles layer = make_initial_layer(s);
    double momentum = 0.0, speed_scale = 0.0;
    for (std::size_t i = 0; i < layer.size(); ++i) {
      const Particle& p = layer[i];
      EXPECT_GE(p.position.x() - p.radius, 0.0);
      EXPECT_LE(p.position.x() + p.radius, s.box);
      EXPECT_GE(p.position.y() - p.radius, 0.0);
      EXPECT_LE(p.position.y() + p.radius, s.box);
      EXPECT_GE(p.position.z() - p.radius, s.drive().amplitude);
      EXPECT_EQ(p.velocity.x(), 0.0);
      EXPECT_EQ(p.velocity.y(), 0.0);
      momentum += p.velocity.z() / p.inv_mass;
      speed_scale += std::abs(p.velocity.z()) / p.inv_mass;
      for (std::size_t j = 0; j < i; ++j)
        EXPECT_GE((p.position - layer[j].position).norm(), p.radius + layer[j].radius) << i << ", " << j;
    }
    EXPECT_LE(std::abs(momentum), 1e-12 * speed_scale) << "seed " << seed;
  }
}

TEST(InitialLayer, DifferentSeedsGiveDifferentLayers) {
  const Particles one = make_initial_layer(layer_scene(1)), two = make_initial_layer(layer_scene(2));
  EXPECT_NE(one[0].position.x(), two[0].position.x());
  EXPECT_NE(one[0].velocity.z(), two[0].velocity.z());
}

}  // namespace
}  // namespace granular
