// Determinism: the same scene and seed give the same bits, and a run stopped
// and resumed from a checkpoint (at a cycle boundary, or mid-cycle by a stop
// request as from SIGINT) ends bit for bit where the uninterrupted run ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "model/io/hdf5_file.hpp"
#include "model/engine/initial_condition.hpp"
#include "model/run/run.hpp"
#include "support.hpp"

namespace granular {
namespace {

using testing::TempFolder;

namespace fs = std::filesystem;


Scene determinism_scene(std::int64_t cycles) {
  Scene s = testing::small_scene(800, 12.0, 3.0, 0.44);
  s.cycles = cycles;
  s.samples_per_cycle = 8;
  s.checkpoint_every = 0;
  s.seed = 11;
  return s;
}

bool same_bits(const Particles& a, const Particles& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Particle &p = a[i], &q = b[i];
    const bool same = std::memcmp(p.position.data(), q.position.data(), 3 * sizeof(double)) == 0 &&
                      std::memcmp(p.velocity.data(), q.velocity.data(), 3 * sizeof(double)) == 0 &&
                      std::memcmp(p.spin.data(), q.spin.data(), 3 * sizeof(double)) == 0 &&
                      std::memcmp(&p.time, &q.time, sizeof(double)) == 0 && p.contacts == q.contacts &&
                      p.cell == q.cell;
    if (!same) return false;
  }
  return true;
}

TEST(Determinism, SameSceneAndSeedGiveTheSameBits) {
  const Scene s = determinism_scene(3);
  Simulation one(s, make_initial_layer(s)), two(s, make_initial_layer(s));
  one.run_until(3 * s.period());
  two.run_until(3 * s.period());
  EXPECT_GT(one.counts().pair, 10000u);
  EXPECT_TRUE(same_bits(one.particles(), two.particles()));
  EXPECT_EQ(one.counts().all(), two.counts().all());
}

TEST(Determinism, AnotherSeedGivesAnotherRun) {
  Scene s = determinism_scene(1);
  Simulation one(s, make_initial_layer(s));
  s.seed = 12;
  Simulation two(s, make_initial_layer(s));
  one.run_until(s.period());
  two.run_until(s.period());
  EXPECT_FALSE(same_bits(one.particles(), two.particles()));
}

TEST(Determinism, SamplingDoesNotChangeTheRun) {
  const Scene s = determinism_scene(2);
  Simulation coarse(s, make_initial_layer(s)), fine(s, make_initial_layer(s));
  coarse.run_until(2 * s.period());
  for (int k = 1; k <= 200; ++k) fine.run_until(k * 2 * s.period() / 200);
  EXPECT_TRUE(same_bits(coarse.particles(), fine.particles()));
}

// Runs `scene` straight, and again stopped (as by SIGINT) at sample `stop_at`
// and resumed from its checkpoint; both must end in the same bits.
void expect_stop_and_resume_equal_straight(const Scene& scene, std::int64_t stop_at) {
  TempFolder tmp;
  double window_at_stop = -1.0;  // the straight run's deepest overlap in the cycle in progress at stop_at
  const RunResult straight = run_scene(scene, {.folder = tmp.str("straight"), .progress = false},
                                       [&](const Simulation& sim, std::int64_t sample, double) {
                                         if (sample == stop_at) window_at_stop = sim.diagnostics().deepest_in_window;
                                       });
  ASSERT_EQ(straight.status, RunStatus::finished);
  const std::string folder = tmp.str("stopped");
  const RunResult part =
      run_scene(scene, {.folder = folder, .progress = false}, [&](const Simulation&, std::int64_t sample, double) {
        if (sample == stop_at) request_stop();
      });
  clear_stop();
  ASSERT_EQ(part.status, RunStatus::interrupted);
  if (stop_at % scene.samples_per_cycle != 0) {  // mid-cycle: the window in progress is checkpointed
    const double saved = H5File::open_read(checkpoint_path(folder)).read_attribute<double>("/", "deepest_in_window");
    EXPECT_GT(saved, 0.0);
    EXPECT_EQ(std::memcmp(&saved, &window_at_stop, sizeof saved), 0) << saved << " saved, " << window_at_stop;
  }
  EXPECT_EQ(static_cast<std::int64_t>(part.record.cycles.size()), stop_at / scene.samples_per_cycle);
  const RunResult rest = run_scene(scene, {.folder = folder, .resume = true, .progress = false});
  ASSERT_EQ(rest.status, RunStatus::finished);
  EXPECT_EQ(static_cast<std::int64_t>(rest.record.cycles.size()), scene.cycles);
  EXPECT_EQ(rest.counts.all(), straight.counts.all());
  testing::expect_same_checkpoint(checkpoint_path(tmp.str("straight")), checkpoint_path(folder));
  // Each cycle's deepest overlap, the interrupted cycle's included; together, the whole run's.
  ASSERT_EQ(rest.record.cycles.size(), straight.record.cycles.size());
  double deepest = 0.0;
  for (std::size_t k = 0; k < straight.record.cycles.size(); ++k) {
    const double a = straight.record.cycles[k].deepest_overlap, b = rest.record.cycles[k].deepest_overlap;
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "cycle " << k << ": " << a << " straight, " << b << " resumed";
    deepest = std::max(deepest, a);
  }
  EXPECT_EQ(deepest, straight.diagnostics.deepest_overlap);
  EXPECT_GT(deepest, 0.0);
}

TEST(Determinism, TwentyCyclesStraightEqualTenCheckpointResumeTen) {
  Scene s = determinism_scene(20);
  s.checkpoint_every = 10;
  expect_stop_and_resume_equal_straight(s, 10 * s.samples_per_cycle);
}

TEST(Determinism, MidCycleStopAndResumeEqualsStraightRun) {
  expect_stop_and_resume_equal_straight(determinism_scene(4), 13);  // 1 5/8 cycles in
}

// Regression: the grid's height was once taken from the spheres' heights, so it
// changed at each renumbering and on restore when the layer was thrown high
// (low f*), and a resumed run diverged. At f* = 0.105, Gamma = 4 and N = 1 the
// plate amplitude is 9.2 D (within the box side, as the runner requires), and
// the layer is thrown to z = 42 D, 20 D above the grid's ceiling.
TEST(Determinism, ResumeIsExactWhenTheLayerIsThrownFarAboveTheGrid) {
  Scene s = testing::small_scene(111, 10.0, 4.0, 0.105);
  s.cycles = 4;
  s.samples_per_cycle = 8;
  s.checkpoint_every = 0;
  Simulation probe(s, make_initial_layer(s));
  const std::size_t cells = probe.grid().cells();
  probe.run_until(2 * s.period());
  EXPECT_EQ(probe.grid().cells(), cells);
  expect_stop_and_resume_equal_straight(s, 13);
}

TEST(Determinism, AFinishedRunCanBeExtendedByRaisingItsCycles) {
  TempFolder tmp;
  Scene s = determinism_scene(2);
  s.particles = 200;
  run_scene(s, {.folder = tmp.str("run"), .progress = false});
  s.cycles = 3;
  const RunResult more = run_scene(s, {.folder = tmp.str("run"), .resume = true, .progress = false});
  EXPECT_EQ(more.record.cycles.size(), 3u);
}

TEST(Determinism, ResumeUnderAnotherSceneIsRefused) {
  TempFolder tmp;
  Scene s = determinism_scene(1);
  s.particles = 200;
  run_scene(s, {.folder = tmp.str("run"), .progress = false});
  s.gamma = 3.5;
  EXPECT_THROW(run_scene(s, {.folder = tmp.str("run"), .resume = true, .progress = false}), std::runtime_error);
}

// Every sphere of a mid-run state is in its stored cell; one that is not (as in
// a checkpoint of another grid layout) is refused, not silently resumed.
TEST(Determinism, RestoreRefusesASphereOutsideItsStoredCell) {
  const Scene s = determinism_scene(1);
  Simulation sim(s, make_initial_layer(s));
  sim.run_until(0.6 * s.period());
  const auto restore = [&](Particles ps) {
    return Simulation(s, std::move(ps), sim.events(), sim.time(), sim.counts(), sim.diagnostics(), sim.next_reorder());
  };
  EXPECT_NO_THROW(restore(sim.particles()));
  Particles moved = sim.particles();
  moved[17].cell = sim.grid().neighbour(moved[17].cell, CellGrid::x_up);
  EXPECT_THROW(restore(moved), std::runtime_error);
}

}  // namespace
}  // namespace granular
