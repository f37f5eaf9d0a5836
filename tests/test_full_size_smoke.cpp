// Full size: Figure 1 scene (b) of the paper, P = 60000 spheres in L = 100 D,
// Gamma = 3, f* = 0.44, for two drive cycles from the paper's initial condition.
// No overlap deeper than 1e-9 D, no stall, the layer hits the plate.
#include <gtest/gtest.h>

#include "model/engine/initial_condition.hpp"
#include "model/run/scene_file.hpp"
#include "support.hpp"

namespace granular {
namespace {

TEST(FullSize, SceneBTwoCyclesWithoutOverlap) {
  const Scene s = load_scene(std::string(GRANULAR_SOURCE_DIR) + "/configs/scene_b.toml");
  ASSERT_EQ(s.particles, 60000);
  Simulation sim(s, make_initial_layer(s));
  ASSERT_TRUE(testing::run_within_budget(sim, 2 * s.period(), 200'000'000));
  testing::expect_sound(sim);
  EXPECT_GT(sim.counts().plate, 60000u);
  EXPECT_GT(sim.counts().pair, 60000u * 20);
  ::testing::Test::RecordProperty("collisions", static_cast<int>(sim.counts().physical()));
}

}  // namespace
}  // namespace granular
