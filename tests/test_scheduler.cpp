// Oracle test of the event queue (model/engine/scheduler.hpp): after every set(), the
// tournament tree's earliest() must be the index of the smallest time, the
// lowest such index on ties, exactly as std::min_element over the array says,
// and runner_up() the second of the (time, index) pairs in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "model/engine/scheduler.hpp"

namespace granular {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Times drawn so that ties are common (a few discrete values, infinity) as well
// as distinct continuous values, increases and decreases of the current winner.
double random_time(std::mt19937_64& rng, const std::vector<double>& times, std::size_t index) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u = unit(rng);
  if (u < 0.25) return static_cast<double>(rng() % 8);  // ties
  if (u < 0.35) return inf;                              // no event
  if (u < 0.45) return times[index] + unit(rng);         // postpone
  if (u < 0.55) return times[index] - unit(rng);         // advance (may go below every other)
  return 100.0 * unit(rng);
}

void check_against_brute_force(std::size_t n, std::uint64_t seed, int updates) {
  EventTree tree(n);
  ASSERT_EQ(tree.size(), n);
  std::vector<double> times(n, inf);
  std::mt19937_64 rng(seed);
  int failures = 0;
  for (int k = 0; k < updates && failures < 10; ++k) {
    // Mostly random slots; sometimes the current winner (the common case in a run).
    const std::size_t i = (k % 3 == 0) ? tree.earliest() : static_cast<std::size_t>(rng() % n);
    ASSERT_LT(i, n);
    const double t = random_time(rng, times, i);
    times[i] = t;
    tree.set(i, t);
    const auto best = static_cast<std::size_t>(std::min_element(times.begin(), times.end()) - times.begin());
    // The runner-up: the second of the (time, index) pairs in order, or n if there is none.
    std::size_t second = n;
    for (std::size_t s = 0; s < n; ++s)
      if (s != best && (second == n || times[s] < times[second])) second = s;
    if (tree.runner_up() != second) {
      ++failures;
      ADD_FAILURE() << "n " << n << ", update " << k << ": runner-up " << tree.runner_up() << ", brute force "
                    << second;
    }
    if (tree.earliest() != best || tree.earliest_time() != times[best] || tree.time(i) != t) {
      ++failures;
      ADD_FAILURE() << "n " << n << ", update " << k << " (slot " << i << " <- " << t << "): earliest "
                    << tree.earliest() << " at " << tree.earliest_time() << ", brute force " << best << " at "
                    << times[best];
    }
  }
  // All slots back to infinity: the lowest index wins the tie.
  for (std::size_t i = 0; i < n; ++i) tree.set(n - 1 - i, inf);
  EXPECT_EQ(tree.earliest(), 0u);
  EXPECT_EQ(tree.earliest_time(), inf);
}

TEST(EventTree, FreshTreeHasNoEventAndLowestIndexFirst) {
  for (std::size_t n : {1u, 2u, 3u, 5u, 1000u}) {
    EventTree tree(n);
    EXPECT_EQ(tree.earliest(), 0u) << n;
    EXPECT_EQ(tree.earliest_time(), inf) << n;
  }
}

TEST(EventTree, TiesGoToTheLowestIndex) {
  EventTree tree(7);
  tree.set(5, 1.0);
  tree.set(3, 1.0);
  tree.set(6, 1.0);
  EXPECT_EQ(tree.earliest(), 3u);
  tree.set(3, 2.0);
  EXPECT_EQ(tree.earliest(), 5u);
  tree.set(0, 1.0);
  EXPECT_EQ(tree.earliest(), 0u);
  tree.set(0, 0.5);
  tree.set(0, inf);
  EXPECT_EQ(tree.earliest(), 5u);
  EXPECT_EQ(tree.runner_up(), 6u);  // 5 and 6 at 1.0, 3 at 2.0
}

TEST(EventTree, RunnerUpOfOneSlotIsNone) {
  EventTree tree(1);
  tree.set(0, 1.0);
  EXPECT_EQ(tree.runner_up(), 1u);
  EventTree three(3);  // a padded leaf (index 3) never counts, even when every time is infinite
  EXPECT_EQ(three.runner_up(), 1u);
  three.set(1, 2.0);
  EXPECT_EQ(three.runner_up(), 0u);
}

TEST(EventTree, EarliestMatchesBruteForceForSizeOne) { check_against_brute_force(1, 101, 100000); }
TEST(EventTree, EarliestMatchesBruteForceForSizeTwo) { check_against_brute_force(2, 102, 100000); }
TEST(EventTree, EarliestMatchesBruteForceForSizeThree) { check_against_brute_force(3, 103, 100000); }
TEST(EventTree, EarliestMatchesBruteForceForSizeThousand) { check_against_brute_force(1000, 104, 100000); }

TEST(EventTree, EarliestMatchesBruteForceForNonPowersOfTwo) {
  for (std::size_t n : {5u, 6u, 7u, 9u, 17u, 31u, 33u, 63u, 65u, 127u, 129u, 999u, 1023u, 1025u})
    check_against_brute_force(n, 200 + n, 100000);
}

TEST(EventTree, ResizeStartsAfresh) {
  EventTree tree(4);
  tree.set(2, 1.0);
  tree.resize(9);
  EXPECT_EQ(tree.size(), 9u);
  EXPECT_EQ(tree.earliest_time(), inf);
  tree.set(8, 3.0);
  tree.set(7, 3.0);
  EXPECT_EQ(tree.earliest(), 7u);
}

}  // namespace
}  // namespace granular
