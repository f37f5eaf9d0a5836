#pragma once
// Running a scene for its cycles: sampling at fixed drive phases, checkpoints
// every K cycles, resume, progress on a terminal, and a clean stop on SIGINT or
// SIGTERM (a checkpoint is written first). Drivers of the claims build on this;
// what they measure they do in an Observer, called at every sample.
//
// Outputs in the run folder (README.md, "Runner outputs"):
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

struct RunOptions {
  std::string folder;   // where checkpoint.h5, cycles.csv, scene.toml go
  bool resume = false;  // continue from folder/checkpoint.h5 if it exists
  bool progress = true; // a progress line on stderr, when stderr is a terminal
  // Writes an Observer's record into every checkpoint file (save_checkpoint's
  // extra), so that the record and the state it belongs to are always one.
  std::function<void(H5File&)> save_with_checkpoint;
};

enum class RunStatus { finished, interrupted };

struct RunResult {
  RunStatus status = RunStatus::finished;
  RunRecord record;
  EventCounts counts;
  Diagnostics diagnostics;
  double time = 0.0;
  double final_overlap = 0.0;  // deepest overlap in the final state, by a full scan (D)
};

RunResult run_scene(const Scene& scene, const RunOptions& options, const Observer& observe = {});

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
