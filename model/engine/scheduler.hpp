#pragma once
// The event queue: one pending event time per particle, kept in a complete
// binary tournament tree, so that the earliest event is found in O(1) and a
// particle's event is replaced in O(log N). Ties go to the lower index, which
// makes the order of events a function of the event times alone (determinism).
#include <cstdint>
#include <limits>
#include <vector>

namespace granular {

class EventTree {
 public:
  explicit EventTree(std::size_t count = 0) { resize(count); }

  void resize(std::size_t count) {
    leaves_ = 1;
    while (leaves_ < count) leaves_ *= 2;
    count_ = count;
    times_.assign(leaves_, std::numeric_limits<double>::infinity());
    winner_.assign(2 * leaves_, 0);
    for (std::size_t i = 0; i < leaves_; ++i) winner_[leaves_ + i] = static_cast<std::uint32_t>(i);
    for (std::size_t k = leaves_ - 1; k >= 1; --k) winner_[k] = better(winner_[2 * k], winner_[2 * k + 1]);
  }

  void set(std::size_t index, double time) {
    times_[index] = time;
    for (std::size_t k = (leaves_ + index) / 2; k >= 1; k /= 2) {
      const std::uint32_t w = better(winner_[2 * k], winner_[2 * k + 1]);
      if (winner_[k] == w && w != index) break;  // nothing above can change
      winner_[k] = w;
    }
  }

  [[nodiscard]] std::size_t earliest() const { return winner_[1]; }
  // The second earliest (ties to the lower index), or size() if there is none:
  // the earliest of the winners that earliest() beat on its way to the root,
  // one per level. The engine prefetches its event, the likely next one.
  [[nodiscard]] std::size_t runner_up() const {
    std::uint32_t best = static_cast<std::uint32_t>(leaves_);
    double best_time = std::numeric_limits<double>::infinity();
    for (std::size_t k = leaves_ + winner_[1]; k > 1; k /= 2) {
      const std::uint32_t w = winner_[k ^ 1];
      if (times_[w] < best_time || (times_[w] == best_time && w < best)) best = w, best_time = times_[w];
    }
    return best < count_ ? best : count_;
  }
  [[nodiscard]] double earliest_time() const { return times_[winner_[1]]; }
  [[nodiscard]] double time(std::size_t index) const { return times_[index]; }
  [[nodiscard]] std::size_t size() const { return count_; }

 private:
  [[nodiscard]] std::uint32_t better(std::uint32_t a, std::uint32_t b) const {
    return times_[b] < times_[a] ? b : a;  // a < b always: ties keep the lower index
  }

  std::size_t leaves_ = 1;
  std::size_t count_ = 0;
  std::vector<double> times_;
  std::vector<std::uint32_t> winner_;
};

}  // namespace granular
