#pragma once
// The command line every sweep-driven claim shares, so that a claim's driver
// owns only its sweep file and its verdict (docs/sweeps.md):
//
//   CLAIM list    [--preset P] [--root R] [--pending]  the points, each recorded / partial / not run;
//                 --pending: those not recorded, a line per task (its point names), for scripts
//   CLAIM run     [--preset P] [--root R] [--jobs J] [POINT ...]
//                 runs the points not yet recorded (or those named), J processes at a time,
//                 then writes summary.csv and prints the verdict
//   CLAIM point   POINT... [--preset P] [--root R]  points in this process, in order (what run and a
//                                                 batch task start; a ramp is one task)
//   CLAIM analyse POINT ...                       a point's outputs from its checkpoint
//   CLAIM verdict [--preset P] [--root R]        summary.csv and the verdict, from what is recorded
//   CLAIM rejudge [--preset P] [--root R]        this build's classifier and settle rule on each recorded
//                                                 point's committed states: which rows it would change
//                                                 (exit status 3 if any; those points must run again)
//
// POINT is a name from `list` or its index. --root (default data) holds the
// outputs: ROOT/CLAIM for the paper preset, ROOT/quick/CLAIM for quick. A
// point that fails does not stop the others; run lists it and exits 1; an
// interrupt (SIGINT, SIGTERM) is passed to the running points, which write
// their checkpoints, and run exits 130.
#include <functional>
#include <string>

#include "model/run/sweep.hpp"

namespace granular {

struct ClaimDriver {
  std::string name;        // the executable's and the claim's name
  std::string summary;     // one line for --help
  std::string sweep_file;  // relative to the working folder
  // Reads sweep.out_dir/summary.csv (written just before), prints the claim's
  // statement, value, tolerance and verdict, writes its verdict file, and
  // returns 0 (it may return 0 with the verdict "not yet decided").
  std::function<int(const Sweep& sweep)> verdict;
};

int sweep_main(int argc, char** argv, const ClaimDriver& claim);

// Runs commands (argv vectors, the program first), at most `jobs` at a time,
// in the order given; forwards SIGTERM to the running ones once a stop is
// requested (run.hpp) and starts no more. Returns each command's exit status
// (128 + signal for one killed by a signal; -1 for one never started).
std::vector<int> run_processes(const std::vector<std::vector<std::string>>& commands, int jobs);

}  // namespace granular
