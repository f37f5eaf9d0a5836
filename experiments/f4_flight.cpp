// f4_flight: the layer bottom's f/4 flight below Figure 1 panel (e)'s Gamma
// (configs/sweeps/f4_flight.toml): Gamma stepped down from 5.0 by 0.1 at
// f* = 0.44, N = 5.42 in L = 40 D, each step from the final state of the one
// before. Its steps' layer traces feed the marginal trajectory of
// experiments/gamma_c2.cpp (the apogee at the plate's lowest point), which
// the Figure 1 runs alone do not bracket; this driver judges only what the
// smaller box might change. The statements, fixed before the runs:
//   box    at Gamma = 5.0 the bottom's apogee against the plate as panel (e)'s
//          in L = 100 D (ROOT/fig1/panel_e.trace.csv): the mean offset within
//          kOffsetTolerance cycles and the mean height within kHeightTolerance
//          A. The offset falls by about 0.1 cycles per unit of Gamma over the
//          traced range (data/gamma_c2/summary.csv), so 0.02 cycles moves the
//          interpolated marginal Gamma by about 0.2, inside gamma_c2's
//          tolerance on it (5 % of 5.81, 0.29); the height's is gamma_c2's own
//          (5 % of 3.4 A).
//   reach  the lowest step whose layer still lands every other cycle
//          (reported: where the f/4 flight ends going down).
//
//   f4_flight run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/f4_flight/summary.csv (one row per step) and verdict.csv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/observe/layer_flight.hpp"
#include "model/run/point.hpp"
#include "model/run/recorded.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kOffsetTolerance = 0.02;      // drive cycles
constexpr double kHeightTolerance = 0.05 * 3.4;  // A

struct TracedFlight {
  double gamma = 0.0;
  FlightSummary flight;
  ApogeeSummary apogee;
};

std::optional<TracedFlight> traced_flight(const std::string& trace_path) {
  if (!std::filesystem::exists(trace_path)) return std::nullopt;
  const LayerTrace tr = read_layer_trace(trace_path);
  const std::vector<LayerFlight> flights = layer_flights(tr.time, tr.bottom, tr.plate);
  const FlightSummary s = summarize_flights(flights, tr.period);
  return TracedFlight{tr.gamma(), s,
                      summarize_apogees(apogees_against_plate(flights, tr.time, tr.phase, tr.period, tr.amplitude))};
}

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  const std::string root = std::filesystem::path(sweep.out_dir).parent_path().string();
  const std::optional<TracedFlight> panel_e = traced_flight(root + "/fig1/panel_e.trace.csv");
  double core_hours = 0.0;
  std::optional<TracedFlight> at_5;
  std::optional<double> lowest_f4;
  bool all_recorded = t.rows() == sweep.points.size();  // every step has a row
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string name = t.cell(r, "point");
    core_hours += t.number(r, "core_hours");
    const SweepPoint& point = sweep.points[find_point(sweep, name)];
    const std::optional<TracedFlight> f = traced_flight(point_paths(sweep, point).trace);
    if (!row_recorded(t, r) || !f) {
      all_recorded = false;
      std::printf("%-40s not recorded yet\n", name.c_str());
      continue;
    }
    std::printf("%-40s Gamma %.2f: %s, %.3f periods between landings, apogee offset %+.4f +- %.4f cycles, height "
                "%.3f +- %.3f A\n",
                name.c_str(), f->gamma, t.cell(r, "pattern").c_str(), f->flight.periods_between_collisions,
                f->apogee.offset, f->apogee.offset_error, f->apogee.height, f->apogee.height_error);
    if (std::abs(f->gamma - 5.0) < 1e-6) at_5 = f;
    if (lands_every_other_cycle(f->flight) && (!lowest_f4 || f->gamma < *lowest_f4)) lowest_f4 = f->gamma;
  }

  std::ostringstream v;
  v << "# the f/4 flight below panel (e) (experiments/f4_flight.cpp): offset in drive cycles, height in A; cost in "
       "core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  std::string offset = "not yet run", height = "not yet run", offset_error, height_error;
  std::string offset_verdict = "not yet decided", height_verdict = "not yet decided";
  if (at_5 && panel_e && lands_every_other_cycle(at_5->flight) && lands_every_other_cycle(panel_e->flight)) {
    const double d_offset = at_5->apogee.offset - panel_e->apogee.offset;
    const double d_height = at_5->apogee.height - panel_e->apogee.height;
    std::printf("panel (e) in L = 100 D: apogee offset %+.4f +- %.4f cycles, height %.3f +- %.3f A\n",
                panel_e->apogee.offset, panel_e->apogee.offset_error, panel_e->apogee.height,
                panel_e->apogee.height_error);
    offset = fixed(d_offset, 4);
    offset_error = fixed(std::hypot(at_5->apogee.offset_error, panel_e->apogee.offset_error), 4);
    height = fixed(d_height, 3);
    height_error = fixed(std::hypot(at_5->apogee.height_error, panel_e->apogee.height_error), 3);
    offset_verdict = std::abs(d_offset) <= kOffsetTolerance ? "agrees" : "differs";
    height_verdict = std::abs(d_height) <= kHeightTolerance ? "agrees" : "differs";
  } else if (at_5 && !lands_every_other_cycle(at_5->flight)) {
    offset = height =
        "the step at Gamma = 5.0 lands every " + fixed(at_5->flight.periods_between_collisions, 2) + " cycles";
    offset_verdict = height_verdict = "differs";
  } else if (!panel_e) {
    offset = height = "panel (e) has no trace under " + root + "/fig1";
  }
  v << "apogee offset at Gamma = 5.0 in L = 40 D as panel (e)'s in L = 100 D (difference in cycles),0," << offset << ','
    << offset_error << ',' << fixed(kOffsetTolerance, 3) << ',' << offset_verdict << ',' << core_hours << '\n'
    << "apogee height at Gamma = 5.0 in L = 40 D as panel (e)'s in L = 100 D (difference in A),0," << height << ','
    << height_error << ',' << fixed(kHeightTolerance, 3) << ',' << height_verdict << ',' << core_hours << '\n';
  const std::string reach = lowest_f4 ? "lands every other cycle down to Gamma = " + fixed(*lowest_f4, 2) +
                                            (all_recorded ? "" : " (so far)")
                                      : "no step lands every other cycle yet";
  v << "the lowest Gamma of the ramp whose layer lands every other cycle,," << reach << ",,,reported," << core_hours
    << '\n';
  std::printf("offset at Gamma = 5.0: %s (%s)\nheight at Gamma = 5.0: %s (%s)\n%s\n", offset.c_str(),
              offset_verdict.c_str(), height.c_str(), height_verdict.c_str(), reach.c_str());
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"f4_flight", "f4_flight: the layer's f/4 flight as Gamma falls below panel (e)'s",
                                 "configs/sweeps/f4_flight.toml", verdict});
}
