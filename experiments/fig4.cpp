// fig4: Figure 4 of Bizon et al. (1998), the layer bottom's trajectory beside
// the plate, and the t_d / t_g split of the same paragraph, from the traces the
// Figure 1 panels wrote (experiments/fig1.cpp, panel_PANEL.trace.csv).
//
//   fig4 [--preset paper|quick|shallow] [--from DIR] [--out DIR]
//
// Presets: paper reads data/fig1/ and writes data/fig4/; quick reads
// data/quick/fig1/ and writes data/quick/fig4/; shallow reads the panels at
// half the depth, data/shallow/fig1/, and writes data/shallow/fig4/ (--from,
// --out override them).
// Collisions and apogees by the rule of model/observe/layer_flight.hpp (defaults),
// over the whole trace of each panel (its last 8 cycles). Outputs (docs/figures.md,
// "Figure 4: the layer's flights, t_d and t_g"):
//   trace_a.dat    panel (a), f/2: the last 2 whole cycles; trace_g.dat panel (g), f/4: the last 4
//                  columns t_over_T (from the segment's start, a cycle boundary), time (sqrt(D/g)),
//                  plate_height, layer_bottom, gap (D), plate_over_A, bottom_over_A
//   flights_a.dat, flights_g.dat   every flight found in that panel's trace, times from the same origin
//   tgtd.csv       one row per panel a, b, g: measured t_d/T, t_g/T against the paper's, and
//                  t_d/T with the contact gap at 0.01 D and 0.1 D (the definition's spread)
// A panel whose trace is missing is reported and skipped (and its trace_ and
// flights_ files of an earlier run removed); none at all is an error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/observe/layer_flight.hpp"
#include "model/engine/units.hpp"
#include "model/run/point.hpp"

using namespace granular;

namespace {

struct PaperValue {
  double td, tg, periods;  // t_d / T, t_g / T, drive periods between collisions
};

// Bizon et al.: squares and stripes (f/2) have t_g = t_d = T/2, the apogee halfway
// between collisions one period apart; f/4 patterns centre it between collisions 2T apart.
PaperValue paper_value(const std::string& panel) {
  if (panel == "g") return {1.0, 1.0, 2.0};
  return {0.5, 0.5, 1.0};
}

// The first sample time of the last `cycles` whole drive cycles (a cycle boundary).
double segment_start(const LayerTrace& tr, int cycles) {
  const double eps = 1e-6;
  const double last = std::floor(tr.time.back() / tr.period + eps);
  const double first = std::ceil(tr.time.front() / tr.period - eps);
  return std::max(first, last - cycles) * tr.period;
}

void write_segment(const std::string& file, const std::string& panel, const LayerTrace& tr, int cycles,
                   const std::vector<LayerFlight>& flights) {
  const double t0 = segment_start(tr, cycles), eps = 1e-6 * tr.period;
  std::ostringstream o;
  o << std::fixed;
  o.precision(6);
  o << "# panel " << panel << ": the last " << cycles << " drive cycles of " << tr.path << "; T = " << tr.period
    << " sqrt(D/g), A = " << tr.amplitude << " D; time origin t0 = " << t0 << " sqrt(D/g) (a cycle boundary, plate at"
    << " mid-stroke moving up)\n"
    << "# t_over_T time plate_height layer_bottom gap plate_over_A bottom_over_A\n";
  for (std::size_t i = 0; i < tr.time.size(); ++i) {
    if (tr.time[i] < t0 - eps || tr.time[i] > t0 + cycles * tr.period + eps) continue;
    const double u = (tr.time[i] - t0) / tr.period;
    o << (std::abs(u) < 5e-7 ? 0.0 : u) << ' ' << tr.time[i] << ' ' << tr.plate[i] << ' ' << tr.bottom[i] << ' '
      << tr.bottom[i] - tr.plate[i] << ' ' << tr.plate[i] / tr.amplitude << ' ' << tr.bottom[i] / tr.amplitude << '\n';
  }
  write_text_atomically(file + "/trace_" + panel + ".dat", o.str());

  std::ostringstream f;
  f << std::fixed;
  f.precision(6);
  f << "# panel " << panel << ": flights of the layer bottom (model/observe/layer_flight.hpp), times t/T from t0 = " << t0
    << " sqrt(D/g) as in trace_" << panel << ".dat, heights in D\n"
    << "# collision_t_over_T collision_height apogee_t_over_T apogee_height next_collision_t_over_T"
       " next_collision_height td_over_T tg_over_T\n";
  for (const LayerFlight& fl : flights)
    f << (fl.t_collision - t0) / tr.period << ' ' << fl.collision_height << ' ' << (fl.t_apogee - t0) / tr.period << ' '
      << fl.apogee_height << ' ' << (fl.t_next_collision - t0) / tr.period << ' ' << fl.next_collision_height << ' '
      << fl.t_d / tr.period << ' ' << fl.t_g / tr.period << '\n';
  write_text_atomically(file + "/flights_" + panel + ".dat", f.str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fig4: the layer bottom beside the plate (Figure 4) and t_d, t_g of Bizon et al. (1998)"};
  std::string preset = "paper", from, out;
  app.add_option("--preset", preset,
                 "paper (data/fig1 -> data/fig4), quick (data/quick/fig1 -> data/quick/fig4) or shallow "
                 "(data/shallow/fig1 -> data/shallow/fig4)")
      ->check(CLI::IsMember({"paper", "quick", "shallow"}));
  app.add_option("--from", from, "the folder of the Figure 1 traces (overrides the preset)");
  app.add_option("--out", out, "the output folder (overrides the preset)");
  CLI11_PARSE(app, argc, argv);
  const std::string folder = preset == "paper" ? "data" : "data/" + preset;
  if (from.empty()) from = folder + "/fig1";
  if (out.empty()) out = folder + "/fig4";
  try {
    std::filesystem::create_directories(out);
    std::ostringstream csv;
    csv << "panel,gamma,drive_period,amplitude,cycles,flights,td_over_T,td_std,tg_over_T,tg_std,"
           "periods_between_collisions,paper_td_over_T,paper_tg_over_T,paper_periods,td_deviation,tg_deviation,"
           "td_over_T_contact_gap_0.01,td_over_T_contact_gap_0.1\n";
    std::printf("%-5s %5s %7s %14s %14s %8s %10s %10s %10s  %s\n", "panel", "Gamma", "flights", "t_d/T", "t_g/T",
                "periods", "paper", "dev t_d", "dev t_g", "t_d/T at delta 0.01, 0.1 D");
    int found = 0;
    for (const std::string panel : {"a", "b", "g"}) {
      const std::string path = from + "/panel_" + panel + ".trace.csv";
      if (!std::filesystem::exists(path)) {
        std::printf("%-5s not run: %s not found, skipped\n", panel.c_str(), path.c_str());
        std::filesystem::remove(out + "/trace_" + panel + ".dat");  // no stale curve of an earlier run
        std::filesystem::remove(out + "/flights_" + panel + ".dat");
        continue;
      }
      ++found;
      const LayerTrace tr = read_layer_trace(path);
      const std::vector<LayerFlight> flights = layer_flights(tr.time, tr.bottom, tr.plate);
      const FlightSummary s = summarize_flights(flights, tr.period);
      const PaperValue pv = paper_value(panel);
      const double gamma = tr.gamma();
      const double cycles = (tr.time.back() - tr.time.front()) / tr.period;
      const bool any = s.flights > 0;
      // The layer lands over several samples, so the contact gap is a definition
      // (model/observe/layer_flight.hpp): t_d / T at 0.01 D and 0.1 D bracket the choice.
      const auto td_at = [&](double delta) {
        const LayerFlightRule rule{delta, kLayerFlightGapD};
        const FlightSummary a = summarize_flights(layer_flights(tr.time, tr.bottom, tr.plate, rule), tr.period);
        return a.flights > 0 ? fixed(a.td_mean, 5) : std::string();
      };
      const auto val = [&](double v) { return any ? fixed(v, 5) : std::string(); };
      csv << panel << ',' << fixed(gamma, 4) << ',' << tr.period << ',' << tr.amplitude << ',' << fixed(cycles, 3) << ','
          << s.flights << ',' << val(s.td_mean) << ',' << val(s.td_std) << ',' << val(s.tg_mean) << ','
          << val(s.tg_std) << ',' << val(s.periods_between_collisions) << ',' << pv.td << ',' << pv.tg << ','
          << pv.periods << ',' << val(s.td_mean - pv.td) << ',' << val(s.tg_mean - pv.tg) << ',' << td_at(0.01) << ','
          << td_at(0.1) << '\n';
      if (any)
        std::printf("%-5s %5.2f %7zu %7.4f+-%.4f %7.4f+-%.4f %8.3f %4.2f/%4.2f %+10.4f %+10.4f  %s, %s\n",
                    panel.c_str(), gamma, s.flights, s.td_mean, s.td_std, s.tg_mean, s.tg_std,
                    s.periods_between_collisions, pv.td, pv.tg, s.td_mean - pv.td, s.tg_mean - pv.tg,
                    td_at(0.01).c_str(), td_at(0.1).c_str());
      else
        std::printf("%-5s %5.2f %7d   no complete flight in %s\n", panel.c_str(), gamma, 0, path.c_str());
      if (panel == "a") write_segment(out, panel, tr, 2, flights);
      if (panel == "g") write_segment(out, panel, tr, 4, flights);
    }
    if (found == 0) throw std::runtime_error("no trace of panel a, b or g in " + from + " (run fig1 first)");
    write_text_atomically(out + "/tgtd.csv", csv.str());
    std::printf("t/T in units of the drive period; paper: t_d = t_g = T/2 for (a), (b); T for (g) (collisions 2T "
                "apart)\n%s/tgtd.csv written\n",
                out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig4: %s\n", e.what());
    return 2;
  }
}
