// Sweeps (model/run/sweep.hpp, sweep_cli.hpp) and the two-piece fit
// (model/observe/broken_line_fit.hpp): the expansion of a sweep file into
// points, its errors, the process pool, a whole quick sweep end to end
// (recorded points are skipped, a resumed point ends where an uninterrupted one
// does), and the fit's break on synthetic data whose break is known.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "model/io/csv_table.hpp"
#include "model/run/point.hpp"
#include "model/observe/broken_line_fit.hpp"
#include "model/run/ramps.hpp"
#include "model/run/sweep.hpp"
#include "model/run/sweep_cli.hpp"
#include "model/run/continuation.hpp"
#include "model/run/checkpoint.hpp"
#include "model/io/hdf5_file.hpp"
#include "support.hpp"

using namespace granular;
using granular::testing::TempFolder;

namespace {

// A claim's driver, in the folder of them all (experiments/CLAIM.cpp).
std::string driver(const std::string& claim) { return std::string(GRANULAR_DRIVER_DIR) + "/" + claim; }

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

const char* kBase = R"(
[layer]
depth = 2.71
box = 8.0
[drive]
gamma = 3.0
f_star = 0.44
[initial]
seed = 1
[run]
cycles = 4
samples_per_cycle = 32
checkpoint_every = 1
)";

// A sweep of two groups over the base above; `extra` is appended.
std::string sweep_text(const std::string& base, const std::string& extra = "") {
  return "[sweep]\nclaim = \"demo\"\nbase = \"" + base + "\"\n" + R"(
[[points]]
"drive.f_star" = [0.3, 0.6]
"layer.depth" = [2.71, 5.42]
seeds = [1, 2]
[[points]]
"material.mu" = 0.0
[preset.paper]
settle_window = 2
settle_min_cycles = 4
[preset.quick]
settle_window = 1
settle_min_cycles = 2
set = { "run.cycles" = 2 }
[[preset.quick.points]]
"drive.f_star" = [0.3, 0.6]
)" + extra;
}

struct SweepFiles {
  TempFolder dir;
  std::string base = dir.str("base.toml"), sweep = dir.str("sweep.toml");
  explicit SweepFiles(const std::string& extra = "") {
    write(base, kBase);
    write(sweep, sweep_text(base, extra));
  }
};

}  // namespace

TEST(Sweep, ExpandsEachGroupAsTheProductOfItsListsTimesItsSeeds) {
  const SweepFiles f;
  const Sweep s = load_sweep(f.sweep, "paper", f.dir.str("out"));
  ASSERT_EQ(s.points.size(), 2u * 2u * 2u + 1u);
  // The last key varies fastest, then the seeds; keys in their sorted order.
  EXPECT_EQ(s.points[0].name, "f_star0.3_depth2.71_seed1");
  EXPECT_EQ(s.points[1].name, "f_star0.3_depth2.71_seed2");
  EXPECT_EQ(s.points[2].name, "f_star0.3_depth5.42_seed1");
  EXPECT_EQ(s.points[7].name, "f_star0.6_depth5.42_seed2");
  EXPECT_EQ(s.points[8].name, "mu0_seed1");
  EXPECT_DOUBLE_EQ(s.points[2].scene.f_star, 0.3);
  EXPECT_EQ(s.points[2].scene.seed, 1u);
  // layer.depth replaces the base's particles count: P = N L^2 phi / (pi / 6).
  EXPECT_EQ(s.points[2].scene.particles, Scene::particles_for_depth(5.42, 8.0));
  EXPECT_DOUBLE_EQ(s.points[8].scene.contact.mu, 0.0);
  EXPECT_DOUBLE_EQ(s.points[0].scene.contact.mu, 0.5);  // the paper's, from the base
  // Standard keys have columns of their own; only mu is a varied column.
  EXPECT_EQ(s.varied_keys, std::vector<std::string>{"material.mu"});
  EXPECT_EQ(s.out_dir, f.dir.str("out") + "/demo");
  EXPECT_EQ(s.settle.window, 2);
  EXPECT_EQ(find_point(s, "mu0_seed1"), 8u);
  EXPECT_EQ(find_point(s, "3"), 3u);
  // Each point knows its group, so that the report lists each group apart.
  EXPECT_EQ(s.points[7].group, 0);
  EXPECT_EQ(s.points[8].group, 1);
  EXPECT_THROW((void)find_point(s, "no_such_point"), std::runtime_error);
}

TEST(Sweep, APresetSetsKeysOnEveryPointAndMayReplaceTheGroups) {
  const SweepFiles f;
  const Sweep s = load_sweep(f.sweep, "quick", f.dir.str("out"));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[1].name, "f_star0.6_seed1");
  EXPECT_EQ(s.points[1].scene.cycles, 2);
  EXPECT_EQ(s.out_dir, f.dir.str("out") + "/quick/demo");
}

TEST(Sweep, RefusesAnUnknownPresetAPointTwiceAndAnInvalidSceneNamingWhat) {
  const SweepFiles f;
  try {
    (void)load_sweep(f.sweep, "huge");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("presets: paper, quick"), std::string::npos) << e.what();
  }
  const SweepFiles twice("[[points]]\n\"material.mu\" = 0.0\n");
  EXPECT_THROW((void)load_sweep(twice.sweep, "paper"), std::runtime_error);
  const SweepFiles bad("[[points]]\n\"material.epsilon\" = 1.5\n");
  try {
    (void)load_sweep(bad.sweep, "paper");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("material.epsilon"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("epsilon1.5_seed1"), std::string::npos) << e.what();
  }
  const SweepFiles not_a_key("[[points]]\n\"epsilon\" = 0.5\n");
  EXPECT_THROW((void)load_sweep(not_a_key.sweep, "paper"), std::runtime_error);
}

TEST(Sweep, TheProcessPoolRunsEveryCommandAndReportsEachStatus) {
  const std::vector<std::vector<std::string>> commands = {
      {"/bin/sh", "-c", "exit 0"}, {"/bin/sh", "-c", "exit 3"}, {"/bin/sh", "-c", "kill -9 $$"},
      {"/no/such/program"},        {"/bin/sh", "-c", "exit 0"}};
  const std::vector<int> status = run_processes(commands, 2);
  EXPECT_EQ(status, (std::vector<int>{0, 3, 128 + 9, 127, 0}));
}

TEST(Sweep, RunsAPointRecordsItsRowAndAResumedPointEndsAsAnUninterruptedOne) {
  const SweepFiles f;
  const Sweep whole = load_sweep(f.sweep, "paper", f.dir.str("whole"));
  ASSERT_EQ(run_sweep_point(whole, 0, true, "test"), 0);
  EXPECT_TRUE(point_recorded(whole, whole.points[0]));
  const CsvTable row = CsvTable::read(point_paths(whole, whole.points[0]).row);
  EXPECT_EQ(row.cell(0, "point"), "f_star0.3_depth2.71_seed1");
  EXPECT_EQ(row.number(0, "cycles"), 4);
  EXPECT_EQ(row.number(0, "cap"), 4);
  EXPECT_NEAR(row.number(0, "depth"), 2.71, 0.02);
  // The point's height fields: every dataset names its unit.
  const H5File fields = H5File::open_read(point_paths(whole, whole.points[0]).fields);
  EXPECT_EQ(fields.read_attribute<std::string>("/heights", "unit"), "D");
  EXPECT_EQ(fields.read_attribute<std::string>("/time", "unit"), "sqrt(D/g)");
  EXPECT_EQ(fields.read_attribute<std::string>("/sample", "unit"), "1");
  EXPECT_EQ(fields.datasets().size(), 3u);
  // They are the checkpoint's kept fields at their samples, within half a unit
  // of the point's last decimal, and not all of them exactly.
  {
    const H5File checkpoint = H5File::open_read(checkpoint_path(point_paths(whole, whole.points[0]).folder));
    const std::vector<std::int64_t> kept = checkpoint.read_dataset<std::int64_t>("/layer/fields/sample").values;
    const std::vector<float> exact = checkpoint.read_dataset<float>("/layer/fields/heights").values;
    const std::vector<std::int64_t> samples = fields.read_dataset<std::int64_t>("/sample").values;
    const ShapedArray<float> heights = fields.read_dataset<float>("/heights");
    ASSERT_EQ(heights.shape.size(), 3u);
    ASSERT_FALSE(samples.empty());
    const std::size_t cells = heights.shape[1] * heights.shape[2];
    double worst = 0.0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto at = std::find(kept.begin(), kept.end(), samples[k]);
      ASSERT_NE(at, kept.end()) << "sample " << samples[k];
      const std::size_t j = static_cast<std::size_t>(at - kept.begin());
      for (std::size_t c = 0; c < cells; ++c)
        worst = std::max(worst, std::abs(static_cast<double>(heights.values[k * cells + c]) -
                                         static_cast<double>(exact[j * cells + c])));
    }
    EXPECT_LE(worst, 0.5 * std::pow(10.0, -kPointHeightDecimals) + 1e-5);
    EXPECT_GT(worst, 0.0);
  }

  // The same point in two sessions: 2 cycles, then on to its cap of 4.
  const Sweep split = load_sweep(f.sweep, "paper", f.dir.str("split"));
  Sweep first = split;
  first.points[0].scene.cycles = 2;
  ASSERT_EQ(run_sweep_point(first, 0, true, "test"), 0);
  EXPECT_FALSE(point_recorded(split, split.points[0]));  // its cap is 4
  ASSERT_EQ(run_sweep_point(split, 0, true, "test"), 0);
  const std::string a = granular::testing::read_text(point_paths(whole, whole.points[0]).states);
  const std::string b = granular::testing::read_text(point_paths(split, split.points[0]).states);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a.empty());
}

// A fresh clone holds a point's row but not its checkpoint: running it again
// from cycle 0 would replace the finished row with partial ones as it goes, so
// it is refused, and the row is left as it was.
TEST(Sweep, ARowWithoutItsCheckpointIsNotRunAgainFromTheStart) {
  const SweepFiles f;
  Sweep s = load_sweep(f.sweep, "paper", f.dir.str("out"));
  ASSERT_EQ(run_sweep_point(s, 0, true, "test"), 0);
  const PointPaths paths = point_paths(s, s.points[0]);
  const std::string row = granular::testing::read_text(paths.row);
  std::filesystem::remove(checkpoint_path(paths.folder));
  s.points[0].scene.cycles = 6;  // a longer cap: the point is no longer recorded
  EXPECT_THROW(run_sweep_point(s, 0, true, "test"), std::runtime_error);
  EXPECT_EQ(granular::testing::read_text(paths.row), row);
  EXPECT_FALSE(std::filesystem::exists(checkpoint_path(paths.folder)));
}

TEST(Sweep, SummaryHoldsTheRecordedRowsAndListsTheOthers) {
  const SweepFiles f;
  const Sweep s = load_sweep(f.sweep, "quick", f.dir.str("out"));
  ASSERT_EQ(run_sweep_point(s, 1, true, "test"), 0);
  const std::vector<std::string> missing = write_sweep_summary(s);
  EXPECT_EQ(missing, std::vector<std::string>{"f_star0.3_seed1"});
  const CsvTable t = CsvTable::read(s.out_dir + "/summary.csv");
  ASSERT_EQ(t.rows(), 1u);
  EXPECT_EQ(t.cell(0, "point"), "f_star0.6_seed1");
  ASSERT_FALSE(t.comments().empty());
  EXPECT_NE(t.comments()[1].find("units"), std::string::npos);
}

// The quick preset of a claim driver, end to end through its own command line:
// every point runs in a child process, the summary and the verdict are written,
// and a second run finds nothing to do.
TEST(Sweep, Fig2QuickPresetRunsEndToEndAndSkipsRecordedPoints) {
  TempFolder out;
  const std::string fig2 = driver("fig2");
  const std::string run = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + fig2 + " run --preset quick --root " +
                          out.str() + " > " + out.str("log") + " 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  const CsvTable t = CsvTable::read(out.str("quick/fig2/summary.csv"));
  EXPECT_EQ(t.rows(), 4u);
  EXPECT_TRUE(std::filesystem::exists(out.str("quick/fig2/verdict.csv")));
  EXPECT_TRUE(std::filesystem::exists(out.str("quick/fig2/curve.csv")));
  ASSERT_EQ(std::system(run.c_str()), 0);
  EXPECT_NE(granular::testing::read_text(out.str("log")).find("0 of 4 points to run"), std::string::npos);

  // rejudge replays the rule on the committed states as the run applied it:
  // on its own runs it changes nothing, and it names a row that says otherwise.
  const std::string rejudge = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + fig2 +
                              " rejudge --preset quick --root " + out.str() + " > " + out.str("rejudge") + " 2>&1";
  EXPECT_EQ(std::system(rejudge.c_str()), 0) << granular::testing::read_text(out.str("rejudge"));
  EXPECT_NE(granular::testing::read_text(out.str("rejudge")).find("0 of 4 recorded points would change"),
            std::string::npos);
  const std::string row_file = out.str("quick/fig2/points/" + t.cell(0, "point") + ".row.csv");
  std::string row = granular::testing::read_text(row_file);
  const std::string committed = row;
  const std::string recorded = "," + t.cell(0, "pattern") + ",";
  ASSERT_NE(row.find(recorded), std::string::npos);
  row.replace(row.find(recorded), recorded.size(), t.cell(0, "pattern") == "hexagons" ? ",stripes," : ",hexagons,");
  write(row_file, row);
  const int status = std::system(rejudge.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << granular::testing::read_text(out.str("rejudge"));
  EXPECT_NE(granular::testing::read_text(out.str("rejudge")).find("CHANGES"), std::string::npos);

  // A row whose class share alone differs is named, and --rewrite restores it
  // from the committed states, saying so in the point's provenance.
  write(row_file, committed);
  const CsvTable original = CsvTable::read(row_file);
  granular::CsvRow wrong;
  for (const std::string& c : original.header()) wrong.add(c, c == "class_share" ? "0.123" : original.cell(0, c));
  write(row_file, wrong.header() + "\n" + wrong.line() + "\n");
  EXPECT_NE(std::system(rejudge.c_str()), 0);
  EXPECT_NE(granular::testing::read_text(out.str("rejudge")).find("rejudge --rewrite rewrites it"), std::string::npos)
      << granular::testing::read_text(out.str("rejudge"));
  const std::string rewrite = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + fig2 +
                              " rejudge --rewrite --preset quick --root " + out.str() + " > " + out.str("rewrite") +
                              " 2>&1";
  EXPECT_EQ(std::system(rewrite.c_str()), 0) << granular::testing::read_text(out.str("rewrite"));
  EXPECT_EQ(CsvTable::read(row_file).cell(0, "class_share"), original.cell(0, "class_share"));
  const std::string provenance = row_file.substr(0, row_file.size() - std::string(".row.csv").size()) + ".provenance";
  EXPECT_NE(granular::testing::read_text(provenance).find("class_share 0.123 -> "), std::string::npos);
  EXPECT_EQ(std::system(rejudge.c_str()), 0) << granular::testing::read_text(out.str("rejudge"));
}

// Every claim of configs/claims.csv with a sweep of its own (its driver beside
// fig2's), its quick preset end to end: each point it lists runs, one row per
// point is recorded, and the verdict table is well formed.
std::vector<std::string> sweep_claims() {
  const CsvTable claims = CsvTable::read(std::string(GRANULAR_SOURCE_DIR) + "/configs/claims.csv");
  std::vector<std::string> names;
  for (std::size_t r = 0; r < claims.rows(); ++r)
    if (!claims.cell(r, "sweep").empty()) names.push_back(claims.cell(r, "claim"));
  return names;
}

class QuickPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(QuickPreset, RunsEveryListedPointAndWritesItsVerdict) {
  const std::string claim = GetParam();
  TempFolder out;
  const std::string in_source = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + driver(claim);
  const std::string list = in_source + " list --preset quick > " + out.str("list") + " 2>&1";
  ASSERT_EQ(std::system(list.c_str()), 0) << granular::testing::read_text(out.str("list"));
  std::istringstream listed(granular::testing::read_text(out.str("list")));
  std::size_t points = 0;
  for (std::string line; std::getline(listed, line);) points += !line.empty();
  ASSERT_GE(points, 1u);

  const std::string run = in_source + " run --preset quick --root " + out.str() + " > " + out.str("log") + " 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  const CsvTable t = CsvTable::read(out.str("quick/" + claim + "/summary.csv"));
  EXPECT_EQ(t.rows(), points);
  // Each point's layer trace, its last kLayerTraceCycles cycles as Figure 1's.
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const granular::LayerTrace trace =
        granular::read_layer_trace(out.str("quick/" + claim + "/points/" + t.cell(r, "point") + ".trace.csv"));
    const double cycles = (trace.time.back() - trace.time.front()) / trace.period;
    EXPECT_NEAR(cycles, static_cast<double>(std::min<std::int64_t>(granular::kLayerTraceCycles,
                                                                   static_cast<std::int64_t>(t.number(r, "cycles")))),
                1.0) << t.cell(r, "point");
  }
  // A well-formed table, as the report and the paper read it (a statement with
  // an unquoted comma in it once was not).
  const CsvTable verdict = CsvTable::read(out.str("quick/" + claim + "/verdict.csv"));
  EXPECT_GE(verdict.rows(), 1u);
  EXPECT_TRUE(verdict.has("verdict"));
}

INSTANTIATE_TEST_SUITE_P(EveryRegisteredClaim, QuickPreset, ::testing::ValuesIn(sweep_claims()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// The epsilon fit's verdict on hand-written rows of the paper preset's points:
// a 30 % drop agrees, a 10 % drop differs, a flat layer has no wavelength, and
// a point under 100 cycles does not count.
std::string eps_fit_verdict(const std::vector<std::pair<std::string, std::string>>& epsilon_rows) {
  TempFolder out;
  std::filesystem::create_directories(out.path() / "eps_fit" / "points");
  for (const auto& [epsilon, cells] : epsilon_rows) {
    std::ofstream row(out.path() / "eps_fit" / "points" / ("f_star0.205_depth2.71_epsilon" + epsilon + "_seed1.row.csv"));
    row << "point,settled,cycles,cap,pattern,lambda,lambda_spread,lambda_star,core_hours\n"
        << "f_star0.205_depth2.71_epsilon" << epsilon << "_seed1," << cells << ",0.1\n";
  }
  const std::string run = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + driver("eps_fit") +
                          " verdict --root " + out.str() + " > " + out.str("log") + " 2>&1";
  EXPECT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  return granular::testing::read_text(out.str("eps_fit/verdict.csv"));
}

TEST(Sweep, EpsFitVerdictDecidesTheDropFromTheRecordedWavelengths) {
  const auto drop_row = [](const std::string& verdict) {
    const auto at = verdict.find("lambda falls by 30 %");
    if (at == std::string::npos) return std::string("(no such row in: ") + verdict + ")";
    return verdict.substr(at, verdict.find('\n', at) - at);
  };
  EXPECT_NE(drop_row(eps_fit_verdict({{"0.5", "yes,100,300,squares,20,0.5,7.4"}, {"0.8", "no,300,300,stripes,14,0.5,5.2"}}))
                .find(",agrees,"), std::string::npos);
  EXPECT_NE(drop_row(eps_fit_verdict({{"0.5", "yes,100,300,squares,20,0.5,7.4"}, {"0.8", "yes,120,300,stripes,18,0.5,6.6"}}))
                .find(",differs,"), std::string::npos);
  EXPECT_NE(drop_row(eps_fit_verdict({{"0.5", "yes,100,300,squares,20,0.5,7.4"}, {"0.8", "yes,100,300,flat,18,0.5,6.6"}}))
                .find("flat at 0.8"), std::string::npos);
  EXPECT_NE(drop_row(eps_fit_verdict({{"0.5", "yes,100,300,squares,20,0.5,7.4"}, {"0.8", "yes,60,300,stripes,14,0.5,5.2"}}))
                .find("not yet decided"), std::string::npos);
}

// Figure 2's collapse on hand-written rows of the paper preset's points at
// f* = 0.2, 0.25 and 0.3, lambda* 8, 6.5 and 5.5 at both depths but 5 % longer
// at N = 5.42: three f* judged, RMS 0.049, agrees. Lengthen the deep layer's
// lambda at 0.2 to L/2.9 and that f* is box-bound: drawn open (curve.csv), left
// out, and two f* are too few to decide. Run that f* again in L = 150 D, where
// the same lambda is L/4.3, and the wider box's point stands for it: judged
// again, the box-bound one superseded and not drawn.
std::string fig2_collapse(double deep_lambda_over_box_at_0_2, bool wider_box_at_0_2 = false) {
  TempFolder out;
  std::filesystem::create_directories(out.path() / "fig2" / "points");
  const auto row = [&](double f_star, double depth, double box, double lambda_star, double over_box) {
    std::ostringstream name;
    name << "f_star" << f_star << (box == 100.0 ? "" : "_box" + std::to_string(static_cast<int>(box))) << "_depth"
         << depth << "_seed1";
    std::ofstream(out.path() / "fig2" / "points" / (name.str() + ".row.csv"))
        << "point,f_star,depth,box,seed,settled,cycles,cap,pattern,lambda_star,lambda_star_spread,lambda_over_box,"
           "core_hours\n"
        << name.str() << ',' << f_star << ',' << depth << ',' << box << ",1,no,150,150,disordered," << lambda_star
        << ",0.05," << over_box << ",0.1\n";
  };
  for (const auto& [f_star, lambda_star] : std::vector<std::pair<double, double>>{{0.2, 8.0}, {0.25, 6.5}, {0.3, 5.5}}) {
    row(f_star, 2.71, 100.0, lambda_star, lambda_star * 2.71 / 100.0);
    row(f_star, 5.42, 100.0, 1.05 * lambda_star, f_star == 0.2 ? deep_lambda_over_box_at_0_2 : 0.3);
  }
  if (wider_box_at_0_2) row(0.2, 5.42, 150.0, 1.05 * 8.0, deep_lambda_over_box_at_0_2 * 100.0 / 150.0);
  const std::string run = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + driver("fig2") +
                          " verdict --root " + out.str() + " > " + out.str("log") + " 2>&1";
  EXPECT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  const std::string verdict = granular::testing::read_text(out.str("fig2/verdict.csv"));
  const auto at = verdict.find("lambda* collapses over depth");
  if (at == std::string::npos) return "(no collapse row in: " + verdict + ")";
  const CsvTable curve = CsvTable::read(out.str("fig2/curve.csv"));
  int open = 0, wide = 0;
  for (std::size_t r = 0; r < curve.rows(); ++r) {
    open += curve.cell(r, "box_bound") == "1";
    wide += curve.number(r, "box") == 150.0;
  }
  return verdict.substr(at, verdict.find('\n', at) - at) + " | open " + std::to_string(open) + " | of rows " +
         std::to_string(curve.rows()) + " in L = 150 D " + std::to_string(wide);
}

TEST(Sweep, Fig2CollapseLeavesOutTheFStarWhereABoxHoldsFewerThanThreeWavelengthsUnlessAWiderBoxRanIt) {
  const std::string judged = fig2_collapse(0.3);
  EXPECT_NE(judged.find("collapse,0.0487"), std::string::npos) << judged;
  EXPECT_NE(judged.find(",agrees,3,"), std::string::npos) << judged;
  EXPECT_NE(judged.find("| open 0"), std::string::npos) << judged;
  const std::string box_bound = fig2_collapse(1.0 / 2.9);
  EXPECT_NE(box_bound.find("2 of 3 f* at both depths judged"), std::string::npos) << box_bound;
  EXPECT_NE(box_bound.find(",not yet decided,2,"), std::string::npos) << box_bound;
  EXPECT_NE(box_bound.find("| open 1"), std::string::npos) << box_bound;
  const std::string rerun = fig2_collapse(1.0 / 2.9, true);
  EXPECT_NE(rerun.find("collapse,0.0487"), std::string::npos) << rerun;
  EXPECT_NE(rerun.find(",agrees,3,"), std::string::npos) << rerun;
  EXPECT_NE(rerun.find("| open 0 | of rows 6 in L = 150 D 1"), std::string::npos) << rerun;
}

// The box study's verdict on hand-written rows of the paper preset's points at
// f* = 0.44 in L = 40 D beside Figure 1's panel (b) in L = 100 D (lambda 20 D,
// stripes): 3 % longer and stripes agrees on both; 10 % longer and squares
// differs on both; the seeds' difference is their relative one; a point with no
// L = 100 D reference (f* = 0.8, no Figure 2 summary) decides nothing.
TEST(Sweep, BoxSizeVerdictJudgesEachPointAgainstTheSameFStarInThePapersBox) {
  TempFolder out;
  std::filesystem::create_directories(out.path() / "box_size" / "points");
  std::filesystem::create_directories(out.path() / "fig1");
  std::ofstream(out.path() / "fig1" / "summary.csv")
      << "panel,gamma,f_star,particles,box,cycles,settled,pattern,lambda,wall_s\n"
      << "b,3,0.44,60000,100,640,yes,stripes,20,3600\n";
  const auto row = [&](const std::string& point, const std::string& cells) {
    std::ofstream(out.path() / "box_size" / "points" / (point + ".row.csv"))
        << "point,settled,cycles,cap,pattern,lambda,lambda_spread,core_hours\n" << point << ',' << cells << ",0.1\n";
  };
  row("f_star0.44_box40_depth5.42_seed1", "yes,150,300,stripes,20.6,0.2");
  row("f_star0.44_box40_depth5.42_seed2", "no,300,300,squares,22,0.2");
  row("f_star0.8_box40_depth5.42_seed1", "yes,150,300,stripes,21,0.2");
  const std::string run = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + driver("box_size") +
                          " verdict --root " + out.str() + " > " + out.str("log") + " 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  const std::string verdict = granular::testing::read_text(out.str("box_size/verdict.csv"));
  const auto line = [&](const std::string& start) {
    const auto at = verdict.find(start);
    return at == std::string::npos ? "(no row " + start + " in: " + verdict + ")"
                                   : verdict.substr(at, verdict.find('\n', at) - at);
  };
  EXPECT_NE(line("f* = 0.44 in L = 40 D seed 1: lambda").find(",0.030,"), std::string::npos) << verdict;
  EXPECT_NE(line("f* = 0.44 in L = 40 D seed 1: lambda").find(",agrees,"), std::string::npos) << verdict;
  EXPECT_NE(line("f* = 0.44 in L = 40 D seed 1: the class").find(",agrees,"), std::string::npos) << verdict;
  EXPECT_NE(line("f* = 0.44 in L = 40 D seed 2: lambda").find(",differs,"), std::string::npos) << verdict;
  EXPECT_NE(line("f* = 0.44 in L = 40 D seed 2: the class").find("stripes,squares,,,differs"), std::string::npos)
      << verdict;
  EXPECT_NE(line("f* = 0.44 in L = 40 D seed 2: wavelengths").find(",1.8,"), std::string::npos) << verdict;
  EXPECT_NE(line("f* = 0.44 in L = 40 D: the two seeds").find(",0.066,"), std::string::npos) << verdict;
  EXPECT_NE(line("f* = 0.80 in L = 40 D seed 1: lambda").find("not yet decided"), std::string::npos)
      << verdict;
}

// The onset's verdict on hand-written rows of the quick preset's ramp (Gamma
// 2.2, 3.0, 2.2 at f* = 0.44): a crossing between 2.2 and 3.0 is an onset at
// 2.6, within 0.3 of pi^2/4; an up leg run to its top with no pattern bounds
// the onset above it, 3.0, beyond the tolerance; one short of its top decides nothing.
// A layer trace whose bottom rests on the plate for `rest` of each cycle T
// after landing, then flies, reaching its apogee `rise` T after take-off
// (half parabolas either side, 3 D high; the plate's stroke 1e-3 D, so the
// bottom's apogee is the flight's): t_d = rest + rise, t_g = 1 - t_d.
void write_f2_trace(const std::string& path, double rest, double rise) {
  constexpr int S = 64;
  const double T = 4.0, A = 1e-3, up = rise * T, down = (1.0 - rest - rise) * T;
  std::ostringstream o;
  o.precision(12);
  o << "# drive period T = " << T << " sqrt(D/g), amplitude A = " << A << " D; hand-made\n"
    << "sample,time,phase_over_T,plate_height,plate_velocity,layer_bottom,layer_mean,plate_contacts\n";
  for (int i = 0; i <= 8 * S; ++i) {
    const double t = i * T / S, u = t - T * std::floor(t / T) - rest * T - up;  // time from the apogee
    const double plate = A * std::sin(2.0 * M_PI * t / T);
    const double x = u < 0.0 ? u / up : u / down, gap = u < -up ? 0.0 : 3.0 * (1.0 - x * x);
    o << i << ',' << t << ',' << static_cast<double>(i % S) / S << ',' << plate << ",0," << plate + gap << ','
      << plate + gap + 3.0 << ",0\n";
  }
  write(path, o.str());
}

// The verdict of hand-written rows of the quick preset's ramp; a step given a
// (rest, rise) has a layer trace too.
std::string gamma_c_verdict_file(const std::vector<std::string>& patterns,
                                 const std::vector<std::pair<double, double>>& flights = {}) {
  TempFolder out;
  const std::filesystem::path points = out.path() / "quick" / "gamma_c" / "points";
  std::filesystem::create_directories(points);
  const std::vector<std::string> steps = {"step00_gamma2.2", "step01_gamma3", "step02_gamma2.2"};
  const std::vector<std::string> gammas = {"2.2", "3", "2.2"};
  for (std::size_t k = 0; k < patterns.size(); ++k) {
    const std::string point = "f_star0.44_seed1_" + steps[k];
    std::ofstream row(points / (point + ".row.csv"));
    row << "point,gamma,f_star,depth,cycles,cap,settled,pattern,period,core_hours\n"
        << point << ',' << gammas[k] << ",0.44,5.42,60,4,yes," << patterns[k] << ",f/2,0.1\n";
    if (k < flights.size())
      write_f2_trace((points / (point + ".trace.csv")).string(), flights[k].first, flights[k].second);
  }
  const std::string run = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + driver("gamma_c") +
                          " verdict --preset quick --root " + out.str() + " > " + out.str("log") + " 2>&1";
  EXPECT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  return granular::testing::read_text(out.str("quick/gamma_c/verdict.csv"));
}

// Its row on the onset going up.
std::string gamma_c_verdict(const std::vector<std::string>& patterns) {
  const std::string verdict = gamma_c_verdict_file(patterns);
  const auto at = verdict.find("onset going up");
  return at == std::string::npos ? verdict : verdict.substr(at, verdict.find('\n', at) - at);
}

// The mechanism from the steps' layer traces: a flat step resting a fifth of
// its cycle has t_d - t_g = 0.2 T > 0, a patterned one flying the whole cycle
// with its apogee in the middle t_d = t_g; with the flat step's apogee early
// (t_d - t_g = -0.2 T) and the patterned one's late (+0.2 T) both differ;
// steps without traces decide nothing.
TEST(Sweep, GammaCJudgesTheMechanismFromTheStepsLayerTraces) {
  const std::string both = gamma_c_verdict_file({"flat", "squares"}, {{0.2, 0.4}, {0.0, 0.5}});
  EXPECT_NE(both.find("t_d > t_g in the flat steps,yes,1 of 1 steps,,above twice its error,agrees,"),
            std::string::npos) << both;
  EXPECT_NE(both.find("t_d = t_g in the patterned steps,yes,1 of 1 steps,,0.05 T,agrees,"), std::string::npos)
      << both;
  const std::string off = gamma_c_verdict_file({"flat", "squares"}, {{0.0, 0.4}, {0.2, 0.4}});
  EXPECT_NE(off.find("t_d > t_g in the flat steps,yes,0 of 1 steps,,above twice its error,differs,"),
            std::string::npos) << off;
  EXPECT_NE(off.find("t_d = t_g in the patterned steps,yes,0 of 1 steps,,0.05 T,differs,"), std::string::npos)
      << off;
  EXPECT_NE(gamma_c_verdict_file({"flat", "squares"}).find("0 of 0 steps,,0.05 T,not yet decided"),
            std::string::npos);
}

TEST(Sweep, GammaCVerdictBoundsTheOnsetOfARampWithoutACrossing) {
  EXPECT_NE(gamma_c_verdict({"flat", "squares", "flat"}).find(",2.6,0.4,0.3,agrees,"), std::string::npos);
  EXPECT_NE(gamma_c_verdict({"flat", "flat", "flat"}).find(",above 3.0,,0.3,differs,"), std::string::npos);
  EXPECT_NE(gamma_c_verdict({"flat", "flat"}).find(",above 3.0,,0.3,differs,"), std::string::npos);  // up leg done
  EXPECT_NE(gamma_c_verdict({"flat"}).find(",not yet decided,"), std::string::npos);
}

// A ramp the sweep plans is judged before it has run: not run, not yet
// decided, so that the onset at every f* cannot be decided on the ramps run
// so far alone.
TEST(Sweep, GammaCJudgesARampNotYetRunAsNotYetDecided) {
  EXPECT_NE(gamma_c_verdict({}).find("onset going up at f* = 0.44 and N = 5.42,2.4674,not run,,0.3,not yet decided,"),
            std::string::npos) << gamma_c_verdict({});
}

// The simulated marginal trajectory: t_d - t_g = 2 (rest + rise) - 1 of the
// hand-made traces (to their sampling, 1/64 T), +0.1 T at Gamma = 2.2 and
// -0.3 T at 3.0, turns at 2.4, within 5 % of pi^2/4. Positive up to the top
// (3.0), it lies above it: differs, whatever the down leg's step does;
// positive at the first step alone, it has not turned yet.
TEST(Sweep, GammaCFindsTheMarginalTrajectoryWhereTdMinusTgTurnsGoingUp) {
  const auto row = [](const std::vector<std::pair<double, double>>& flights) {
    TempFolder dir;
    const std::vector<std::string> patterns = {"flat", "squares", "flat"};
    write(dir.str("verdict.csv"),
          gamma_c_verdict_file(std::vector<std::string>(patterns.begin(), patterns.begin() + flights.size()), flights));
    const CsvTable t = CsvTable::read(dir.str("verdict.csv"));
    const std::optional<std::size_t> r =
        t.find("statement", "t_d = t_g (the marginal trajectory) going up at f* = 0.44 and N = 5.42");
    EXPECT_TRUE(r.has_value());
    return r ? std::pair{t.cell(*r, "ours"), t.cell(*r, "verdict")} : std::pair{std::string(), std::string()};
  };
  const auto [turns, agrees] = row({{0.1, 0.45}, {0.0, 0.35}});
  EXPECT_NEAR(std::stod(turns), 2.4, 0.8 * 2.0 / 64.0 / 0.4);  // the sampling's shift of either step's t_d - t_g
  EXPECT_EQ(agrees, "agrees");
  const auto [above, differs] = row({{0.2, 0.4}, {0.1, 0.45}, {0.0, 0.35}});
  EXPECT_EQ(above.rfind("above 3.0", 0), 0u) << above;
  EXPECT_EQ(differs, "differs");
  const auto [positive, undecided] = row({{0.2, 0.4}});
  EXPECT_EQ(positive.rfind("no sign change yet", 0), 0u) << positive;
  EXPECT_EQ(undecided, "not yet decided");
}

// Hysteresis on the quick ramp (Gamma 2.2, 3, 2.2): squares that last down
// to 2.2, below their onset going up (2.6), agree; squares gone at 2.2 on
// the only ramp, run to its end, differ; a ramp whose down leg has not yet
// run decides nothing.
TEST(Sweep, GammaCHysteresisIsThePatternLastingBelowItsOnsetComingDown) {
  const auto row = [](const std::vector<std::string>& patterns) {
    const std::string v = gamma_c_verdict_file(patterns);
    const auto at = v.find("onset hysteretic");
    return at == std::string::npos ? v : v.substr(at, v.find('\n', at) - at);
  };
  EXPECT_EQ(row({"flat", "squares", "squares"}), "onset hysteretic,yes,yes at f* = 0.44,,,agrees,0.3");
  EXPECT_EQ(row({"flat", "squares", "flat"}), "onset hysteretic,yes,no on 1 ramp,,,differs,0.3");
  EXPECT_EQ(row({"flat", "squares"}), "onset hysteretic,yes,,,,not yet decided,0.2");
}

// The phase diagram draws the onset claim's ramps at its depth beside its own,
// on hand-written rows of both quick presets' ramps: its own at f* = 0.45
// (Gamma 2, 6, 2: flat, squares at f/4, flat) and the onset claim's at 0.44
// (2.2, 3, 2.2: flat, squares at f/2, flat). diagram.csv holds the six steps,
// each with the claim that ran it; an onset is judged only on the ramps that
// reach it (f/2 on both, f/4 on its own alone: the onset claim's stops at 3),
// and the onset claim's squares count in the f/2 crossover.
TEST(Sweep, PhaseDiagramDrawsTheOnsetClaimsRampsAndJudgesEachOnsetOnTheRampsThatReachIt) {
  TempFolder out;
  const auto ramp = [&](const std::string& claim, const std::string& name, const std::string& f_star,
                        const std::vector<std::string>& gammas, const std::vector<std::string>& states) {
    const std::filesystem::path points = out.path() / "quick" / claim / "points";
    std::filesystem::create_directories(points);
    for (std::size_t k = 0; k < gammas.size(); ++k) {
      const std::string point = name + "_step0" + std::to_string(k) + "_gamma" + gammas[k];
      std::ofstream(points / (point + ".row.csv"))
          << "point,gamma,f_star,depth,cycles,cap,settled,pattern,period,core_hours\n"
          << point << ',' << gammas[k] << ',' << f_star << ",5.42,60,4,yes," << states[k] << ",0.1\n";
    }
  };
  ramp("phase_diagram", "f_star0.45_seed1", "0.45", {"2", "6", "2"}, {"flat,f", "squares,f/4", "flat,f"});
  ramp("gamma_c", "f_star0.44_seed1", "0.44", {"2.2", "3", "2.2"}, {"flat,f", "squares,f/2", "flat,f"});
  for (const std::string claim : {"gamma_c", "phase_diagram"}) {
    const std::string run = "cd " + std::string(GRANULAR_SOURCE_DIR) + " && " + driver(claim) +
                            " verdict --preset quick --root " + out.str() + " > " + out.str("log") + " 2>&1";
    ASSERT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(out.str("log"));
  }
  const CsvTable diagram = CsvTable::read(out.str("quick/phase_diagram/diagram.csv"));
  ASSERT_EQ(diagram.rows(), 6u);
  int borrowed = 0;
  for (std::size_t r = 0; r < diagram.rows(); ++r) borrowed += diagram.cell(r, "claim") == "gamma_c";
  EXPECT_EQ(borrowed, 3);
  const std::string verdict = granular::testing::read_text(out.str("quick/phase_diagram/verdict.csv"));
  const auto line = [&](const std::string& start) {
    const auto at = verdict.find(start);
    return at == std::string::npos ? "(no row " + start + ")" : verdict.substr(at, verdict.find('\n', at) - at);
  };
  EXPECT_NE(line("f/2 waves going up at f* = 0.44 (gamma_c's ramp)").find(",2.6,0.4,0.5,agrees,"), std::string::npos)
      << verdict;
  EXPECT_EQ(verdict.find("f/4 waves going up at f* = 0.44"), std::string::npos) << verdict;
  EXPECT_NE(line("f/2 waves going up at f* = 0.45 (phase_diagram's ramp)").find(",above 6"), std::string::npos)
      << verdict;
  // Between Gamma = 2 and 6 the f/4 onset may lie anywhere within 0.5 of 5.81: the step decides nothing.
  EXPECT_NE(line("f/4 waves going up at f* = 0.45 (phase_diagram's ramp)").find(",4,2,0.5,not yet decided,"),
            std::string::npos) << verdict;
  EXPECT_NE(line("squares below f*_ss and stripes above (f/2 steps)").find(",0 of 1 steps,"), std::string::npos)
      << verdict;
}

// model/run/ramps.hpp on a hand-made ramp: its legs split at its highest
// Gamma, onsets are midpoints of the crossing steps, and an up leg run to its
// top with no crossing bounds its onset beyond its steps.
TEST(Ramps, OnsetsAreCrossingMidpointsOrBoundsOfAnUpLegRunToItsTop) {
  Ramp ramp;
  ramp.planned = {2.0, 2.5, 3.0, 2.5, 2.0};
  for (const auto& [gamma, pattern, period] : std::vector<std::tuple<double, std::string, std::string>>{
           {2.0, "flat", "f/2"}, {2.5, "squares", "f/2"}, {3.0, "squares", "f/2"}, {2.5, "squares", "f/2"},
           {2.0, "flat", "f/2"}})
    ramp.steps.push_back({gamma, pattern, period, true, ""});
  EXPECT_EQ(ramp.up().size(), 3u);
  EXPECT_EQ(ramp.down().size(), 3u);
  const StepTest f2 = [](const RampStep& s) { return patterned(s.pattern) && s.period == "f/2"; };
  const Onset up = onset_going_up(ramp, f2), down = onset_coming_down(ramp, f2);
  EXPECT_DOUBLE_EQ(up.at, 2.25);
  EXPECT_DOUBLE_EQ(up.half_width, 0.25);
  EXPECT_DOUBLE_EQ(down.at, 2.25);
  const StepTest f4 = [](const RampStep& s) { return patterned(s.pattern) && s.period == "f/4"; };
  EXPECT_DOUBLE_EQ(onset_going_up(ramp, f4).above, 3.0);  // none: above the top
  const StepTest any = [](const RampStep&) { return true; };
  EXPECT_DOUBLE_EQ(onset_going_up(ramp, any).below, 2.0);  // all: below the first
  ramp.planned = {2.0, 2.5, 3.0, 2.5, 2.0, 1.5, 1.0};  // its top run, the down leg not finished: bounded
  EXPECT_DOUBLE_EQ(onset_going_up(ramp, f4).above, 3.0);
  Ramp climbing;  // its first three steps run, its top (3.5) not yet: no bound
  climbing.planned = {2.0, 2.5, 3.0, 3.5, 3.0, 2.5};
  climbing.steps.assign(ramp.steps.begin(), ramp.steps.begin() + 3);
  EXPECT_TRUE(std::isnan(onset_going_up(climbing, f4).above));
  EXPECT_EQ(ramp_of("f_star0.3_box100_seed1_step04_gamma2.8"), "f_star0.3_box100_seed1");
}

namespace {

Ramp hand_made_ramp(const std::vector<double>& planned, const std::vector<std::string>& patterns) {
  Ramp ramp;
  ramp.planned = planned;
  for (std::size_t k = 0; k < patterns.size(); ++k) ramp.steps.push_back({planned[k], patterns[k], "f/2", true, ""});
  return ramp;
}

const StepTest kPatterned = [](const RampStep& s) { return patterned(s.pattern); };

}  // namespace

// An up leg that begins in the state bounds its onset below its first step,
// whatever follows: it is not a crossing further up, and it is known before
// the leg reaches its top.
TEST(Ramps, AnUpLegThatBeginsInTheStateBoundsItsOnsetBelowItsFirstStep) {
  const std::vector<double> planned = {2.0, 2.5, 3.0, 3.5, 3.0};
  for (const auto& patterns : std::vector<std::vector<std::string>>{{"squares", "squares", "flat", "flat"},
                                                                   {"squares", "flat", "squares"},
                                                                   {"stripes"}}) {
    const Onset up = onset_going_up(hand_made_ramp(planned, patterns), kPatterned);
    EXPECT_FALSE(up.found());
    EXPECT_DOUBLE_EQ(up.below, 2.0);
  }
  const Onset late = onset_going_up(hand_made_ramp(planned, {"flat", "squares", "flat", "squares"}), kPatterned);
  EXPECT_DOUBLE_EQ(late.at, 2.25);  // the first crossing
}

// Coming down, a state that lasts to the end of the ramp is bounded below its
// last step, and lasting below its onset going up is hysteresis; one lost at
// or above that onset is not; a down leg still under way that has not gone
// below the onset decides nothing.
TEST(Ramps, AStateLastingBelowItsOnsetComingDownIsHysteretic) {
  const std::vector<double> planned = {2.0, 2.5, 3.0, 2.5, 2.0};
  const Ramp lasting = hand_made_ramp(planned, {"flat", "squares", "squares", "squares", "squares"});
  EXPECT_DOUBLE_EQ(onset_coming_down(lasting, kPatterned).below, 2.0);
  EXPECT_EQ(hysteretic(lasting, kPatterned), true);
  const Ramp lost = hand_made_ramp(planned, {"flat", "squares", "squares", "squares", "flat"});
  EXPECT_DOUBLE_EQ(onset_coming_down(lost, kPatterned).at, 2.25);
  EXPECT_EQ(hysteretic(lost, kPatterned), false);
  const Ramp early = hand_made_ramp(planned, {"flat", "squares", "squares", "flat"});
  EXPECT_DOUBLE_EQ(onset_coming_down(early, kPatterned).at, 2.75);
  EXPECT_EQ(hysteretic(early, kPatterned), false);
  const Ramp under_way = hand_made_ramp(planned, {"flat", "squares", "squares", "squares"});
  EXPECT_TRUE(std::isnan(onset_coming_down(under_way, kPatterned).below));
  EXPECT_EQ(hysteretic(under_way, kPatterned), std::nullopt);
  const Ramp climbing = hand_made_ramp(planned, {"flat", "squares"});
  EXPECT_FALSE(onset_coming_down(climbing, kPatterned).found());
  EXPECT_EQ(hysteretic(climbing, kPatterned), std::nullopt);
  const Ramp never = hand_made_ramp(planned, {"flat", "flat", "flat", "flat", "flat"});
  EXPECT_EQ(hysteretic(never, kPatterned), std::nullopt);
  // Legs of other steps: up by 0.5 (absent at 2.0, present from 2.5), down by
  // 0.4 to 2.2 and 1.8. Present at 2.2 coming down says nothing (2.2 was not
  // run going up); present at 1.8 is hysteresis.
  const std::vector<double> uneven = {2.0, 2.5, 3.0, 2.6, 2.2, 1.8};
  EXPECT_EQ(hysteretic(hand_made_ramp(uneven, {"flat", "squares", "squares", "squares", "squares", "flat"}),
                       kPatterned),
            std::nullopt);
  EXPECT_EQ(hysteretic(hand_made_ramp(uneven, {"flat", "squares", "squares", "squares", "squares", "squares"}),
                       kPatterned),
            true);
  EXPECT_EQ(hysteretic(hand_made_ramp(uneven, {"flat", "squares", "squares", "squares", "flat", "flat"}),
                       kPatterned),
            false);  // its last step with them coming down, 2.6, at or above the 2.5 where they appeared
}

// A crossing agrees when its midpoint lies within the tolerance and differs
// only when its whole step lies beyond it; a ramp not run is not run.
TEST(Ramps, ACrossingDiffersOnlyWhenItsWholeStepLiesBeyondTheTolerance) {
  const Ramp run = hand_made_ramp({2.0, 2.5}, {"flat", "squares"});
  const auto judged = [&](double at, double half_width) {
    return judge_onset(run, Onset{.at = at, .half_width = half_width}, 2.4674, 0.3).verdict;
  };
  EXPECT_EQ(judged(2.7, 0.1), "agrees");
  EXPECT_EQ(judged(2.9, 0.1), "differs");          // 2.8 .. 3.0, beyond 2.77
  EXPECT_EQ(judged(3.0, 0.25), "not yet decided");  // 2.75 .. 3.25 straddles 2.77
  EXPECT_EQ(judged(3.25, 0.25), "differs");
  EXPECT_EQ(judged(2.1, 0.1), "not yet decided");   // 2.0 .. 2.2 straddles 2.17
  const OnsetVerdict none = judge_onset(hand_made_ramp({2.0, 2.5}, {}), Onset{}, 2.4674, 0.3);
  EXPECT_EQ(none.ours, "not run");
  EXPECT_EQ(none.verdict, "not yet decided");
}

TEST(BrokenLineFit, FindsAKnownBreakInExactData) {
  // log lambda* against log f*: slope -0.4 below f* = 0.5 and -1.1 above.
  std::vector<double> x, y, s;
  const double xb = std::log(0.5);
  for (double f = 0.15; f <= 1.0001; f += 0.05) {
    const double lx = std::log(f);
    x.push_back(lx);
    y.push_back(1.7 + (lx < xb ? -0.4 : -1.1) * (lx - xb));
    s.push_back(0.02);
  }
  const BrokenLineFit fit = fit_broken_line(x, y, s, 3, 4000);
  EXPECT_NEAR(std::exp(fit.break_x), 0.5, 0.002);
  EXPECT_NEAR(fit.slope_below, -0.4, 1e-3);
  EXPECT_NEAR(fit.slope_above, -1.1, 1e-3);
  EXPECT_NEAR(fit.intercept, 1.7, 1e-3);
  EXPECT_LT(fit.chi2, 1e-3);
  EXPECT_LE(fit.break_low, xb);
  EXPECT_GE(fit.break_high, xb);
}

TEST(BrokenLineFit, ItsIntervalHoldsTheTrueBreakInMostNoisyDrawsAndANoiseFreeLineHasNoBend) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.03);
  const double xb = std::log(0.45);
  int covered = 0;
  constexpr int draws = 200;
  for (int d = 0; d < draws; ++d) {
    std::vector<double> x, y, s;
    for (double f = 0.15; f <= 1.0001; f += 0.05) {
      const double lx = std::log(f);
      x.push_back(lx);
      y.push_back(1.5 + (lx < xb ? -0.3 : -1.2) * (lx - xb) + noise(rng));
      s.push_back(0.03);
    }
    const BrokenLineFit fit = fit_broken_line(x, y, s, 3, 1000);
    covered += fit.break_low <= xb && xb <= fit.break_high;
  }
  // A Delta chi2 = 1 interval covers about 68 %; allow the binomial spread of 200 draws.
  EXPECT_GT(covered, draws * 55 / 100);
  // One straight line: the two slopes agree within their errors.
  std::vector<double> x, y, s;
  for (double f = 0.15; f <= 1.0001; f += 0.05) {
    x.push_back(std::log(f));
    y.push_back(1.0 - 0.7 * std::log(f) + noise(rng));
    s.push_back(0.03);
  }
  const BrokenLineFit line = fit_broken_line(x, y, s, 3, 1000);
  EXPECT_LT(std::abs(line.slope_above - line.slope_below),
            3.0 * std::hypot(line.slope_above_error, line.slope_below_error));
}

TEST(BrokenLineFit, RefusesTooFewPointsUnsortedXAndZeroSigma) {
  const std::vector<double> x = {0, 1, 2, 3, 4}, y = {0, 1, 2, 3, 4}, s = {1, 1, 1, 1, 1};
  EXPECT_THROW((void)fit_broken_line(x, y, s, 3), std::invalid_argument);
  const std::vector<double> unsorted = {0, 2, 1, 3, 4};
  EXPECT_THROW((void)fit_broken_line(unsorted, y, s, 2), std::invalid_argument);
  const std::vector<double> zero = {1, 1, 0, 1, 1};
  EXPECT_THROW((void)fit_broken_line(x, y, zero, 2), std::invalid_argument);
}

namespace {

std::string ramp_sweep(const std::string& base) {
  return "[sweep]\nclaim = \"ramp\"\nbase = \"" + base + "\"\n" + R"(
[[ramps]]
"drive.f_star" = 0.44
ramp = "drive.gamma"
values = [2.0, 3.0, 2.0]
[preset.paper]
settle_window = 1
settle_min_cycles = 2
)";
}

}  // namespace

TEST(Sweep, ARampsStepsBeginEachFromTheFinalStateOfTheStepBefore) {
  TempFolder dir;
  write(dir.str("base.toml"), kBase);
  write(dir.str("ramp.toml"), ramp_sweep(dir.str("base.toml")));
  const Sweep s = load_sweep(dir.str("ramp.toml"), "paper", dir.str("out"));
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[0].name, "f_star0.44_seed1_step00_gamma2");
  EXPECT_EQ(s.points[2].name, "f_star0.44_seed1_step02_gamma2");
  EXPECT_EQ(s.points[0].continues_from, "");
  EXPECT_EQ(s.points[2].continues_from, s.points[1].name);
  EXPECT_EQ(s.points[0].group, -1);  // a ramp's step belongs to no [[points]] group
  EXPECT_DOUBLE_EQ(s.points[1].scene.gamma, 3.0);
  EXPECT_EQ(s.varied_keys, std::vector<std::string>{});  // gamma and f* have columns of their own

  // A step cannot begin before the one it continues is recorded.
  EXPECT_THROW((void)run_sweep_point(s, 1, true, "test"), std::runtime_error);
  ASSERT_EQ(run_sweep_point(s, 0, true, "test"), 0);
  ASSERT_TRUE(point_recorded(s, s.points[0]));
  const std::string first_cp = checkpoint_path(point_paths(s, s.points[0]).folder);
  const H5File first = H5File::open_read(first_cp);
  const double t_end = first.read_attribute<double>("/", "time");
  EXPECT_NEAR(t_end / s.points[0].scene.period(), 4.0, 1e-12);

  // The continuation's spheres are the first step's at its final time, at t = 0 of the next.
  TempFolder other;
  write_continuation(first_cp, s.points[1].scene, other.str("checkpoint.h5"));
  const Restored before = load_checkpoint(first_cp, s.points[0].scene);
  const Restored after = load_checkpoint(other.str("checkpoint.h5"), s.points[1].scene);
  const std::vector<Vec3> r = before.simulation.positions_at(t_end), v = before.simulation.velocities_at(t_end);
  ASSERT_EQ(after.simulation.particles().size(), r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Particle& p = after.simulation.particles()[i];
    EXPECT_EQ(p.position, r[i]);
    EXPECT_EQ(p.velocity, v[i]);
    EXPECT_EQ(p.spin, before.simulation.particles()[i].spin);
    EXPECT_EQ(p.id, before.simulation.particles()[i].id);
    EXPECT_EQ(p.time, 0.0);
  }
  EXPECT_EQ(after.simulation.time(), 0.0);
  EXPECT_TRUE(after.record.cycles.empty());

  // The ramp runs on, and its steps record the drive they ran at.
  ASSERT_EQ(run_sweep_point(s, 1, true, "test"), 0);
  ASSERT_EQ(run_sweep_point(s, 2, true, "test"), 0);
  // Its provenance names the state it began from (later checkpoints replace the first).
  EXPECT_NE(granular::testing::read_text(point_paths(s, s.points[2]).provenance)
                .find("continued from the final state of " + s.points[1].name),
            std::string::npos);
  write_sweep_summary(s);
  const CsvTable t = CsvTable::read(s.out_dir + "/summary.csv");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.number(1, "gamma"), 3.0);
}

TEST(Sweep, AContinuationRefusesAnotherLayerAndATimeOffTheDrivePeriod) {
  TempFolder dir;
  write(dir.str("base.toml"), kBase);
  write(dir.str("ramp.toml"), ramp_sweep(dir.str("base.toml")));
  const Sweep s = load_sweep(dir.str("ramp.toml"), "paper", dir.str("out"));
  ASSERT_EQ(run_sweep_point(s, 0, true, "test"), 0);
  const std::string cp = checkpoint_path(point_paths(s, s.points[0]).folder);
  Scene bigger = s.points[1].scene;
  bigger.box = 9.0;
  EXPECT_THROW(write_continuation(cp, bigger, dir.str("x/checkpoint.h5")), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir.str("x/checkpoint.h5")));
}

// gamma_c2 on hand-made traces: a layer bottom in ballistic flights of 2T
// centred on the plate's phase 3/4 + offset (the collisions fall on samples, so
// the rule of model/observe/layer_flight.hpp finds each apogee exactly), at two
// Gammas whose offsets are -3/64 and +3/64 cycles: the marginal Gamma lies
// midway and its height is the mean of the two heights; two offsets of one sign
// decide nothing, and neither do two offsets of opposite sign in two boxes
// (each box is judged apart). Flights of T instead land every cycle: such a
// run just below the f/4 flights ends their branch.
void write_flight_trace(const std::string& path, double gamma, double offset, int periods = 2) {
  constexpr int S = 64;
  const double T = 4.0, A = gamma * T * T / (4.0 * M_PI * M_PI), w = 2.0 * M_PI / T;
  const double apogee_phase = 0.75 + offset, half = 0.5 * periods * T;  // half a flight
  const double apogee_bottom = A * std::sin(2.0 * M_PI * apogee_phase) + 0.5 * half * half;  // falls g half^2/2
  std::ostringstream o;
  o.precision(12);
  o << "# drive period T = " << T << " sqrt(D/g), amplitude A = " << A << " D; hand-made\n"
    << "sample,time,phase_over_T,plate_height,plate_velocity,layer_bottom,layer_mean,plate_contacts\n";
  for (int i = 0; i <= 8 * S; ++i) {
    const double t = i * T / S;
    // The flight about the apogee at (periods k + periods / 2 + apogee_phase) T nearest to t.
    const double k = std::round((t / T - 0.5 * periods - apogee_phase) / periods);
    const double ta = (periods * k + 0.5 * periods + apogee_phase) * T;
    const double bottom = apogee_bottom - 0.5 * (t - ta) * (t - ta);
    o << i << ',' << t << ',' << static_cast<double>(i % S) / S << ',' << A * std::sin(w * t) << ','
      << A * w * std::cos(w * t) << ',' << bottom << ',' << bottom + 3.0 << ",0\n";
  }
  write(path, o.str());
}

struct HandMadeRun {
  std::string name, pattern;
  double box = 100.0, gamma = 0.0, offset = 0.0;
  int periods = 2;  // drive periods per flight
};

std::string gamma_c2_verdict(const std::vector<HandMadeRun>& runs) {
  TempFolder root;
  std::filesystem::create_directories(root.path() / "fig1");
  std::string summary = "panel,box,pattern,wall_s\n";
  for (const HandMadeRun& r : runs) {
    summary += r.name + ',' + std::to_string(r.box) + ',' + r.pattern + ",3600\n";
    write_flight_trace(root.str("fig1/panel_" + r.name + ".trace.csv"), r.gamma, r.offset, r.periods);
  }
  write(root.str("fig1/summary.csv"), summary);
  const std::string run = driver("gamma_c2") + " --root " + root.str() + " > " + root.str("log") + " 2>&1";
  EXPECT_EQ(std::system(run.c_str()), 0) << granular::testing::read_text(root.str("log"));
  return granular::testing::read_text(root.str("gamma_c2/verdict.csv"));
}

std::string gamma_c2_verdict(double offset_low, double offset_high, double box_high = 100.0) {
  return gamma_c2_verdict({{.name = "low", .pattern = "flat", .gamma = 5.5, .offset = offset_low},
                           {.name = "high", .pattern = "stripes", .box = box_high, .gamma = 6.1, .offset = offset_high}});
}

CsvTable verdict_table(const std::string& text) {
  TempFolder dir;
  write(dir.str("verdict.csv"), text);
  return CsvTable::read(dir.str("verdict.csv"));
}

TEST(GammaC2, FindsTheMarginalTrajectoryBetweenTwoGammas) {
  const double shift = 3.0 / 64.0;
  const std::string verdict = gamma_c2_verdict(-shift, shift);
  const CsvTable t = verdict_table(verdict);
  ASSERT_GE(t.rows(), 3u) << verdict;
  EXPECT_NEAR(std::stod(t.cell(0, "ours")), 5.8, 1e-3) << verdict;  // midway, to the table's 3 decimals
  EXPECT_EQ(t.cell(0, "uncertainty"), "0.000");                     // identical flights
  const auto height = [](double gamma, double offset) {
    const double T = 4.0, A = gamma * T * T / (4.0 * M_PI * M_PI);
    return std::sin(2.0 * M_PI * (0.75 + offset)) + 0.5 * T * T / A + 1.0;
  };
  const double h = 0.5 * (height(5.5, -shift) + height(6.1, shift));
  EXPECT_NEAR(std::stod(t.cell(1, "ours")), h, 1e-3) << verdict;
  EXPECT_NEAR(std::stod(t.cell(2, "ours")), 4.0 * M_PI * M_PI / (2.0 * h), 1e-3) << verdict;
  // The patterned run is judged on t_d = t_g.
  EXPECT_NE(verdict.find("t_d = t_g in the f/4 patterns: panel high; Gamma = 6.10; L = 100 D; stripes"),
            std::string::npos)
      << verdict;
}

TEST(GammaC2, OffsetsOfOppositeSignInTwoBoxesDecideNothing) {
  const std::string verdict = gamma_c2_verdict(-3.0 / 64.0, 3.0 / 64.0, 40.0);
  const CsvTable t = verdict_table(verdict);
  ASSERT_GE(t.rows(), 6u) << verdict;  // three statements per box, the larger box first
  EXPECT_NE(t.cell(0, "statement").find("in L = 100 D"), std::string::npos) << verdict;
  EXPECT_NE(t.cell(3, "statement").find("in L = 40 D"), std::string::npos) << verdict;
  EXPECT_NE(t.cell(0, "ours").find("no sign change"), std::string::npos) << verdict;
  EXPECT_NE(t.cell(3, "ours").find("no sign change"), std::string::npos) << verdict;
  for (std::size_t r = 0; r < 6; ++r) EXPECT_EQ(t.cell(r, "verdict"), "not yet decided") << verdict;
}

TEST(GammaC2, AnF4FlightEndingBeforeItsApogeeReachesThePlatesLowestPointDiffers) {
  // Offsets -3/64 at 5.5 and -5/64 at 6.1: the line through them is still
  // negative at 5.3, where a run of the same box lands every cycle.
  const std::vector<HandMadeRun> runs = {
      {.name = "below", .pattern = "flat", .gamma = 5.3, .offset = -3.0 / 64.0, .periods = 1},
      {.name = "low", .pattern = "flat", .gamma = 5.5, .offset = -3.0 / 64.0},
      {.name = "high", .pattern = "stripes", .gamma = 6.1, .offset = -5.0 / 64.0}};
  const std::string verdict = gamma_c2_verdict(runs);
  const CsvTable t = verdict_table(verdict);
  ASSERT_GE(t.rows(), 3u) << verdict;
  EXPECT_NE(t.cell(0, "ours").find("none: the f/4 flight ends between Gamma = 5.30 and 5.50 with the apogee 0.047 "
                                   "cycles before the plate's lowest point"),
            std::string::npos)
      << verdict;
  EXPECT_EQ(t.cell(0, "verdict"), "differs") << verdict;
  // The height at the branch's lowest Gamma, judged.
  const double T = 4.0, A = 5.5 * T * T / (4.0 * M_PI * M_PI);
  const double h = std::sin(2.0 * M_PI * (0.75 - 3.0 / 64.0)) + 0.5 * T * T / A + 1.0;
  EXPECT_NE(t.cell(1, "ours").find("at the f/4 flight's lowest Gamma 5.50: "), std::string::npos) << verdict;
  EXPECT_NEAR(std::stod(t.cell(1, "ours").substr(t.cell(1, "ours").rfind(' '))), h, 1e-3) << verdict;
  EXPECT_EQ(t.cell(1, "verdict"), std::abs(h - 3.4) <= 0.05 * 3.4 ? "agrees" : "differs") << verdict;
  // The every-cycle run is no f/4 state: neither traced nor judged.
  EXPECT_EQ(verdict.find("panel below"), std::string::npos) << verdict;
}

TEST(GammaC2, ARunLandingEveryCycleFarBelowOrInAnotherBoxDecidesNothing) {
  // f/4 flights from 5.6 (part of the band about 5.81 unrun); the line through
  // their offsets changes sign by 4.0, so a run landing every cycle there
  // leaves room for the marginal trajectory between; and one in another box
  // says nothing of this box's branch.
  for (const auto& [gamma, box] : {std::pair{4.0, 100.0}, std::pair{5.3, 40.0}}) {
    const std::vector<HandMadeRun> runs = {
        {.name = "below", .pattern = "flat", .box = box, .gamma = gamma, .offset = 0.0, .periods = 1},
        {.name = "low", .pattern = "flat", .gamma = 5.6, .offset = -3.0 / 64.0},
        {.name = "high", .pattern = "stripes", .gamma = 6.1, .offset = -5.0 / 64.0}};
    const std::string verdict = gamma_c2_verdict(runs);
    const CsvTable t = verdict_table(verdict);
    ASSERT_GE(t.rows(), 3u) << verdict;
    EXPECT_NE(t.cell(0, "ours").find("no sign change"), std::string::npos) << verdict;
    for (std::size_t r = 0; r < 3; ++r) EXPECT_EQ(t.cell(r, "verdict"), "not yet decided") << verdict;
  }
}

// An offset of one sign over Gammas that leave part of the band about 5.81
// (5.52 .. 6.10) unrun decides nothing: the sign may change there.
TEST(GammaC2, AnOffsetOfOneSignDecidesNothingWhereTheRunsLeaveSomeOfTheBand) {
  const std::string verdict =
      gamma_c2_verdict({{.name = "low", .pattern = "flat", .gamma = 5.6, .offset = -3.0 / 64.0},
                        {.name = "high", .pattern = "stripes", .gamma = 6.1, .offset = -1.0 / 64.0}});
  const CsvTable t = verdict_table(verdict);
  ASSERT_GE(t.rows(), 3u) << verdict;
  EXPECT_NE(t.cell(0, "ours").find("no sign change"), std::string::npos) << verdict;
  EXPECT_NE(t.cell(0, "ours").find("nearest at Gamma = 6.10"), std::string::npos) << verdict;
  for (std::size_t r = 0; r < 3; ++r) EXPECT_EQ(t.cell(r, "verdict"), "not yet decided") << verdict;
}

// Over Gammas that span the band (5.5 and 6.1), an offset of one sign says the
// apogee meets the plate's lowest point nowhere in it: the marginal Gamma
// differs, and the height is judged at the nearest approach.
TEST(GammaC2, AnOffsetOfOneSignAcrossTheWholeBandDiffers) {
  const std::string verdict = gamma_c2_verdict(-3.0 / 64.0, -1.0 / 64.0);
  const CsvTable t = verdict_table(verdict);
  ASSERT_GE(t.rows(), 3u) << verdict;
  EXPECT_NE(t.cell(0, "ours").find("(the whole band); nearest at Gamma = 6.10"), std::string::npos) << verdict;
  EXPECT_EQ(t.cell(0, "verdict"), "differs") << verdict;
  EXPECT_NE(t.cell(1, "verdict"), "not yet decided") << verdict;
  EXPECT_NE(t.cell(2, "verdict"), "not yet decided") << verdict;
}
