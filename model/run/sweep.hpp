#pragma once
// Sweeps: a base scene, the keys it varies with their values, the seeds, and a
// preset (the settle rule and what it sets on every point), expanded into
// points (point.hpp), each a checkpointed run that resumes where it stopped and
// is skipped once it is recorded (docs/sweeps.md).
//
// A sweep file (TOML):
//   [sweep]
//   claim = "fig2"                     # outputs go to ROOT/fig2 (paper) or ROOT/quick/fig2
//   base = "configs/sweeps/base.toml"  # a scene file, relative to the working folder
//   [[points]]                         # a group: the cartesian product of its lists, times its seeds
//   "layer.depth" = [2.71, 5.42]       # any scene key, as table.key; a list or one value
//   "drive.f_star" = [0.2, 0.3]
//   seeds = [1]                        # initial.seed; default [1]
//   [preset.paper]                     # one table per preset: paper and quick at least
//   settle_window = 20                 # SettleCriterion window and min_cycles
//   settle_min_cycles = 100
//   set = { "run.cycles" = 800 }       # scene keys set on every point, before the point's own
//   # [[preset.quick.points]]          # a preset may replace the sweep's groups with its own
//   [[ramps]]                          # ramps: for each combination of its lists and seeds,
//   "drive.f_star" = [0.44]            # the steps of `ramp` over `values`, in order, each step
//   ramp = "drive.gamma"               # continuing from the final state of the step before
//   values = [2.0, 2.4, 2.8, 2.4, 2.0] # (continuation.hpp), as an experiment ramps its drive
//   seeds = [1]                        # (a preset may replace them too: [[preset.quick.ramps]])
//   name = "down"                      # optional: prefixes its steps' names ("down_seed1_step00_...")
//
// Points are named by their varied values in the order the file gives them:
// "f_star0.2_depth2.71_seed1" (the key's last part, then the value, keys in
// sorted order); a ramp's steps "f_star0.44_seed1_step03_gamma2.8". A point
// is recorded when its row file exists and says it settled or ran its cap;
// a point whose values appear twice is refused.
//
// Outputs under out_dir: runs/NAME/ (the run folder), points/NAME.row.csv (its
// summary row), NAME.states.csv (its state cycle by cycle), NAME.h5 (the kept
// height fields at its strongest phase), NAME.provenance; and summary.csv, the
// rows of the recorded points (and of the others so far, settled = no).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "model/observe/settling.hpp"
#include "model/run/point.hpp"

namespace granular {

struct SweepPoint {
  std::string name;
  std::vector<std::pair<std::string, std::string>> values;  // varied key -> value as written
  Scene scene;
  std::string continues_from;  // a ramp step's previous step, by name; "" for every other point
  int group = -1;              // its [[points]] group, from 0 in the file's order; -1 for a ramp's step
};

struct Sweep {
  std::string claim, preset, source;  // source: the sweep file
  std::string root, out_dir;          // out_dir: ROOT[/PRESET]/CLAIM
  SettleCriterion settle;
  std::vector<std::string> varied_keys;  // every varied key but initial.seed, in order of first appearance
  std::vector<SweepPoint> points;
};

// Throws SceneError (naming the point and the key) for a point whose scene is
// invalid, std::runtime_error for a malformed sweep file or an unknown preset.
[[nodiscard]] Sweep load_sweep(const std::string& path, const std::string& preset, const std::string& root = "data");

// Another claim's sweep, CLAIM.toml beside this one's file, with its preset
// and root: for a claim that draws on the points another claim records.
[[nodiscard]] Sweep load_sibling_sweep(const Sweep& sweep, const std::string& claim);

// The index of a point by name or by number; throws naming the sweep otherwise.
[[nodiscard]] std::size_t find_point(const Sweep& sweep, const std::string& name_or_index);

// Where a point's outputs go: under OUT_DIR (ROOT/CLAIM), runs/NAME/ and
// points/NAME.*. The second form serves a driver that reads a claim's points
// by the names its summary lists, without loading its sweep.
struct PointPaths {
  std::string folder, row, states, fields, trace, provenance;
};
[[nodiscard]] PointPaths point_paths(const Sweep& sweep, const SweepPoint& point);
[[nodiscard]] PointPaths point_paths(const std::string& out_dir, const std::string& name);

// Recorded: its row says settled, or that it ran the point's cap (the sweep's
// cap now, so that raising it sends the point on).
[[nodiscard]] bool point_recorded(const Sweep& sweep, const SweepPoint& point);

// Runs one point (simulate = false: its outputs from its checkpoint) and writes
// its outputs and row. Returns 0, or 130 when interrupted. A ramp step not yet
// begun begins from its previous step's final state, which must be recorded
// (std::runtime_error otherwise, naming both).
int run_sweep_point(const Sweep& sweep, std::size_t index, bool simulate, const std::string& command);

// summary.csv from the points' rows (in the sweep's order; points not yet run
// are left out and listed in the return value).
std::vector<std::string> write_sweep_summary(const Sweep& sweep);

}  // namespace granular
