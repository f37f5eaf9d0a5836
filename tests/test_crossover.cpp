// The square-stripe crossover of the fss and fss2 claims (model/run/crossover.hpp):
// which recorded rows count, the bracket, and its verdict, on hand-written
// summaries whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "model/run/crossover.hpp"
#include "support.hpp"

namespace granular {
namespace {

using testing::TempFolder;

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A sweep's summary: depth column, cap column.
const char* kSweepSummary =
    "# a sweep's rows\n"
    "point,gamma,f_star,depth,particles,box,cycles,cap,settled,pattern,period,core_hours,commit\n"
    "low,6,0.55,5.42,60000,100,140,300,yes,squares,f/4,1.5,abc\n"
    "at_cap,6,0.65,5.42,60000,100,300,300,no,squares,f/4,2.5,abc\n"
    "running,6,0.75,5.42,60000,100,150,300,no,stripes,f/4,1.0,abc\n"
    "short,6,0.8,5.42,60000,100,60,60,yes,stripes,f/4,0.1,abc\n"
    "half,6,0.9,5.42,60000,100,120,300,yes,stripes,f/2,1.0,abc\n"
    "other_gamma,3,0.85,5.42,60000,100,200,300,yes,stripes,f/4,1.0,abc\n";

// Figure 1's summary: no depth and no cap column; the depth from P in L.
const char* kPanels =
    "panel,gamma,f_star,particles,box,cycles,settled,pattern,period,wall_s\n"
    "g,6,0.84,60000,100,410,yes,stripes,f/4,7200\n"
    "h,7,0.75,60000,100,420,yes,hexagons,f/4,3600\n";

TEST(Crossover, CountsRowsRecordedWithEnoughCyclesAtTheirGamma) {
  TempFolder dir;
  write_file(dir.str("sweep.csv"), kSweepSummary);
  write_file(dir.str("fig1.csv"), kPanels);
  std::vector<ClassedPoint> points;
  read_classed_points(dir.str("sweep.csv"), "point", 6.0, 100, points);
  read_classed_points(dir.str("fig1.csv"), "panel", 6.0, 100, points);
  read_classed_points(dir.str("missing.csv"), "point", 6.0, 100, points);  // nothing, no error
  ASSERT_EQ(points.size(), 4u);  // low, at_cap, half, g: not running (neither settled nor at its cap), short, others
  EXPECT_EQ(points[0].source, dir.str("sweep.csv") + ": low");
  EXPECT_DOUBLE_EQ(points[1].core_hours, 2.5);
  EXPECT_EQ(points[2].period, "f/2");
  EXPECT_EQ(points[3].source, dir.str("fig1.csv") + ": g");
  EXPECT_DOUBLE_EQ(points[3].depth, 5.42);  // from P = 60000 in L = 100 D, rounded to 0.01
  EXPECT_DOUBLE_EQ(points[3].core_hours, 2.0);  // wall_s / 3600 where there is no core_hours
  const std::string csv = classed_points_csv(points, "the points");
  EXPECT_EQ(csv.rfind("# the points\ndepth,f_star,pattern,period,core_hours,source,commit\n", 0), 0u) << csv;
  EXPECT_NE(csv.find("5.42,0.84,stripes,f/4,2,\"" + dir.str("fig1.csv") + ": g\",\n"), std::string::npos) << csv;
}

TEST(Crossover, BracketsWithThePointsOfTheWantedPeriodAndDepth) {
  const auto at = [](double depth, double f_star, const char* pattern, const char* period) {
    ClassedPoint p;
    p.depth = depth, p.f_star = f_star, p.pattern = pattern, p.period = period;
    return p;
  };
  const std::vector<ClassedPoint> points = {at(5.42, 0.55, "squares", "f/4"),    at(5.42, 0.65, "squares", "f/4"),
                                            at(5.42, 0.6, "squares", "f/2"),     at(5.42, 0.75, "stripes", "f/4"),
                                            at(5.42, 0.85, "stripes", "f/4"),    at(5.42, 0.7, "disordered", "f/4"),
                                            at(2.71, 0.9, "squares", "f/4")};
  const CrossoverBracket b = bracket_crossover(points, 5.42, "f/4");
  EXPECT_EQ(b.squares, 2);
  EXPECT_EQ(b.stripes, 2);
  EXPECT_DOUBLE_EQ(b.highest_squares, 0.65);
  EXPECT_DOUBLE_EQ(b.lowest_stripes, 0.75);
  // Any period: the f/2 squares count too, the other depth's never.
  EXPECT_EQ(bracket_crossover(points, 5.42).squares, 3);
  EXPECT_FALSE(bracket_crossover(points, 2.71, "f/4").found());
}

TEST(Crossover, AgreesOnlyWhenThePaperLiesInANarrowOrderedBracket) {
  const double paper = 1.0 / std::sqrt(2.0);
  CrossoverBracket b;
  b.squares = 1, b.stripes = 1, b.highest_squares = 0.65, b.lowest_stripes = 0.75;
  CrossoverVerdict v = judge_crossover(b, paper, 0.2);
  EXPECT_EQ(v.verdict, "agrees");
  EXPECT_EQ(v.ours, "0.700");
  EXPECT_EQ(v.uncertainty, "0.050");
  EXPECT_EQ(v.tolerance, "0.650 .. 0.750");

  b.highest_squares = 0.55, b.lowest_stripes = 0.65;  // the paper's value above the bracket
  EXPECT_EQ(judge_crossover(b, paper, 0.2).verdict, "differs");

  b.highest_squares = 0.45, b.lowest_stripes = 0.85;  // too wide to decide, though it holds the paper's value
  v = judge_crossover(b, paper, 0.2);
  EXPECT_EQ(v.verdict, "not yet decided");
  EXPECT_EQ(v.ours, "between 0.450 and 0.850");

  b.highest_squares = 0.85, b.lowest_stripes = 0.75;  // squares above stripes: no crossover at all
  v = judge_crossover(b, paper, 0.2);
  EXPECT_EQ(v.verdict, "differs");
  EXPECT_EQ(v.ours, "squares up to f* = 0.850; stripes from 0.750");

  b.stripes = 0;  // one class alone
  v = judge_crossover(b, paper, 0.2);
  EXPECT_EQ(v.verdict, "not yet decided");
  EXPECT_EQ(v.ours, "1 point of squares and 0 of stripes");
}

TEST(Crossover, TheWidestGapOfABandCountsEveryPointOfTheDepthAndTheBandsEnds) {
  std::vector<ClassedPoint> points;
  for (const double f : {0.3, 0.35, 0.45}) points.push_back({2.71, f, 1.0, "flat", "unknown", "", ""});
  points.push_back({2.71, 0.7, 1.0, "stripes", "f/2", "", ""});  // outside the band
  points.push_back({5.42, 0.4, 1.0, "squares", "f/2", "", ""});  // another depth
  EXPECT_DOUBLE_EQ(widest_gap(points, 2.71, 0.25, 0.5), 0.1);    // 0.35 to 0.45
  EXPECT_DOUBLE_EQ(widest_gap(points, 2.71, 0.2, 0.5), 0.1);     // 0.35 to 0.45 (0.2 to 0.3 is as wide)
  EXPECT_NEAR(widest_gap(points, 2.71, 0.3, 0.32), 0.02, 1e-15);  // a point on the band's end
  EXPECT_DOUBLE_EQ(widest_gap(points, 5.42, 0.25, 0.5), 0.15);   // 0.25 to 0.4, not the other depth's
  EXPECT_DOUBLE_EQ(widest_gap(points, 1.0, 0.25, 0.5), 0.25);    // no point: the whole band
}

TEST(Crossover, AMissingClassDiffersOnlyOnceTheBandIsCovered) {
  const double paper = 1.0 / std::sqrt(8.0);
  CrossoverBracket neither;  // no squares and no stripes, as a layer flat across the band
  CrossoverVerdict v = judge_crossover(neither, paper, 0.1, 0.15);
  EXPECT_EQ(v.verdict, "not yet decided");  // a crossover could lie in the gap
  v = judge_crossover(neither, paper, 0.1, 0.05);
  EXPECT_EQ(v.verdict, "differs");
  EXPECT_EQ(v.ours, "0 points of squares and 0 of stripes");
  EXPECT_EQ(v.tolerance, "the band covered: no gap over 0.10");
  EXPECT_TRUE(v.uncertainty.empty());

  CrossoverBracket squares_only;  // squares across the band: the crossover lies above it
  squares_only.squares = 4, squares_only.highest_squares = 0.5;
  EXPECT_EQ(judge_crossover(squares_only, paper, 0.1, 0.1).verdict, "differs");  // a gap equal to the bound
  EXPECT_EQ(judge_crossover(squares_only, paper, 0.1).verdict, "not yet decided");  // no band given

  // Points spaced exactly at the bound cover the band, though their computed
  // gap (0.45 - 0.35) rounds above 0.1.
  std::vector<ClassedPoint> flat;
  for (const double f : {0.25, 0.35, 0.45}) flat.push_back({2.71, f, 1.0, "flat", "unknown", "", ""});
  EXPECT_EQ(judge_crossover(bracket_crossover(flat, 2.71, "f/2"), paper, 0.1, widest_gap(flat, 2.71, 0.25, 0.5))
                .verdict,
            "differs");
  CrossoverBracket at_bound;  // a bracket exactly as wide as the bound decides
  at_bound.squares = at_bound.stripes = 1, at_bound.highest_squares = 0.3, at_bound.lowest_stripes = 0.4;
  EXPECT_EQ(judge_crossover(at_bound, paper, 0.1).verdict, "agrees");

  CrossoverBracket both;  // a found bracket is judged as before, whatever the band
  both.squares = both.stripes = 1, both.highest_squares = 0.32, both.lowest_stripes = 0.4;
  EXPECT_EQ(judge_crossover(both, paper, 0.1, 0.05).verdict, "agrees");
  EXPECT_EQ(judge_crossover(both, paper, 0.1, 1.0).verdict, "agrees");
}

}  // namespace
}  // namespace granular
