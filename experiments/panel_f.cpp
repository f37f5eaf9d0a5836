// panel_f: Figure 1 panel (f), squares at f/4 at Gamma = 5.79, f* = 0.47,
// reached as the experiment reaches it (configs/sweeps/panel_f.toml): Gamma
// stepped down from 6.2, above the f/4 onset Gamma_c2 = 5.81, and up from 5.4,
// each step from the final state of the last. The statement: the ramp from
// above ends in squares with waves of period f/4 at Gamma = 5.79 (the paper's
// Figure 1(f)); the ramp from below is reported beside it (the paper's Figure 3
// puts 5.79 in the hysteretic band, where a layer coming from below may stay flat).
//
//   panel_f run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/panel_f/summary.csv (one row per step) and verdict.csv.
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  std::map<std::string, std::size_t> last;  // each ramp's last recorded step
  double core_hours = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string name = t.cell(r, "point");
    last[name.substr(0, name.find("_step"))] = r;
    core_hours += t.number(r, "core_hours");
    std::printf("%-40s Gamma %.2f: %s, waves %s, lambda* %s, %s cycles (%s)\n", name.c_str(), t.number(r, "gamma"),
                t.cell(r, "pattern").c_str(), t.cell(r, "period").c_str(), t.cell(r, "lambda_star").c_str(),
                t.cell(r, "cycles").c_str(), t.cell(r, "settle_reason").c_str());
  }
  std::ostringstream v;
  v << "# panel (f) by hysteresis (experiments/panel_f.cpp); cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  for (const std::string ramp : {"from_above_seed1", "from_below_seed1"}) {
    const auto it = last.find(ramp);
    const bool reached = it != last.end() && std::abs(t.number(it->second, "gamma") - 5.79) < 1e-9;
    std::string ours = "not yet run", verdict = "not yet decided";
    if (reached) {
      const std::size_t r = it->second;
      ours = t.cell(r, "pattern") + " at " + t.cell(r, "period") + (t.cell(r, "settled") == "yes" ? "" : " (not settled)");
      const bool squares_f4 = t.cell(r, "pattern") == "squares" && t.cell(r, "period") == "f/4";
      verdict = ramp == "from_above_seed1" ? (squares_f4 ? "agrees" : "differs") : "reported";
    }
    v << "Gamma = 5.79 reached " << (ramp == "from_above_seed1" ? "from above" : "from below")
      << ",squares at f/4," << ours << ",,class and period," << verdict << ',' << core_hours << '\n';
    std::printf("%s: %s (%s)\n", ramp.c_str(), ours.c_str(), verdict.c_str());
  }
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"panel_f", "panel_f: Figure 1 (f) reached by ramps from above and below",
                                 "configs/sweeps/panel_f.toml", verdict});
}
