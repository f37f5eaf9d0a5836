// Scene files: every bad input is an error that names the key and the allowed
// range or values; a good one round-trips through its canonical text.
#include <gtest/gtest.h>

#include "model/run/scene_file.hpp"

namespace granular {
namespace {

const std::string minimal = R"(
[layer]
particles = 30000
box = 100.0
[drive]
gamma = 3.0
f_star = 0.205
[initial]
seed = 4
[run]
cycles = 100
)";

// The error message of parsing `text`, or "" if it parsed.
std::string error_of(const std::string& text) {
  try {
    (void)parse_scene(text, "test.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& table, const std::string& line) {
  std::string text = minimal;
  const std::string header = "[" + table + "]\n";
  const auto at = text.find(header);
  if (at == std::string::npos) return text + header + line + "\n";
  return text.insert(at + header.size(), line + "\n");
}

TEST(SceneFile, MinimalSceneTakesThePapersModelForEverythingElse) {
  const Scene s = parse_scene(minimal);
  EXPECT_EQ(s.particles, 30000);
  EXPECT_NEAR(s.depth(), 2.708, 1e-3);  // N = 2.71 for P = 30000 (Bizon et al. 1998)
  EXPECT_EQ(s.contact.restitution.epsilon, 0.7);
  EXPECT_EQ(s.contact.restitution.alpha, 0.75);
  EXPECT_EQ(s.contact.restitution.v0, 1.0);
  EXPECT_EQ(s.contact.mu, 0.5);
  EXPECT_EQ(s.contact.beta0, 0.35);
  EXPECT_EQ(s.diameter_spread, 0.01);
  EXPECT_EQ(s.mass_law, MassLaw::equal);
  EXPECT_FALSE(s.lid_height.has_value());
}

TEST(SceneFile, DepthGivesTheParticleCount) {
  std::string text = minimal;
  text.replace(text.find("particles = 30000"), 17, "depth = 5.42");
  EXPECT_NEAR(static_cast<double>(parse_scene(text).particles), 60000, 50);
}

TEST(SceneFile, CanonicalTextRoundTrips) {
  Scene s = parse_scene(with("material", "mu = 0.25"));
  s.lid_height = 50.0;
  EXPECT_EQ(to_toml(parse_scene(to_toml(s))), to_toml(s));
}

TEST(SceneFile, UnknownKeyIsNamedWithTheKeysAllowed) {
  const std::string e = error_of(with("material", "restitution = 0.7"));
  EXPECT_NE(e.find("material.restitution"), std::string::npos) << e;
  EXPECT_NE(e.find("epsilon"), std::string::npos) << e;
}

TEST(SceneFile, UnknownTableIsNamed) {
  const std::string e = error_of(minimal + "[physics]\ng = 9.81\n");
  EXPECT_NE(e.find("physics"), std::string::npos) << e;
}

TEST(SceneFile, MissingRequiredKeyIsNamed) {
  std::string text = minimal;
  text.erase(text.find("gamma = 3.0"), 11);
  const std::string e = error_of(text);
  EXPECT_NE(e.find("drive.gamma"), std::string::npos) << e;
  EXPECT_NE(e.find("required"), std::string::npos) << e;
}

TEST(SceneFile, OutOfRangeValueNamesKeyAndRange) {
  for (const auto& [table, line, key] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"material", "epsilon = 1.5", "material.epsilon"},
           {"material", "mu = -0.1", "material.mu"},
           {"container", "lid_height = 1.0", "container.lid_height"},
           {"layer", "diameter_spread = 0.5", "layer.diameter_spread"},
           {"regularisation", "min_rebound_speed = 1.0", "regularisation.min_rebound_speed"},
           {"run", "samples_per_cycle = 0", "run.samples_per_cycle"},
           {"run", "checkpoint_minutes = -1", "run.checkpoint_minutes"},
           {"run", "checkpoint_minutes = 20000", "run.checkpoint_minutes"},
       }) {
    const std::string e = error_of(with(table, line));
    EXPECT_NE(e.find(key), std::string::npos) << line << ": " << e;
    EXPECT_NE(e.find("allowed"), std::string::npos) << line << ": " << e;
  }
}

TEST(SceneFile, WrongTypeIsNamed) {
  const std::string e = error_of(with("initial", "speed = \"fast\""));
  EXPECT_NE(e.find("initial.speed"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
}

TEST(SceneFile, BadEnumValuesAreNamedWithTheirChoices) {
  const std::string e = error_of(with("layer", "mass_law = \"heavy\""));
  EXPECT_NE(e.find("layer.mass_law"), std::string::npos) << e;
  EXPECT_NE(e.find("volume"), std::string::npos) << e;
}

// Regression: a depth that rounds to no sphere was reported as layer.particles.
TEST(SceneFile, ADepthThatRoundsToNoSphereIsNamedAsLayerDepth) {
  std::string text = minimal;
  text.replace(text.find("particles = 30000"), 17, "depth = 1e-6");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("layer.depth"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed at least"), std::string::npos) << e;
  EXPECT_EQ(e.find("layer.particles"), std::string::npos) << e;
}

TEST(SceneFile, CheckpointMinutesIsReadAndKeptInTheCanonicalText) {
  const Scene s = parse_scene(with("run", "checkpoint_minutes = 30"));
  EXPECT_EQ(s.checkpoint_minutes, 30.0);
  EXPECT_EQ(parse_scene(to_toml(s)).checkpoint_minutes, 30.0);
  EXPECT_EQ(parse_scene(minimal).checkpoint_minutes, 0.0);  // off by default
}

TEST(SceneFile, ParticlesAndDepthTogetherAreRefused) {
  const std::string e = error_of(with("layer", "depth = 2.71"));
  EXPECT_NE(e.find("layer.depth"), std::string::npos) << e;
}

TEST(SceneFile, SyntaxErrorGivesLineAndColumn) {
  const std::string e = error_of("[layer\nparticles = 3");
  EXPECT_NE(e.find("test.toml:1:"), std::string::npos) << e;
}

}  // namespace
}  // namespace granular
