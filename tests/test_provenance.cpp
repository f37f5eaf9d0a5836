// What the provenance lines are made of (model/io/provenance.hpp): a timestamp in
// ISO 8601, a machine class without host names, and the CPU time that tells a
// paused or shared session from a slow one.
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <thread>

#include "model/io/provenance.hpp"

namespace granular {
namespace {

TEST(Provenance, TimestampIsIso8601InUtc) {
  EXPECT_TRUE(std::regex_match(utc_timestamp(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << utc_timestamp();
}

TEST(Provenance, MachineClassNamesTheCoresAndNoPath) {
  const std::string m = machine_class();
  EXPECT_NE(m.find(" cores"), std::string::npos) << m;
  EXPECT_EQ(m.find('/'), std::string::npos) << m;
}

TEST(Provenance, CpuSecondsCountWorkButNotSleep) {
  const double before = process_cpu_seconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double slept = process_cpu_seconds() - before;
  EXPECT_LT(slept, 0.1);  // asleep, as a paused run is: wall passes, CPU does not
  volatile double sink = 0.0;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(300)) sink = sink + 1.0;
  const double worked = process_cpu_seconds() - before - slept;
  EXPECT_GT(worked, 0.05);  // busy for 0.3 s of wall: at least a sixth of it on a shared core
  EXPECT_LT(worked, 0.6);
}

}  // namespace
}  // namespace granular
