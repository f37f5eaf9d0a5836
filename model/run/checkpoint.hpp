#pragma once
// Checkpoints: the complete state of a run in one HDF5 file, so that a resumed
// run continues bit for bit as the uninterrupted one would (docs/scenes.md,
// "The runner"). It holds the canonical scene text (a resume under another
// scene is refused), every sphere's delayed state, its pending event, the event
// counters and diagnostics, and the caller's run record (cycle log rows); every
// dataset names its unit (attribute "unit", units.hpp).
// Written atomically: write, fsync, rename (atomic_file.hpp).
//
// Format version 2 (this build writes it) ends with the root attribute
// "digest", H5File::content_digest of everything else in the file, the
// caller's groups included; a file whose contents do not match it is refused.
// Version 1 files (no digest) are still read, with the state checks below
// alone; the next checkpoint of the run is written as version 2.
//
// Whatever the version, a restored state is checked before it is used, and
// refused with a message naming what failed: every value finite; radii within
// the scene's diameter spread, inverse masses and inertias those of the scene's
// mass law; every sphere inside the container (side walls, above the plate's
// lowest point, below the lid) and slower than any contact of the scene could
// make it; stamps not after the checkpoint's time and pending events not
// before it; ids a permutation; every sphere in its stored cell; no overlap
// deeper than 1e-6 D (the grid's neighbours, and all pairs up to 10^4 spheres);
// and a cycle log of cycles 1, 2, ... whose times, wall times and cumulative
// counts never decrease, agreeing with the state's time and next sample.
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "model/engine/simulation.hpp"

namespace granular {

// What the run loop keeps besides the simulation: one row per finished cycle.
struct CycleRecord {
  std::int64_t cycle = 0;  // cycles finished
  double time = 0.0;       // sqrt(D/g)
  double wall_seconds = 0.0;
  EventCounts counts;      // cumulative
  // D, the deepest overlap at a contact in this cycle; NaN for cycles of a
  // checkpoint written before it was recorded.
  double deepest_overlap = std::numeric_limits<double>::quiet_NaN();
};

// The deepest overlap over those of some cycles that recorded it, the first of
// them, and how many (none: cycles = 0).
struct RecordedOverlap {
  std::int64_t first_cycle = 0;
  std::size_t cycles = 0;
  double deepest = 0.0;  // D
};
[[nodiscard]] RecordedOverlap recorded_overlap(std::span<const CycleRecord> rows);

struct RunRecord {
  std::vector<CycleRecord> cycles;
  std::int64_t next_sample = 1;  // the run continues at t = next_sample T / samples_per_cycle
  double wall_seconds = 0.0;     // total so far, over every session
  // The process CPU time the run took, over every session: its cost where the
  // wall time also counts other work on the cores (or a stopped process). NaN:
  // unknown (a checkpoint written before it was counted).
  double cpu_seconds = 0.0;
};

class H5File;
// extra, if given, adds the caller's own groups to the same file before it is
// closed (an Observer's record), so that they and the state are replaced together.
void save_checkpoint(const std::string& path, const Simulation& sim, const RunRecord& record,
                     const std::function<void(H5File&)>& extra = {});

struct Restored {
  Simulation simulation;
  RunRecord record;
};

// Throws std::runtime_error naming the file if the file's scene differs from
// `scene` but for run.cycles, run.checkpoint_every and run.checkpoint_minutes
// (naming the first key that differs), if its digest does not match, or if the
// state fails a check above (naming the check).
[[nodiscard]] Restored load_checkpoint(const std::string& path, const Scene& scene);

// The diagnostics of an open checkpoint alone (the deepest overlap and what the
// regularisations did, over the whole run), without restoring the run.
[[nodiscard]] Diagnostics read_diagnostics(const H5File& checkpoint);
// Its cycle log and wall time, likewise.
[[nodiscard]] RunRecord read_run_record(const H5File& checkpoint);

}  // namespace granular
