// The granular command line (experiments/granular.cpp), run as a process:
// every input error exits 2 with a message naming what is wrong (a missing
// scene file included); `check` refuses what `run` refuses; `run` into a
// folder holding a run is refused unless --resume or --overwrite, and says so;
// a resume names the cycle it continues from; the summary shows the energy
// the rebound floor added.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "support.hpp"

namespace granular {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

struct Outcome {
  int status = -1;
  std::string out, err;
};

Outcome granular_cli(const TempFolder& tmp, std::vector<std::string> args) {
  args.insert(args.begin(), GRANULAR_EXECUTABLE);
  Outcome o;
  o.status = testing::run_process(args, tmp.path() / "stdout.txt", tmp.path() / "stderr.txt");
  o.out = testing::read_text(tmp.path() / "stdout.txt");
  o.err = testing::read_text(tmp.path() / "stderr.txt");
  return o;
}

std::string write_scene(const TempFolder& tmp, const std::string& name, const std::string& extra = "",
                        const std::string& container = "") {
  const std::string path = tmp.str(name);
  std::ofstream(path) << "[layer]\nparticles = 100\nbox = 8.0\n"
                      << "[drive]\ngamma = 3.0\nf_star = 0.44\n"
                      << "[initial]\nseed = 2\n"
                      << "[run]\ncycles = 1\nsamples_per_cycle = 4\n"
                      << extra << container;
  return path;
}

TEST(GranularCli, AMissingSceneFileExits2NamingIt) {
  TempFolder tmp;
  const std::string missing = tmp.str("no_such_scene.toml");
  for (const char* command : {"check", "run"}) {
    const Outcome o = granular_cli(tmp, {command, missing});
    EXPECT_EQ(o.status, 2) << command << ": " << o.err;
    EXPECT_NE(o.err.find(missing), std::string::npos) << command << ": " << o.err;
  }
  const Outcome summary = granular_cli(tmp, {"summary", tmp.str("no_such_run")});
  EXPECT_EQ(summary.status, 2) << summary.err;
  EXPECT_NE(summary.err.find("no_such_run"), std::string::npos) << summary.err;
}

TEST(GranularCli, ACommandLineErrorExits2) {
  TempFolder tmp;
  EXPECT_EQ(granular_cli(tmp, {"run"}).status, 2);
  const Outcome both = granular_cli(tmp, {"run", write_scene(tmp, "s.toml"), "--resume", "--overwrite"});
  EXPECT_EQ(both.status, 2) << both.err;
  EXPECT_EQ(granular_cli(tmp, {"--help"}).status, 0);
}

// Regression: `check` passed a lid below the initial lattice and a periodic gas, which `run` refused.
TEST(GranularCli, CheckRefusesWhatRunRefuses) {
  TempFolder tmp;
  const std::string good = write_scene(tmp, "good.toml");
  const Outcome ok = granular_cli(tmp, {"check", good});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("neighbour grid"), std::string::npos) << ok.out;
  const std::string gas = write_scene(tmp, "gas.toml", "", "[container]\nkind = \"periodic_gas\"\n");
  const std::string lid = write_scene(tmp, "lid.toml", "", "[container]\nlid_height = 3.0\n");
  for (const auto& [file, key] : std::vector<std::pair<std::string, std::string>>{
           {gas, "container.kind"}, {lid, "container.lid_height"}}) {
    for (const std::string command : {"check", "run"}) {
      std::vector<std::string> args = {command, file};
      if (command == "run") args.insert(args.end(), {"--out", tmp.str("out")});
      const Outcome o = granular_cli(tmp, args);
      EXPECT_EQ(o.status, 2) << command << " " << file << ": " << o.out << o.err;
      EXPECT_NE(o.err.find(key), std::string::npos) << command << " " << file << ": " << o.err;
      EXPECT_NE(o.err.find(file), std::string::npos) << command << " " << file << ": " << o.err;
    }
  }
  EXPECT_FALSE(fs::exists(tmp.str("out")));
}

// Regression: a rerun without --resume replaced the run's checkpoint without a word.
TEST(GranularCli, RunRefusesAFolderHoldingARunAndNamesTheFlags) {
  TempFolder tmp;
  const std::string scene = write_scene(tmp, "s.toml");
  const std::string folder = tmp.str("run");
  ASSERT_EQ(granular_cli(tmp, {"run", scene, "--out", folder, "--quiet"}).status, 0);
  const std::string checkpoint = testing::read_text(folder + "/checkpoint.h5");

  const Outcome again = granular_cli(tmp, {"run", scene, "--out", folder, "--quiet"});
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(testing::read_text(folder + "/checkpoint.h5"), checkpoint);

  // A resume of the run extended to 2 cycles says where it continues from.
  const std::string longer = tmp.str("longer.toml");
  std::string text = testing::read_text(scene);
  text.replace(text.find("cycles = 1"), 10, "cycles = 2");
  std::ofstream(longer) << text;
  const Outcome resumed = granular_cli(tmp, {"run", longer, "--out", folder, "--resume"});
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("after cycle 1 of 2"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("energy added"), std::string::npos) << resumed.out;

  const Outcome over = granular_cli(tmp, {"run", scene, "--out", folder, "--overwrite", "--quiet"});
  EXPECT_EQ(over.status, 0) << over.err;
  EXPECT_NE(over.out.find("after 1 cycles"), std::string::npos) << over.out;

  const Outcome summary = granular_cli(tmp, {"summary", folder});
  EXPECT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("energy added"), std::string::npos) << summary.out;
}

// Snapshots at chosen phases of the drive: one HDF5 + XDMF pair per phase and
// cycle, at t = (cycle + phase) T, from the first sample on; a phase off the
// samples is refused naming the option.
TEST(GranularCli, RunWritesSnapshotsAtTheChosenPhasesAndRefusesPhasesOffTheSamples) {
  const TempFolder tmp;
  const std::string scene = write_scene(tmp, "scene.toml");  // 1 cycle of 4 samples
  std::string text = testing::read_text(scene);
  text.replace(text.find("cycles = 1"), 10, "cycles = 2");
  std::ofstream(scene) << text;
  const std::string folder = tmp.str("run");
  const Outcome o = granular_cli(tmp, {"run", scene, "--out", folder, "--quiet", "--snapshot-phases", "0,0.5"});
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(testing::file_names_in(folder + "/snapshots"),
            (std::set<std::string>{"cycle00000_phase0.500.h5", "cycle00000_phase0.500.xdmf",
                                   "cycle00001_phase0.000.h5", "cycle00001_phase0.000.xdmf",
                                   "cycle00001_phase0.500.h5", "cycle00001_phase0.500.xdmf",
                                   "cycle00002_phase0.000.h5", "cycle00002_phase0.000.xdmf"}));
  const std::string xml = testing::read_text(folder + "/snapshots/cycle00001_phase0.500.xdmf");
  EXPECT_NE(xml.find("cycle00001_phase0.500.h5:/position"), std::string::npos) << xml;

  const Outcome every = granular_cli(tmp, {"run", scene, "--out", tmp.str("every"), "--quiet", "--snapshot-phases",
                                           "0.25", "--snapshot-every", "2"});
  ASSERT_EQ(every.status, 0) << every.err;
  EXPECT_EQ(testing::file_names_in(tmp.str("every") + "/snapshots"),
            (std::set<std::string>{"cycle00000_phase0.250.h5", "cycle00000_phase0.250.xdmf"}));

  const Outcome off = granular_cli(tmp, {"run", scene, "--out", tmp.str("off"), "--quiet", "--snapshot-phases", "0.3"});
  EXPECT_EQ(off.status, 2);
  EXPECT_NE(off.err.find("--snapshot-phases"), std::string::npos) << off.err;
  EXPECT_NE(off.err.find("1/4"), std::string::npos) << off.err;
}

}  // namespace
}  // namespace granular
