// The layer record: what it measures on hand-placed spheres, which samples it
// keeps, and that a run stopped and resumed from its checkpoint records
// exactly what the uninterrupted run records.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstring>

#include "model/engine/flight.hpp"
#include "model/engine/initial_condition.hpp"
#include "model/observe/layer_record.hpp"
#include "model/run/run.hpp"
#include "support.hpp"

namespace granular {
namespace {

using testing::TempFolder;

TEST(Percentile, NearestRankOnKnownValues) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(percentile(v, 1.0), 1.0);
  EXPECT_EQ(percentile(v, 50.0), 50.0);
  EXPECT_EQ(percentile(v, 50.5), 51.0);
  EXPECT_EQ(percentile(v, 100.0), 100.0);
  EXPECT_EQ(percentile({7.0, 3.0, 5.0}, 1.0), 3.0);  // rank 1 of 3: the lowest
  EXPECT_THROW(percentile({}, 1.0), std::invalid_argument);
}

TEST(LayerRecord, MeasuresHandPlacedSpheresInFlight) {
  Scene s = testing::small_scene(3, 10.0, 3.0, 0.44);
  Particles ps = {testing::sphere({2, 2, 5}, {0, 0, 0}), testing::sphere({5, 5, 7}, {0, 0, 1}),
                  testing::sphere({8, 8, 6}, {0, 0, 0}, 0.99)};
  Simulation sim(s, ps);
  LayerRecord record(4, 2, 1);
  const double t = 0.25;
  sim.run_until(t);
  record.observe(sim, 2, t);
  ASSERT_EQ(record.samples().size(), 1u);
  const LayerSample& r = record.samples()[0];
  const double fall = 0.5 * t * t;
  EXPECT_EQ(r.plate_height, s.drive().height(t));
  EXPECT_EQ(r.plate_velocity, s.drive().velocity(t));
  EXPECT_NEAR(r.layer_bottom, 5.0 - fall - 0.5, 1e-14);  // 1 % of 3 spheres: the lowest
  EXPECT_NEAR(r.layer_mean, (5.0 + 7.0 + t + 6.0) / 3.0 - fall, 1e-14);
  ASSERT_EQ(record.fields().size(), 1u);  // sample 2 is a field phase (stride 2)
  EXPECT_EQ(record.cells_per_side(), 10);
  record.observe(sim, 3, t);
  EXPECT_EQ(record.fields().size(), 1u);  // sample 3 is not
}

Scene record_scene(std::int64_t cycles) {
  Scene s = testing::small_scene(800, 12.0, 3.0, 0.44);
  s.cycles = cycles;
  s.samples_per_cycle = 8;
  s.checkpoint_every = 2;
  s.seed = 5;
  return s;
}

struct Recorded {
  RunResult result;
  LayerRecord record;
};

// Runs the scene in folder with a record, resuming (record included) if asked,
// and stopping at sample stop_at if it is positive.
Recorded run_recorded(const Scene& s, const std::string& folder, bool resume, std::int64_t stop_at = 0) {
  LayerRecord record(s.samples_per_cycle, 2, 2);
  if (resume) {
    const H5File cp = H5File::open_read(checkpoint_path(folder));
    record.read(cp, cp.read_attribute<std::int64_t>("/", "next_sample"));
  }
  RunOptions options{.folder = folder, .resume = resume, .progress = false};
  options.save_with_checkpoint = [&](H5File& f) { record.write(f); };
  RunResult result = run_scene(s, options, [&](const Simulation& sim, std::int64_t sample, double t) {
    record.observe(sim, sample, t);
    if (sample == stop_at) request_stop();
  });
  clear_stop();
  return {result, std::move(record)};
}

TEST(LayerRecord, KeepsEveryStrideSampleAndTheFieldsOfTheLastCycles) {
  TempFolder tmp;
  const Scene s = record_scene(4);
  const Recorded run = run_recorded(s, tmp.str("run"), false);
  const LayerRecord& r = run.record;
  ASSERT_EQ(r.samples().size(), 4u * 8u);  // samples 1 .. 32
  EXPECT_EQ(r.samples().front().sample, 1);
  EXPECT_EQ(r.samples().back().sample, 32);
  ASSERT_EQ(r.fields().size(), 16u);  // the even samples
  for (const FieldSample& f : r.fields()) EXPECT_EQ(f.sample % 2, 0);
  ASSERT_EQ(r.kept().size(), 8u);  // two cycles of four field phases
  EXPECT_EQ(r.kept().front().sample, 18);
  EXPECT_EQ(r.kept().back().sample, 32);
  EXPECT_EQ(r.samples().back().counts.all(), run.result.counts.all());
  // A field of a layer settled on the plate is not empty, and its heights have zero mean.
  double mean = 0.0;
  for (float h : r.kept().back().heights) mean += h;
  EXPECT_NEAR(mean / static_cast<double>(r.kept().back().heights.size()), 0.0, 1e-6);
  EXPECT_GT(r.fields().back().pattern.contrast, 0.0);
}

bool same_counts(const EventCounts& a, const EventCounts& b) {
  for (const auto& field : EventCounts::fields)
    if (a.*field.member != b.*field.member) return false;
  return true;
}

// Every field of every sample, pattern and kept field, bit for bit.
bool same_record(const LayerRecord& a, const LayerRecord& b) {
  if (a.samples().size() != b.samples().size() || a.fields().size() != b.fields().size() ||
      a.kept().size() != b.kept().size())
    return false;
  for (std::size_t i = 0; i < a.samples().size(); ++i) {
    const LayerSample &p = a.samples()[i], &q = b.samples()[i];
    if (p.sample != q.sample || p.time != q.time || p.plate_height != q.plate_height ||
        p.plate_velocity != q.plate_velocity || p.layer_bottom != q.layer_bottom || p.layer_mean != q.layer_mean ||
        !same_counts(p.counts, q.counts))
      return false;
  }
  for (std::size_t i = 0; i < a.fields().size(); ++i) {
    const FieldSample &f = a.fields()[i], &g = b.fields()[i];
    const PatternObservables &p = f.pattern, &q = g.pattern;
    if (f.sample != g.sample || f.time != g.time || p.wavelength.wavelength != q.wavelength.wavelength ||
        p.wavelength.found != q.wavelength.found || p.contrast != q.contrast || p.symmetry.q2 != q.symmetry.q2 ||
        p.symmetry.q4 != q.symmetry.q4 || p.symmetry.q6 != q.symmetry.q6 ||
        std::memcmp(&p.peak_fraction, &q.peak_fraction, sizeof(double)) != 0)
      return false;
  }
  for (std::size_t i = 0; i < a.kept().size(); ++i)
    if (a.kept()[i].sample != b.kept()[i].sample || a.kept()[i].heights != b.kept()[i].heights) return false;
  return true;
}

TEST(LayerRecord, StopAndResumeRecordsExactlyWhatTheStraightRunRecords) {
  TempFolder tmp;
  const Scene s = record_scene(5);
  const Recorded straight = run_recorded(s, tmp.str("straight"), false);
  const std::string folder = tmp.str("stopped");
  const Recorded part = run_recorded(s, folder, false, 21);  // mid-cycle, after the cycle-2 checkpoint
  ASSERT_EQ(part.result.status, RunStatus::interrupted);
  const Recorded rest = run_recorded(s, folder, true);
  ASSERT_EQ(rest.result.status, RunStatus::finished);
  EXPECT_TRUE(same_record(straight.record, rest.record));
  // And the record in the final checkpoint reads back the same.
  LayerRecord reread(s.samples_per_cycle, 2, 2);
  const H5File cp = H5File::open_read(checkpoint_path(folder));
  reread.read(cp, cp.read_attribute<std::int64_t>("/", "next_sample"));
  EXPECT_TRUE(same_record(straight.record, reread));
}

TEST(LayerRecord, RefusesARecordOfAnotherLayoutOrEndingElsewhere) {
  TempFolder tmp;
  const Scene s = record_scene(2);
  run_recorded(s, tmp.str("run"), false);
  const H5File cp = H5File::open_read(checkpoint_path(tmp.str("run")));
  LayerRecord other_stride(s.samples_per_cycle, 4, 2);
  EXPECT_THROW(other_stride.read(cp, 17), std::runtime_error);
  LayerRecord same(s.samples_per_cycle, 2, 2);
  EXPECT_THROW(same.read(cp, 30), std::runtime_error);  // the record ends at sample 16
  EXPECT_NO_THROW(same.read(cp, 17));
}

TEST(LayerRecord, ARecordWrittenBeforeThePeakFractionWasMeasuredReadsItAsNotMeasured) {
  TempFolder tmp;
  const Scene s = record_scene(2);
  const Recorded run = run_recorded(s, tmp.str("run"), false);
  ASSERT_FALSE(run.record.fields().empty());
  for (const FieldSample& f : run.record.fields()) {
    EXPECT_GE(f.pattern.peak_fraction, 0.0);
    EXPECT_LE(f.pattern.peak_fraction, 1.0);
  }
  // The same checkpoint with the dataset removed, as an older build wrote it.
  const std::string path = checkpoint_path(tmp.str("run"));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Ldelete(file, "/layer/patterns/peak_fraction", H5P_DEFAULT), 0);
  H5Fclose(file);
  LayerRecord old(s.samples_per_cycle, 2, 2);
  old.read(H5File::open_read(path), 17);
  ASSERT_EQ(old.fields().size(), run.record.fields().size());
  for (std::size_t i = 0; i < old.fields().size(); ++i) {
    EXPECT_TRUE(std::isnan(old.fields()[i].pattern.peak_fraction));
    EXPECT_EQ(old.fields()[i].pattern.contrast, run.record.fields()[i].pattern.contrast);
  }
}

TEST(LayerRecord, OpenRefusesACheckpointWithoutARecordAndASamplingWithout32Phases) {
  TempFolder tmp;
  Scene s = record_scene(1);
  run_scene(s, {.folder = tmp.str("run"), .progress = false});  // no record
  EXPECT_THROW((void)open_layer_record(s, checkpoint_path(tmp.str("run")), true), std::invalid_argument);  // S = 8
  s.samples_per_cycle = 64;
  EXPECT_THROW((void)open_layer_record(s, checkpoint_path(tmp.str("run")), true), std::runtime_error);
  EXPECT_TRUE(open_layer_record(s, checkpoint_path(tmp.str("run")), false).samples().empty());  // a fresh record
}

}  // namespace
}  // namespace granular
