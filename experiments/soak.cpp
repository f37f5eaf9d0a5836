// soak: the engine's hardest scenes for many cycles (configs/sweeps/soak.toml):
// panels (e) and (f) of Figure 1 at their depth in L = 40 D, two seeds each,
// 500 cycles each. The statement (docs/testing.md, the hard cases): every
// point reaches its cap (no abort, no stall: a point that stops with an error
// has no row and is listed as not run), and the deepest overlap at any contact
// of any point stays within kOverlapBound. Beside it, per point: the rebound
// floor's kicks and the energy it added, the contacts made elastic, and the
// wall time, so that the cost of the hard cases is on record.
//
//   soak run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/soak/summary.csv (one row per point) and verdict.csv.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kOverlapBound = 1e-9;  // D, the hard-case tests' bound (tests/support.hpp)

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  std::int64_t cycles = 0, capped = 0;
  double deepest = 0.0, core_hours = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    cycles += static_cast<std::int64_t>(t.number(r, "cycles"));
    capped += t.number(r, "cycles") >= t.number(r, "cap");
    deepest = std::max(deepest, t.number(r, "deepest_overlap"));
    core_hours += t.number(r, "core_hours");
    std::printf("%-34s %5s of %s cycles, deepest overlap %s D, floor kicks %s adding %s m g D, TC elastic %s, "
                "%s s per cycle\n",
                t.cell(r, "point").c_str(), t.cell(r, "cycles").c_str(), t.cell(r, "cap").c_str(),
                t.cell(r, "deepest_overlap").c_str(), t.cell(r, "floor_kicks").c_str(),
                t.has("floor_energy") ? t.cell(r, "floor_energy").c_str() : "", t.cell(r, "tc_elastic").c_str(),
                t.cell(r, "wall_s_per_cycle").c_str());
  }
  const auto points = static_cast<std::int64_t>(sweep.points.size());
  const bool all_ran = capped == points;
  const std::string reached = all_ran ? (deepest <= kOverlapBound ? "agrees" : "differs")
                                      : (deepest > kOverlapBound ? "differs" : "not yet decided");
  std::ostringstream v;
  v << "# the soak of panels (e) and (f) in L = 40 D (experiments/soak.cpp); overlaps in D; cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n"
    << "every point runs to its cap without abort or stall," << points << " points," << capped << " of " << points
    << " at their cap (" << cycles << " cycles in all),,," << (all_ran ? "agrees" : "not yet decided") << ',' << core_hours
    << '\n'
    << "deepest overlap at any contact within 1e-9 D,1e-9," << number_or_empty(deepest) << ",," << kOverlapBound << ','
    << reached << ',' << core_hours << '\n';
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  std::printf("%lld of %lld points at their cap, %lld cycles in all; deepest overlap %.3e D (bound %.0e): %s\n",
              static_cast<long long>(capped), static_cast<long long>(points), static_cast<long long>(cycles), deepest,
              kOverlapBound, reached.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"soak", "soak: panels (e) and (f) in L = 40 D for 2000 cycles in all",
                                 "configs/sweeps/soak.toml", verdict});
}
