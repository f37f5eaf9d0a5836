// The runner's data safety (run.hpp): a folder holding a run is neither
// overwritten nor resumed unless asked; a stop is seen between samples, and the
// run resumed from there ends in the same bits as the uninterrupted one; the
// wall-minute checkpoint; every check of a scene made before it runs, by
// check_runnable, so that `check` refuses what `run` would; and a refused
// resume names the key that differs.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "model/engine/initial_condition.hpp"
#include "model/io/hdf5_file.hpp"
#include "model/run/run.hpp"
#include "support.hpp"

namespace granular {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

Scene small_run(std::int64_t cycles) {
  Scene s = testing::small_scene(200, 8.0, 3.0, 0.44);
  s.cycles = cycles;
  s.samples_per_cycle = 4;
  s.checkpoint_every = 0;
  s.seed = 9;
  return s;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// Regression: `granular run SCENE` into a folder holding a checkpoint replaced it without a word.
TEST(RunnerSafety, AFolderHoldingARunIsRefusedUnlessToldToResumeOrOverwrite) {
  TempFolder tmp;
  const std::string folder = tmp.str("run");
  const Scene s = small_run(1);
  run_scene(s, {.folder = folder, .progress = false});
  const std::string before = testing::read_text(checkpoint_path(folder));
  const std::string csv = testing::read_text(folder + "/cycles.csv");

  const std::string e = message_of([&] { run_scene(s, {.folder = folder, .progress = false}); });
  EXPECT_NE(e.find("already holds a run"), std::string::npos) << e;
  EXPECT_NE(e.find("at cycle 1"), std::string::npos) << e;
  EXPECT_NE(e.find("--resume"), std::string::npos) << e;
  EXPECT_NE(e.find("--overwrite"), std::string::npos) << e;
  EXPECT_EQ(testing::read_text(checkpoint_path(folder)), before);
  EXPECT_EQ(testing::read_text(folder + "/cycles.csv"), csv);

  EXPECT_THROW(run_scene(s, {.folder = folder, .resume = true, .progress = false, .overwrite = true}),
               std::invalid_argument);

  // Overwrite starts over: the same run as a fresh folder's.
  Scene other = s;
  other.seed = 10;
  const RunResult over = run_scene(other, {.folder = folder, .progress = false, .overwrite = true});
  EXPECT_EQ(over.resumed_at, 0);
  const RunResult fresh = run_scene(other, {.folder = tmp.str("fresh"), .progress = false});
  EXPECT_EQ(over.counts.all(), fresh.counts.all());
  testing::expect_same_checkpoint(checkpoint_path(folder), checkpoint_path(tmp.str("fresh")));

  // Resume continues it, and says where from.
  Scene longer = other;
  longer.cycles = 2;
  const RunResult more = run_scene(longer, {.folder = folder, .resume = true, .progress = false});
  EXPECT_EQ(more.resumed_at, 1 * s.samples_per_cycle + 1);
  EXPECT_EQ(more.record.cycles.size(), 2u);
}

// A run that resumes needs a run to resume; an empty folder starts afresh.
// The run's CPU time, summed over its sessions like its wall time, and never
// more than it (one thread); unknown (NaN) from a checkpoint written before it
// was counted.
TEST(RunnerSafety, ARunCountsItsCpuTimeOverEverySession) {
  TempFolder tmp;
  const std::string folder = tmp.str("run");
  const RunResult first = run_scene(small_run(2), {.folder = folder, .progress = false});
  EXPECT_GT(first.record.cpu_seconds, 0.0);
  EXPECT_LE(first.record.cpu_seconds, first.record.wall_seconds + 0.05);
  const RunResult more = run_scene(small_run(4), {.folder = folder, .resume = true, .progress = false});
  EXPECT_GT(more.record.cpu_seconds, first.record.cpu_seconds);
  EXPECT_LE(more.record.cpu_seconds, more.record.wall_seconds + 0.05);
  EXPECT_EQ(read_run_record(H5File::open_read(checkpoint_path(folder))).cpu_seconds, more.record.cpu_seconds);
}

TEST(RunnerSafety, ResumeInAFolderWithoutARunStartsAfresh) {
  TempFolder tmp;
  const RunResult r = run_scene(small_run(1), {.folder = tmp.str("new"), .resume = true, .progress = false});
  EXPECT_EQ(r.status, RunStatus::finished);
  EXPECT_EQ(r.resumed_at, 0);
}

// Simulation::run_until with a stop predicate: it stops at an event boundary,
// and the run continued from there is the uninterrupted one.
TEST(RunnerSafety, RunUntilStopsAtAnEventBoundaryAndContinuesExactly) {
  Scene s = testing::small_scene(800, 12.0, 3.0, 0.44);
  s.seed = 4;
  Simulation straight(s, make_initial_layer(s)), stopped(s, make_initial_layer(s)), stepped(s, make_initial_layer(s));
  const double t = 2.0 * s.period();
  int asked = 0;
  const bool reached = stopped.run_until(t, [&](const Simulation&) { return ++asked == 2; });
  ASSERT_FALSE(reached);
  EXPECT_EQ(stopped.counts().all(), 2 * Simulation::poll_interval);
  for (std::uint64_t k = 0; k < 2 * Simulation::poll_interval; ++k) stepped.step();
  EXPECT_EQ(stopped.time(), stepped.time());  // the last event's time, not t
  EXPECT_LT(stopped.time(), t);
  EXPECT_TRUE(stopped.run_until(t, [](const Simulation&) { return false; }));
  straight.run_until(t);
  ASSERT_EQ(stopped.counts().all(), straight.counts().all());
  for (std::size_t i = 0; i < straight.particles().size(); ++i) {
    const Particle &a = straight.particles()[i], &b = stopped.particles()[i];
    ASSERT_EQ(std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(a.spin.data(), b.spin.data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&a.time, &b.time, sizeof(double)), 0) << i;
  }
}

// Regression: the stop flag was looked at between samples only, so a run slow
// between samples ignored SIGINT and SIGTERM for minutes. Here the flag is
// raised as a signal would raise it, in the middle of a sample interval (from
// the runner's own poll, after a fixed number of events): the run stops within
// poll_interval events, checkpoints there with the sample not yet reached as
// its next, and the run resumed from it ends in the uninterrupted run's bits.
TEST(RunnerSafety, AStopBetweenSamplesCheckpointsThereAndTheResumedRunEndsInTheSameBits) {
  TempFolder tmp;
  Scene s = testing::small_scene(1000, 14.0, 3.0, 0.44);
  s.cycles = 3;
  s.samples_per_cycle = 1;
  s.checkpoint_every = 1;
  s.seed = 21;
  const RunResult straight = run_scene(s, {.folder = tmp.str("straight"), .progress = false});
  ASSERT_EQ(straight.status, RunStatus::finished);
  const std::uint64_t second = straight.record.cycles[1].counts.all() - straight.record.cycles[0].counts.all();
  ASSERT_GT(second, 3 * Simulation::poll_interval) << "too few events between samples 1 and 2";

  // Raised at the first poll of the interval after sample 1, seen at the next
  // poll: 2 poll_interval events into the interval to sample 2.
  const std::string folder = tmp.str("stopped");
  const RunResult part = run_scene(s, {.folder = folder,
                                       .progress = false,
                                       .stop_when = [&](const Simulation& sim) {
                                         if (sim.time() > s.sample_time(1)) request_stop();  // as SIGINT would
                                         return false;
                                       }});
  const bool raised = stop_requested();
  clear_stop();
  ASSERT_TRUE(raised);
  ASSERT_EQ(part.status, RunStatus::interrupted);
  const std::int64_t next = part.record.next_sample;
  EXPECT_EQ(next, 2);
  EXPECT_EQ(part.counts.all(), straight.record.cycles[0].counts.all() + 2 * Simulation::poll_interval);
  EXPECT_GT(part.time, s.sample_time(next - 1));
  EXPECT_LT(part.time, s.sample_time(next));  // between samples, at an event
  {
    const H5File cp = H5File::open_read(checkpoint_path(folder));
    EXPECT_EQ(cp.read_attribute<std::int64_t>("/", "next_sample"), next);
    EXPECT_EQ(cp.read_attribute<double>("/", "time"), part.time);
  }

  const RunResult rest = run_scene(s, {.folder = folder, .resume = true, .progress = false});
  ASSERT_EQ(rest.status, RunStatus::finished);
  EXPECT_EQ(rest.resumed_at, next);
  EXPECT_EQ(rest.counts.all(), straight.counts.all());
  EXPECT_EQ(rest.record.cycles.size(), straight.record.cycles.size());
  testing::expect_same_checkpoint(checkpoint_path(tmp.str("straight")), checkpoint_path(folder));
}

// run.checkpoint_minutes: a checkpoint at the first sample that long after the
// last one (here a few microseconds, so at every sample), and free to change on
// resume like run.cycles.
TEST(RunnerSafety, CheckpointMinutesWritesAtTheFirstSampleAfterThatMuchWallTime) {
  TempFolder tmp;
  const std::string folder = tmp.str("run");
  Scene s = small_run(2);
  s.checkpoint_minutes = 1e-7;
  std::vector<std::int64_t> seen;  // the checkpoint's next sample, as found at each sample
  run_scene(s, {.folder = folder, .progress = false}, [&](const Simulation&, std::int64_t sample, double) {
    if (sample > 1) seen.push_back(H5File::open_read(checkpoint_path(folder)).read_attribute<std::int64_t>("/", "next_sample"));
  });
  ASSERT_EQ(seen.size(), 7u);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], static_cast<std::int64_t>(k) + 2);

  TempFolder off;
  s.checkpoint_minutes = 0.0;
  bool any = false;
  run_scene(s, {.folder = off.str("run"), .progress = false},
            [&](const Simulation&, std::int64_t, double) { any = any || fs::exists(checkpoint_path(off.str("run"))); });
  EXPECT_FALSE(any);

  Scene longer = s;
  longer.cycles = 3;
  longer.checkpoint_minutes = 30.0;
  EXPECT_EQ(run_scene(longer, {.folder = folder, .resume = true, .progress = false}).record.cycles.size(), 3u);
}

// Regression: a refused resume did not say which key differed.
TEST(RunnerSafety, ARefusedResumeNamesTheFirstKeyThatDiffers) {
  TempFolder tmp;
  const std::string folder = tmp.str("run");
  Scene s = small_run(1);
  run_scene(s, {.folder = folder, .progress = false});
  Scene other = s;
  other.gamma = 3.5;
  other.contact.mu = 0.25;
  std::string e = message_of([&] { run_scene(other, {.folder = folder, .resume = true, .progress = false}); });
  EXPECT_NE(e.find("drive.gamma = 3 in the checkpoint, 3.5 in the scene"), std::string::npos) << e;
  other = s;
  other.lid_height = 60.0;
  e = message_of([&] { run_scene(other, {.folder = folder, .resume = true, .progress = false}); });
  EXPECT_NE(e.find("container.lid_height = (absent) in the checkpoint, 60 in the scene"), std::string::npos) << e;
}

// The error of check_runnable for a scene ("" if it passes).
std::string runnable_error(const Scene& s) {
  try {
    check_runnable(s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// Regression: `check` passed scenes `run` refused, and absurd ones without a word.
TEST(RunnerSafety, CheckRefusesWhatRunRefusesAndGeometryThatMakesNoSense) {
  EXPECT_EQ(runnable_error(small_run(1)), "");
  Scene paper = testing::small_scene(60000, 100.0, 3.0, 0.44);
  EXPECT_EQ(runnable_error(paper), "");

  Scene lid = paper;  // above the plate's reach, below the initial lattice
  lid.lid_height = paper.drive().amplitude + 3.0;
  ASSERT_NO_THROW(lid.validate());
  Scene gas = small_run(1);
  gas.container = Container::periodic_gas;
  Scene deep = testing::small_scene(10000000, 10.0, 3.0, 0.44);  // H = 90000 D in a 10 D box
  Scene swing = testing::small_scene(498, 10.0, 3.0, 0.001);     // A = 343000 D
  Scene column = testing::small_scene(1, 2.0, 3.0, 0.44);        // one lattice column: no layer
  Scene sparse = testing::small_scene(1000, 1000.0, 3.0, 0.44);  // 1.3e7 grid cells for 1000 spheres
  for (const auto& [scene, key] : std::vector<std::pair<Scene, std::string>>{{lid, "container.lid_height"},
                                                                             {gas, "container.kind"},
                                                                             {deep, "layer.particles"},
                                                                             {swing, "drive.f_star"},
                                                                             {column, "layer.box"},
                                                                             {sparse, "layer.box"}}) {
    ASSERT_NO_THROW(scene.validate()) << key;  // each passed before
    const std::string e = runnable_error(scene);
    EXPECT_NE(e.find("'" + key + "'"), std::string::npos) << key << ": " << (e.empty() ? "accepted" : e);
    EXPECT_NE(e.find("allowed"), std::string::npos) << e;
    if (e.empty()) continue;  // not run: the scene is absurd (10^7 spheres, 10^7 grid cells)
    // And run refuses it the same way, before it writes anything.
    TempFolder tmp;
    EXPECT_THROW(run_scene(scene, {.folder = tmp.str("run"), .progress = false}), SceneError) << key;
    EXPECT_FALSE(fs::exists(tmp.str("run"))) << key;
  }
  EXPECT_NE(runnable_error(swing).find("plate amplitude A = 3"), std::string::npos) << runnable_error(swing);
  EXPECT_NE(runnable_error(deep).find("depth H = 9"), std::string::npos) << runnable_error(deep);
}

}  // namespace
}  // namespace granular
