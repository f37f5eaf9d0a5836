#pragma once
// Running a scene for its cycles: sampling at fixed drive phases, checkpoints
// every K cycles (and every M wall minutes, if asked), resume, progress on a
// terminal, and a clean stop on SIGINT or SIGTERM (a checkpoint is written
// first). Drivers of the claims build on this; what they measure they do in an
// Observer, called at every sample.
//
// A stop is seen within Simulation::poll_interval events, between samples too:
// the run then stops at that event and checkpoints there (its record's
// next_sample the sample not yet reached), and a resume from it ends in the
// same bits as the uninterrupted run.
//
// Outputs in the run folder (docs/scenes.md, "The runner"):
//   checkpoint.h5  the latest complete state (checkpoint.hpp), atomically replaced
//   cycles.csv     one row per finished cycle: counts by kind, wall time
//   scene.toml     the canonical scene the run used
#include <functional>
#include <string>

#include "model/run/checkpoint.hpp"

namespace granular {

// Called at each sample time t = s T / samples_per_cycle (s = 1, 2, ...), of
// drive phase s mod samples_per_cycle (0 at t = 0 mod T); sample s ends cycle
// k = (s - 1) / samples_per_cycle (integer division: cycle k is t in (kT, (k+1)T],
// and the cycle log's row "cycle k+1" counts the cycles finished at its end).
// It may read the simulation but not change it.
using Observer = std::function<void(const Simulation& sim, std::int64_t sample, double t)>;

// What to do with a run already in the folder (a checkpoint.h5 there): resume
// continues it (under the same scene only: load_checkpoint); overwrite starts
// over, removing that checkpoint first; with neither, run_scene refuses and
// changes nothing. A folder without a checkpoint starts afresh either way.
struct RunOptions {
  std::string folder;   // where checkpoint.h5, cycles.csv, scene.toml go
  bool resume = false;  // continue from folder/checkpoint.h5 if it exists
  // A progress line on stderr when stderr is a terminal (updated every 0.5 s
  // of wall time, from inside the event loop too), and a line on stdout
  // naming the cycle a resumed run continues from.
  bool progress = true;
  // Writes an Observer's record into every checkpoint file (save_checkpoint's
  // extra), so that the record and the state it belongs to are always one.
  std::function<void(H5File&)> save_with_checkpoint = {};
  bool overwrite = false;  // start over from a folder holding a run (with resume: an error)
  // Asked, beside the stop flag, at every sample and every poll_interval
  // events: true stops the run there as a signal does (a driver's own limit;
  // tests stop at a chosen event with it).
  std::function<bool(const Simulation&)> stop_when = {};
};

enum class RunStatus { finished, interrupted };

struct RunResult {
  RunStatus status = RunStatus::finished;
  RunRecord record;
  EventCounts counts;
  Diagnostics diagnostics;
  double time = 0.0;
  double final_overlap = 0.0;  // deepest overlap in the final state, by a full scan (D)
  std::int64_t resumed_at = 0;  // the sample a resumed run continued at; 0: started afresh
};

// Throws SceneError if run_scene refuses `scene` (see check_runnable), and
// std::runtime_error if the folder holds a run and options ask neither to
// resume nor to overwrite it, or if its checkpoint cannot be resumed.
RunResult run_scene(const Scene& scene, const RunOptions& options, const Observer& observe = {});

// Every check run_scene makes of a scene before it starts, so that a driver's
// `check` refuses what its `run` would: Scene::validate, then the runner's own,
// each a SceneError naming the key and the allowed range: a vibrated_box
// container (the runner sets up its initial layer; a periodic gas places its
// own spheres); a box of at least 2 lattice columns a side (a layer, not a
// column of spheres); a depth H at most the box side and below the lid; a lid
// above the initial lattice; a plate amplitude A at most the box side; and a
// neighbour grid of at most max(10^6, 100 P) cells (400 bytes per sphere).
void check_runnable(const Scene& scene);
inline constexpr double min_grid_cells_allowed = 1e6, grid_cells_per_sphere = 100.0;

// The run folder's file names.
std::string checkpoint_path(const std::string& folder);

// Installs SIGINT/SIGTERM handlers that ask the running loop to stop (the one
// process-wide flag of the code: a signal handler can reach nothing else).
void install_stop_handlers();
bool stop_requested();
void request_stop();  // as if a signal had arrived (tests)
void clear_stop();

// Writes the cycle log as CSV.
std::string cycles_csv(const RunRecord& record, double period);

}  // namespace granular
