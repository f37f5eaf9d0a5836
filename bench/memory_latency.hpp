#pragma once
// What a load costs where the engine's state lives: the time per load of a
// chase through a random cyclic permutation of 64-byte lines (each load's
// address is the previous load's value, so no two overlap: the latency), and
// of `chains` such chases interleaved (independent loads in flight together:
// what a gather with prefetches can reach). Working sets from the L1 to far
// beyond the last-level cache, so that the table shows where each level ends.
// The bound it gives the size sweep (bench/PERFORMANCE.md): an event whose
// data miss every cache pays about one DRAM latency per dependent line.
#include <cstddef>
#include <vector>

namespace granular::bench {

struct LoadCost {
  std::size_t bytes = 0;        // the working set
  double ns_dependent = 0.0;    // per load of one chase: the latency
  double ns_independent = 0.0;  // per load of `chains` interleaved chases
};

// One row per working set; each chase visits every line of the set, over at
// least `loads` loads in all. Deterministic (a fixed-seed permutation).
std::vector<LoadCost> measure_load_costs(const std::vector<std::size_t>& working_sets, std::size_t loads,
                                         int chains);

}  // namespace granular::bench
