#pragma once
// Seeded random numbers whose bits do not depend on the standard library's
// distributions (which are implementation-defined): a 64-bit Mersenne Twister
// and 53-bit uniform doubles made by hand.
#include <cstdint>
#include <random>

namespace granular {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform on [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace granular
