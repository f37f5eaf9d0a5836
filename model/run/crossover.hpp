#pragma once
// The crossover from squares to stripes in f* at one Gamma (Bizon et al. 1998,
// "Transitions": f*_ss at Gamma = 3, f*_ss2 at Gamma = 6), bracketed by the
// recorded points there: the highest f* with squares and the lowest with
// stripes. Points of other classes (flat, disordered, hexagons), and those
// whose waves do not have the wanted period, bracket nothing and are listed.
#include <limits>
#include <string>
#include <vector>

namespace granular {

struct ClassedPoint {
  double depth = 0.0;  // N = H/D, rounded to 0.01
  double f_star = 0.0, core_hours = 0.0;
  std::string pattern, period, source, commit;
};

// The rows of a summary at `gamma` that are recorded (settled, or at their
// cap) with at least min_cycles cycles, appended to `points`: a sweep's
// summary (with a depth column) or Figure 1's (its depth from P and L), each
// row named by its `name_column`. Nothing if the file does not exist.
void read_classed_points(const std::string& path, const std::string& name_column, double gamma, double min_cycles,
                         std::vector<ClassedPoint>& points);

// The points used, as a CSV with the given first comment line.
[[nodiscard]] std::string classed_points_csv(const std::vector<ClassedPoint>& points, const std::string& comment);

struct CrossoverBracket {
  double highest_squares = -std::numeric_limits<double>::infinity();
  double lowest_stripes = std::numeric_limits<double>::infinity();
  int squares = 0, stripes = 0;
  [[nodiscard]] bool found() const { return squares > 0 && stripes > 0; }
  [[nodiscard]] bool ordered() const { return highest_squares < lowest_stripes; }
};

// The bracket at one depth from the points of the wanted wave period ("f/2",
// "f/4"; empty: any).
[[nodiscard]] CrossoverBracket bracket_crossover(const std::vector<ClassedPoint>& points, double depth,
                                                 const std::string& period = "");

// The widest stretch of [low, high] in f* that holds no point at `depth`, of
// any class or period (the ends of the band count as edges of a stretch).
[[nodiscard]] double widest_gap(const std::vector<ClassedPoint>& points, double depth, double low, double high);

struct CrossoverVerdict {
  std::string ours, uncertainty, tolerance, verdict;
};

// Squares above stripes: "differs"; a bracket wider than max_bracket:
// "not yet decided"; otherwise "agrees" when `paper` lies inside the bracket,
// "differs" when outside. A class missing is "not yet decided" while the
// band of f* the statement spans has a stretch wider than max_bracket with no
// point (band_gap, from widest_gap): a crossover could lie there. Once the
// band is covered, a missing class means the crossover the paper states is
// not there (all squares, all stripes, or neither): "differs".
[[nodiscard]] CrossoverVerdict judge_crossover(const CrossoverBracket& bracket, double paper, double max_bracket,
                                               double band_gap = std::numeric_limits<double>::infinity());

}  // namespace granular
