#include "memory_latency.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <numeric>
#include <random>

namespace granular::bench {
namespace {

struct alignas(64) Line {
  std::uint32_t next;  // index of the next line of the chase
  char pad[60];
};

// A single cycle through all n lines in a random order, so that the chase
// visits every line once per lap and the hardware prefetchers see no stride.
std::vector<Line> random_cycle(std::size_t n, std::mt19937_64& random) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin() + 1, order.end(), random);
  std::vector<Line> lines(n);
  for (std::size_t i = 0; i < n; ++i) lines[order[i]].next = order[(i + 1) % n];
  return lines;
}

// Seconds per load of `chains` chases started at evenly spaced points of the cycle.
double time_chase(const std::vector<Line>& lines, std::size_t loads, int chains) {
  std::vector<std::uint32_t> at(static_cast<std::size_t>(chains));
  std::uint32_t p = 0;
  const std::size_t gap = lines.size() / static_cast<std::size_t>(chains);
  for (int c = 0; c < chains; ++c) {
    at[static_cast<std::size_t>(c)] = p;
    for (std::size_t k = 0; k < gap; ++k) p = lines[p].next;
  }
  const std::size_t steps = loads / static_cast<std::size_t>(chains) + 1;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < steps; ++s)
    for (auto& a : at) a = lines[a].next;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Keep the result live, so that the loop is not optimised away.
  volatile std::uint32_t sink = std::accumulate(at.begin(), at.end(), 0u);
  (void)sink;
  return wall / static_cast<double>(steps * at.size());
}

}  // namespace

std::vector<LoadCost> measure_load_costs(const std::vector<std::size_t>& working_sets, std::size_t loads,
                                         int chains) {
  std::mt19937_64 random(1);
  std::vector<LoadCost> rows;
  for (const std::size_t bytes : working_sets) {
    const std::size_t n = std::max<std::size_t>(bytes / sizeof(Line), 2 * static_cast<std::size_t>(chains));
    const std::vector<Line> lines = random_cycle(n, random);
    const std::size_t count = std::max(loads, 2 * n);  // at least two laps: the first warms the caches
    time_chase(lines, n, 1);                            // one lap untimed: the pages faulted in
    rows.push_back({n * sizeof(Line), 1e9 * time_chase(lines, count, 1), 1e9 * time_chase(lines, count, chains)});
  }
  return rows;
}

}  // namespace granular::bench
