// A `granular run` killed outright (SIGKILL: no handler, no last checkpoint)
// at three moments drawn with a fixed seed, resumed each time with --resume,
// ends in the same bits as the uninterrupted run: every file it leaves is
// complete (atomic writes) and a resume continues exactly. And SIGTERM and
// SIGINT stop it with status 130 and a checkpoint, from which it resumes
// exactly too.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "model/run/run.hpp"
#include "support.hpp"

namespace granular {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

// A few hundred spheres, a checkpoint every cycle: about a second of wall.
std::string write_scene(const TempFolder& tmp) {
  const std::string path = tmp.str("scene.toml");
  std::ofstream(path) << "[layer]\nparticles = 400\nbox = 12.0\n"
                      << "[drive]\ngamma = 3.0\nf_star = 0.44\n"
                      << "[initial]\nseed = 7\n"
                      << "[run]\ncycles = 24\nsamples_per_cycle = 8\ncheckpoint_every = 1\n";
  return path;
}

std::vector<std::string> run_args(const std::string& scene, const std::string& folder, bool resume) {
  std::vector<std::string> args = {GRANULAR_EXECUTABLE, "run", scene, "--out", folder, "--quiet"};
  if (resume) args.push_back("--resume");
  return args;
}

// The uninterrupted run's wall time (s), its checkpoint in folder.
double straight_run(const TempFolder& tmp, const std::string& scene, const std::string& folder) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(testing::run_process(run_args(scene, folder, false), tmp.path() / "out.txt", tmp.path() / "err.txt"), 0)
      << testing::read_text(tmp.path() / "err.txt");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Starts a run, sends it `signal` after `delay` s, and returns its exit status.
int run_and_signal(const TempFolder& tmp, const std::vector<std::string>& args, double delay, int signal) {
  const int pid = testing::spawn(args, tmp.path() / "out.txt", tmp.path() / "err.txt");
  std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  kill(pid, signal);
  return testing::wait_for(pid);
}

TEST(KillResume, ARunKilledThreeTimesAtRandomMomentsAndResumedEndsInTheUninterruptedRunsBits) {
  TempFolder tmp;
  const std::string scene = write_scene(tmp);
  const double wall = straight_run(tmp, scene, tmp.str("straight"));

  const std::string folder = tmp.str("killed");
  std::mt19937 moments(20240517);  // fixed: the same three moments at every run of the test
  std::uniform_real_distribution<double> fraction(0.1, 0.5);
  int killed = 0;
  for (int k = 0; k < 3; ++k) {
    const int status = run_and_signal(tmp, run_args(scene, folder, k > 0), fraction(moments) * wall, SIGKILL);
    killed += status == 128 + SIGKILL;
    EXPECT_TRUE(status == 128 + SIGKILL || status == 0) << "session " << k << ": status " << status << "\n"
                                                        << testing::read_text(tmp.path() / "err.txt");
  }
  EXPECT_GT(killed, 0) << "no session was killed: the run is faster than the moments drawn";
  ASSERT_EQ(testing::run_process(run_args(scene, folder, true), tmp.path() / "out.txt", tmp.path() / "err.txt"), 0)
      << testing::read_text(tmp.path() / "err.txt");
  testing::expect_same_checkpoint(checkpoint_path(tmp.str("straight")), checkpoint_path(folder));
}

// The clean stop: status 130 for SIGTERM and for SIGINT alike, a checkpoint
// written where the signal was seen, and a resume from it that ends in the bits
// of the uninterrupted run.
TEST(KillResume, SigtermAndSigintExit130WithACheckpointFromWhichTheRunResumesExactly) {
  TempFolder tmp;
  const std::string scene = write_scene(tmp);
  const double wall = straight_run(tmp, scene, tmp.str("straight"));
  const std::string folder = tmp.str("stopped");
  int stopped = 0;
  for (const int signal : {SIGTERM, SIGINT}) {
    const int status = run_and_signal(tmp, run_args(scene, folder, signal == SIGINT), 0.4 * wall, signal);
    const std::string err = testing::read_text(tmp.path() / "err.txt");
    EXPECT_TRUE(status == 130 || status == 0) << strsignal(signal) << ": status " << status << "\n" << err;
    if (status != 130) continue;
    ++stopped;
    EXPECT_TRUE(fs::exists(checkpoint_path(folder)));
    EXPECT_NE(testing::read_text(tmp.path() / "out.txt").find("interrupted; checkpoint written"), std::string::npos);
  }
  EXPECT_GT(stopped, 0) << "no session was stopped: the run is faster than the moments chosen";
  ASSERT_EQ(testing::run_process(run_args(scene, folder, true), tmp.path() / "out.txt", tmp.path() / "err.txt"), 0)
      << testing::read_text(tmp.path() / "err.txt");
  testing::expect_same_checkpoint(checkpoint_path(tmp.str("straight")), checkpoint_path(folder));
}

}  // namespace
}  // namespace granular
