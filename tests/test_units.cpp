// Every HDF5 dataset the code writes names its unit (attribute "unit", in the
// spellings of model/engine/units.hpp): the checkpoint with its layer record,
// and the snapshot.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "model/engine/initial_condition.hpp"
#include "model/engine/units.hpp"
#include "model/io/hdf5_file.hpp"
#include "model/observe/layer_record.hpp"
#include "model/run/run.hpp"
#include "model/run/snapshot.hpp"
#include "support.hpp"

namespace granular {
namespace {

// Every dataset of the file carries a unit, and a known one; returns them by dataset.
std::map<std::string, std::string> units_of(const std::string& path) {
  const std::set<std::string> known = {unit::length,          unit::inverse_length, unit::time,
                                       unit::velocity,        unit::spin,           unit::inverse_mass,
                                       unit::inverse_inertia, unit::energy,         unit::wall_seconds,
                                       unit::one};
  const H5File f = H5File::open_read(path);
  std::map<std::string, std::string> units;
  const std::vector<std::string> datasets = f.datasets();
  EXPECT_FALSE(datasets.empty()) << path;
  for (const std::string& d : datasets) {
    if (!f.has_attribute(d, "unit")) {
      ADD_FAILURE() << path << ": dataset " << d << " has no unit";
      continue;
    }
    units[d] = f.read_attribute<std::string>(d, "unit");
    EXPECT_TRUE(known.contains(units[d])) << d << ": unit '" << units[d] << "' is not one of units.hpp's";
  }
  return units;
}

TEST(Units, EveryDatasetOfACheckpointWithItsLayerRecordNamesItsUnit) {
  testing::TempFolder tmp;
  Scene s = testing::small_scene(200, 8.0, 3.0, 0.44);
  s.cycles = 2;
  s.samples_per_cycle = 8;
  s.checkpoint_every = 0;
  LayerRecord record(s.samples_per_cycle, 2, 2);
  RunOptions options{.folder = tmp.str("run"), .progress = false};
  options.save_with_checkpoint = [&](H5File& f) { record.write(f); };
  run_scene(s, options, [&](const Simulation& sim, std::int64_t sample, double t) { record.observe(sim, sample, t); });
  const auto units = units_of(checkpoint_path(tmp.str("run")));
  EXPECT_EQ(units.at("/particles/position"), "D");
  EXPECT_EQ(units.at("/particles/velocity"), "sqrt(gD)");
  EXPECT_EQ(units.at("/particles/spin"), "sqrt(g/D)");
  EXPECT_EQ(units.at("/particles/time"), "sqrt(D/g)");
  EXPECT_EQ(units.at("/particles/inv_mass"), "1/m");
  EXPECT_EQ(units.at("/particles/contacts"), "1");
  EXPECT_EQ(units.at("/cycles/wall_seconds"), "s");
  EXPECT_EQ(units.at("/layer/samples/plate_velocity"), "sqrt(gD)");
  EXPECT_EQ(units.at("/layer/fields/heights"), "D");
  EXPECT_EQ(units.at("/layer/patterns/q4"), "1");
}

TEST(Units, EveryDatasetOfASnapshotNamesItsUnit) {
  testing::TempFolder tmp;
  Scene s = testing::small_scene(50, 6.0, 3.0, 0.44);
  Simulation sim(s, make_initial_layer(s));
  sim.run_until(1.0);
  write_snapshot(tmp.path() / "snap", sim, 1.0);
  const auto units = units_of(tmp.str("snap.h5"));
  EXPECT_EQ(units.at("/position"), "D");
  EXPECT_EQ(units.at("/speed"), "sqrt(gD)");
  EXPECT_EQ(units.at("/plate/corners"), "D");
  EXPECT_EQ(units.at("/vertices"), "1");
}

}  // namespace
}  // namespace granular
