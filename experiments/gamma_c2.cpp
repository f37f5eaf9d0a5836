// gamma_c2: the f/4 marginal trajectory in the full simulation (Bizon et al.
// 1998, "Transitions"): "the marginal trajectory in this case is one in which
// the layer bottom's apogee occurs when the plate is at its lowest point ...
// Simulation shows that for this trajectory, the bottom of the layer reaches a
// height of about 3.4A, so that 3.4A = gT^2/2, or Gamma_c2 = (2 pi)^2/6.8 ~
// 5.81". No runs of its own: it reads the layer traces (the last 8 cycles of
// each run) of the Figure 1 traced (ROOT/fig1/panel_*.trace.csv) and of the
// points of the panel (f), f/4 flight and phase-diagram sweeps (ROOT/CLAIM/
// points/NAME.trace.csv; the f/4 flight's steps Gamma down from panel (e)'s,
// experiments/f4_flight.cpp), and keeps those whose layer lands every other cycle, the
// f/4 states (traced (e), (f) and (g); (h), at Gamma = 7, alternates two
// flights of unequal height and so lands every cycle). The one-ball model's version of the same trajectory is in
// data/one_ball; the simulated onset of the f/4 patterns is the phase
// diagram's (experiments/phase_diagram.cpp).
//
// For every flight of the layer bottom, its apogee against the plate
// (apogees_against_plate, model/observe/layer_flight.hpp):
//   offset  the plate's phase at the apogee less 3/4, its lowest point
//           (z_p = A sin 2 pi t/T), wrapped to [-1/2, 1/2) cycles: negative
//           when the apogee comes before the plate's lowest point;
//   height  the apogee above the plate's lowest position, (b_a + A) / A.
// Per box and Gamma (the traced at one Gamma in one box pooled): the means and
// their standard errors. The bottom's flight depends on the box (at Gamma = 5
// the apogee of L = 40 D is 0.035 cycles earlier and 0.19 A lower than panel
// (e)'s in L = 100 D: experiments/f4_flight.cpp), so each box is judged apart,
// the paper's 100 D first. The marginal trajectory lies where the mean offset
// changes sign between two Gammas adjacent in a box's list, linear in Gamma between them;
// its Gamma, its height h and (2 pi)^2 / (2 h/A), the paper's own step, are
// judged against 5.81, 3.4 A and 5.81. Tolerance 5 % of the paper's value, as
// for the one-ball model (model/theory/one_ball.hpp says why). The uncertainty
// is the standard errors carried through the interpolation; the straight line
// between two traced 0.2 to 0.8 apart in Gamma is an assumption besides.
// Where a box has no sign change but its f/4 flight is seen to end (a run of
// the box below its lowest f/4 Gamma lands every cycle, and the straight line
// through the two lowest f/4 offsets keeps their sign down to that Gamma), the
// apogee never reaches the plate's lowest point on the f/4 branch: the
// marginal Gamma differs, and the height and its Gamma_c2 are judged at the
// branch's lowest Gamma. Where a box's f/4 runs span the whole tolerance band
// with the offset of one sign (beyond twice its error) throughout, the marginal
// Gamma differs too, judged at the nearest approach. Otherwise the box decides
// nothing yet.
//
// The mechanism, for f/4 as for f/2 ("the behavior is the same as that of
// their f/2 counterparts"): t_d > t_g in the flat f/4 layer (by more than
// twice its standard error), and t_d = t_g within 0.1 T (5 % of the 2T
// between collisions) in the f/4 squares, stripes and hexagons; the traced'
// classes are their summaries' (ROOT/fig1/summary.csv, ROOT/CLAIM/summary.csv).
//
//   gamma_c2 [--root data]
// Writes ROOT/gamma_c2/summary.csv (one row per run) and ROOT/gamma_c2/verdict.csv.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "model/engine/units.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/observe/layer_flight.hpp"
#include "model/run/point.hpp"
#include "model/run/sweep.hpp"
#include "model/theory/one_ball.hpp"

using namespace granular;

namespace {

const double kPaperGammaC2 = 4.0 * pi * pi / 6.8;
constexpr double kPaperHeight = 3.4;        // A
constexpr double kTolerance = theory::kHeuristicTolerance;  // of the paper's value
constexpr double kCenteredWithin = 0.1;     // T, |t_d - t_g| in the f/4 patterns

// The apogees of every flight traced at one Gamma.
using Apogees = std::vector<ApogeeAgainstPlate>;

struct TracedRun {
  std::string name, pattern;
  double gamma = 0.0, box = 0.0, core_hours = 0.0, periods = 0.0;  // box: L, D
  ApogeeSummary apogee;
  FlightSummary flight;
};

bool patterned(const std::string& c) { return c == "squares" || c == "stripes" || c == "hexagons"; }

// The apogees by Gamma, and those by box, the largest (the paper's 100 D) first.
using ByGamma = std::map<double, Apogees>;
using ByBox = std::map<double, ByGamma, std::greater<>>;

// The Gammas, by box, of the traced runs whose layer lands every cycle: below
// a box's f/4 flights, where that flight ends.
using EveryCycle = std::map<double, std::set<double>, std::greater<>>;

// The runs of one summary whose layer trace lands every other cycle, by box and Gamma.
struct Source {
  std::string summary, name_column, label;  // label: how its runs are named in the tables
  std::function<std::string(const std::string&)> trace;  // a run's trace, by its name
};

// A sweep claim's: ROOT/CLAIM/summary.csv and each point's trace (point_paths).
Source sweep_source(const std::string& root, const std::string& claim) {
  const std::string out_dir = root + "/" + claim;
  return {out_dir + "/summary.csv", "point", claim + " ",
          [out_dir](const std::string& name) { return point_paths(out_dir, name).trace; }};
}

void add_f4_runs(const Source& source, std::vector<TracedRun>& traced, ByBox& by_box, EveryCycle& every_cycle) {
  if (!std::filesystem::exists(source.summary)) return;
  const CsvTable runs = CsvTable::read(source.summary);
  for (std::size_t r = 0; r < runs.rows(); ++r) {
    TracedRun p;
    const std::string name = runs.cell(r, source.name_column);
    const std::string path = source.trace(name);
    p.name = source.label + name;
    if (!std::filesystem::exists(path)) continue;
    const LayerTrace tr = read_layer_trace(path);
    const std::vector<LayerFlight> flights = layer_flights(tr.time, tr.bottom, tr.plate);
    const FlightSummary s = summarize_flights(flights, tr.period);
    p.gamma = std::round(tr.gamma() * 1e4) / 1e4;
    p.box = runs.number(r, "box");
    if (lands_every_cycle(s)) every_cycle[p.box].insert(p.gamma);
    if (!lands_every_other_cycle(s)) continue;
    p.pattern = runs.cell(r, "pattern");
    p.core_hours = runs.has("core_hours") ? runs.number(r, "core_hours") : runs.number(r, "wall_s") / 3600.0;
    p.periods = s.periods_between_collisions;
    const Apogees apogees = apogees_against_plate(flights, tr.time, tr.phase, tr.period, tr.amplitude);
    p.apogee = summarize_apogees(apogees), p.flight = s;
    Apogees& g = by_box[p.box][p.gamma];
    g.insert(g.end(), apogees.begin(), apogees.end());
    traced.push_back(p);
  }
}

// One box's f/4 branch: the pooled apogees of each Gamma summarised, lowest Gamma first.
using Branch = std::vector<std::pair<double, ApogeeSummary>>;

Branch summarize_branch(const ByGamma& by_gamma) {
  Branch branch;
  for (const auto& [gamma, apogees] : by_gamma) branch.emplace_back(gamma, summarize_apogees(apogees));
  return branch;
}

// ROOT/gamma_c2/verdict.csv as it is written, each row printed too.
struct Verdict {
  std::ostringstream csv;
  double core_hours = 0.0;  // of every traced run read

  void row(const std::string& statement, double paper, const std::string& ours, const std::string& uncertainty,
           const std::string& tolerance, const std::string& verdict) {
    csv << statement << ',' << fixed(paper, 4) << ',' << ours << ',' << uncertainty << ',' << tolerance << ','
        << verdict << ',' << core_hours << '\n';
    std::printf("%-58s paper %.3f, ours %s +- %s (tolerance %s): %s\n", statement.c_str(), paper, ours.c_str(),
                uncertainty.c_str(), tolerance.c_str(), verdict.c_str());
  }
};

const char* judge(double ours, double paper) {
  return std::abs(ours - paper) <= kTolerance * paper ? "agrees" : "differs";
}

std::string tolerance_of(double paper) { return fixed(kTolerance * paper, 3); }

// The first sign change of the mean offset between two Gammas adjacent on the
// branch, lowest first, judged linear in Gamma between them. False if none.
bool judge_sign_change(const Branch& branch, const std::string& in_box, Verdict& v) {
  for (std::size_t i = 0; i + 1 < branch.size(); ++i) {
    const auto& [g1, a1] = branch[i];
    const auto& [g2, a2] = branch[i + 1];
    if (!(a1.offset < 0.0 && a2.offset >= 0.0) && !(a1.offset > 0.0 && a2.offset <= 0.0)) continue;
    const double dg = g2 - g1, den = a1.offset - a2.offset;
    const double w = a1.offset / den;  // 0 at g1, 1 at g2
    const double gamma = g1 + w * dg;
    const double d1 = dg * -a2.offset / (den * den), d2 = dg * a1.offset / (den * den);
    const double gamma_error = std::hypot(d1 * a1.offset_error, d2 * a2.offset_error);
    const double h = a1.height + w * (a2.height - a1.height);
    const double h_error = std::sqrt(std::pow((1.0 - w) * a1.height_error, 2) + std::pow(w * a2.height_error, 2) +
                                     std::pow((a2.height - a1.height) * gamma_error / dg, 2));
    const double derived = 4.0 * pi * pi / (2.0 * h), derived_error = derived * h_error / h;
    const std::string between = "between Gamma = " + fixed(g1, 2) + " and " + fixed(g2, 2);
    v.row("the marginal Gamma (apogee at the plate's lowest point)" + in_box + " " + between, kPaperGammaC2,
          fixed(gamma, 3), fixed(gamma_error, 3), tolerance_of(kPaperGammaC2), judge(gamma, kPaperGammaC2));
    v.row("the bottom's apogee height there" + in_box + " (A)", kPaperHeight, fixed(h, 3), fixed(h_error, 3),
          tolerance_of(kPaperHeight), judge(h, kPaperHeight));
    v.row("Gamma_c2 = (2 pi)^2/(2 h/A) with that height" + in_box, kPaperGammaC2, fixed(derived, 3),
          fixed(derived_error, 3), tolerance_of(kPaperGammaC2), judge(derived, kPaperGammaC2));
    return true;
  }
  return false;
}

// Where a branch without a sign change is seen to end: the highest Gamma below
// its lowest at which a run of the box lands every cycle, provided the
// straight line through the two lowest offsets keeps their sign down to it
// (else the sign could still change in between, and nothing is known).
std::optional<double> where_branch_ends(const Branch& branch, const std::set<double>& landing_every_cycle) {
  if (branch.size() < 2) return std::nullopt;
  const auto& [g1, a1] = branch[0];
  const auto& [g2, a2] = branch[1];
  std::optional<double> ends_above;
  for (double g : landing_every_cycle)
    if (g < g1 && (!ends_above || g > *ends_above)) ends_above = g;
  const double o1 = a1.offset, o2 = a2.offset;
  if (ends_above && !(o1 * (o1 + (o2 - o1) / (g2 - g1) * (*ends_above - g1)) > 0.0)) return std::nullopt;
  return ends_above;
}

// The apogee never reaches the plate's lowest point on the f/4 branch, so the
// marginal trajectory is not there: the statement differs, and the height is
// the branch's at its lowest Gamma.
void judge_branch_end(const Branch& branch, double ends_above, const std::string& in_box, Verdict& v) {
  const auto& [g1, lowest] = branch.front();
  const double derived = 4.0 * pi * pi / (2.0 * lowest.height);
  const std::string ends = "between Gamma = " + fixed(ends_above, 2) + " and " + fixed(g1, 2);
  v.row("the marginal Gamma (apogee at the plate's lowest point)" + in_box, kPaperGammaC2,
        "none: the f/4 flight ends " + ends + " with the apogee " + fixed(std::abs(lowest.offset), 3) +
            (lowest.offset < 0.0 ? " cycles before" : " cycles after") + " the plate's lowest point",
        fixed(lowest.offset_error, 3), tolerance_of(kPaperGammaC2), "differs");
  v.row("the bottom's apogee height there" + in_box + " (A)", kPaperHeight,
        "at the f/4 flight's lowest Gamma " + fixed(g1, 2) + ": " + fixed(lowest.height, 3),
        fixed(lowest.height_error, 3), tolerance_of(kPaperHeight), judge(lowest.height, kPaperHeight));
  v.row("Gamma_c2 = (2 pi)^2/(2 h/A) with that height" + in_box, kPaperGammaC2,
        "at the f/4 flight's lowest Gamma: " + fixed(derived, 3), fixed(derived * lowest.height_error / lowest.height, 3),
        tolerance_of(kPaperGammaC2), judge(derived, kPaperGammaC2));
}

// Neither a sign change nor an end: the nearest approach (the Gamma whose mean
// offset is smallest in size) is reported. Where the box's f/4 runs span the
// whole tolerance band about 5.81 and every mean offset keeps one sign by more
// than twice its standard error, the apogee meets the plate's lowest point
// nowhere in the band: the marginal Gamma differs, and the height and its
// Gamma_c2 are judged at the nearest approach. Otherwise nothing is decided yet.
void judge_nearest_approach(const Branch& branch, const std::string& in_box, Verdict& v) {
  std::size_t nearest = 0;
  double lowest = 0.5, highest = -0.5;
  bool one_sign = true;
  for (std::size_t i = 0; i < branch.size(); ++i) {
    const ApogeeSummary& a = branch[i].second;
    lowest = std::min(lowest, a.offset), highest = std::max(highest, a.offset);
    if (std::abs(a.offset) < std::abs(branch[nearest].second.offset)) nearest = i;
    one_sign = one_sign && std::abs(a.offset) > 2.0 * a.offset_error &&
               (a.offset > 0.0) == (branch.front().second.offset > 0.0);
  }
  const double band = kTolerance * kPaperGammaC2;
  const bool band_spanned = branch.front().first <= kPaperGammaC2 - band && branch.back().first >= kPaperGammaC2 + band;
  const bool decided = one_sign && band_spanned;
  const ApogeeSummary& h = branch[nearest].second;
  const double derived = 4.0 * pi * pi / (2.0 * h.height);
  const std::string ours = "no sign change: offset " + fixed(lowest, 3) + " to " + fixed(highest, 3) +
                           " cycles over Gamma = " + fixed(branch.front().first, 2) + " to " +
                           fixed(branch.back().first, 2) + (decided ? " (the whole band)" : "") +
                           "; nearest at Gamma = " + fixed(branch[nearest].first, 2);
  v.row("the marginal Gamma (apogee at the plate's lowest point)" + in_box, kPaperGammaC2, ours, "",
        tolerance_of(kPaperGammaC2), decided ? "differs" : "not yet decided");
  v.row("the bottom's apogee height there" + in_box + " (A)", kPaperHeight, "at the nearest: " + fixed(h.height, 3),
        fixed(h.height_error, 3), tolerance_of(kPaperHeight),
        decided ? judge(h.height, kPaperHeight) : "not yet decided");
  v.row("Gamma_c2 = (2 pi)^2/(2 h/A) with that height" + in_box, kPaperGammaC2,
        "at the nearest: " + fixed(derived, 3), decided ? fixed(derived * h.height_error / h.height, 3) : "",
        tolerance_of(kPaperGammaC2), decided ? judge(derived, kPaperGammaC2) : "not yet decided");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gamma_c2: the f/4 marginal trajectory from the recorded runs' layer traces"};
  std::string root = "data";
  app.add_option("--root", root, "the data tree");
  CLI11_PARSE(app, argc, argv);
  try {
    // Every recorded run with a layer trace: the Figure 1 traced, and the
    // points of the sweeps that reach the f/4 states (model/run/sweep.cpp
    // writes their traces).
    const Source fig1{root + "/fig1/summary.csv", "panel", "panel ",
                      [root](const std::string& panel) { return root + "/fig1/panel_" + panel + ".trace.csv"; }};
    const std::vector<Source> sources = {fig1, sweep_source(root, "panel_f"), sweep_source(root, "f4_flight"),
                                         sweep_source(root, "phase_diagram")};
    std::vector<TracedRun> traced;
    ByBox by_box;
    EveryCycle every_cycle;
    for (const Source& source : sources) add_f4_runs(source, traced, by_box, every_cycle);
    if (traced.empty()) throw std::runtime_error("no layer trace under " + root + " lands every other cycle");
    std::stable_sort(traced.begin(), traced.end(), [](const TracedRun& a, const TracedRun& b) {
      return a.box != b.box ? a.box > b.box : a.gamma < b.gamma;
    });

    std::ostringstream used;
    used << "# the recorded runs whose layer lands every other cycle (experiments/gamma_c2.cpp): Gamma "
            "dimensionless; offset, the plate's phase at the layer bottom's apogee less 3/4 (its lowest point), "
            "in drive cycles; height, the apogee above the plate's lowest position, in A; t_d, t_g in T; "
            "mean and standard error over the trace's flights; cost in core-hours\n"
         << "run,gamma,box,pattern,flights,periods_between_collisions,offset,offset_error,height,height_error,"
            "td_over_T,tg_over_T,td_minus_tg,td_minus_tg_error,core_hours\n";
    double core_hours = 0.0;
    std::printf("%-16s %6s %-10s %7s %16s %16s %8s %8s\n", "run", "Gamma", "class", "flights", "apogee offset",
                "height (A)", "t_d/T", "t_g/T");
    for (const TracedRun& p : traced) {
      core_hours += p.core_hours;
      used << p.name << ',' << fixed(p.gamma, 4) << ',' << fixed(p.box, 0) << ',' << p.pattern << ',' << p.apogee.apogees << ','
           << fixed(p.periods, 4) << ',' << fixed(p.apogee.offset, 5) << ',' << fixed(p.apogee.offset_error, 5) << ','
           << fixed(p.apogee.height, 4) << ',' << fixed(p.apogee.height_error, 4) << ',' << fixed(p.flight.td_mean, 5) << ','
           << fixed(p.flight.tg_mean, 5) << ',' << fixed(p.flight.td_minus_tg, 5) << ',' << fixed(p.flight.td_minus_tg_error, 5)
           << ',' << number_or_empty(p.core_hours) << '\n';
      std::printf("%-16s %6.3f %-10s %7zu %+8.4f+-%.4f %8.3f+-%.3f %8.4f %8.4f\n", p.name.c_str(), p.gamma,
                  p.pattern.c_str(), p.apogee.apogees, p.apogee.offset, p.apogee.offset_error, p.apogee.height, p.apogee.height_error,
                  p.flight.td_mean, p.flight.tg_mean);
    }
    std::filesystem::create_directories(root + "/gamma_c2");
    write_text_atomically(root + "/gamma_c2/summary.csv", used.str());

    Verdict v;
    v.core_hours = core_hours;
    v.csv << "# the f/4 marginal trajectory in the simulation (experiments/gamma_c2.cpp): Gamma dimensionless, heights "
             "in A; tolerance 5 % of the paper's value; cost in core-hours (the Figure 1 runs whose traces it reads)\n"
          << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
    // Each box apart, the paper's 100 D first: the bottom's flight depends on
    // the box (experiments/f4_flight.cpp).
    for (const auto& [box, by_gamma] : by_box) {
      const Branch branch = summarize_branch(by_gamma);
      const std::string in_box = " in L = " + fixed(box, 0) + " D";
      if (judge_sign_change(branch, in_box, v)) continue;
      const auto landing = every_cycle.find(box);
      const std::optional<double> ends_above =
          landing == every_cycle.end() ? std::nullopt : where_branch_ends(branch, landing->second);
      if (ends_above)
        judge_branch_end(branch, *ends_above, in_box, v);
      else
        judge_nearest_approach(branch, in_box, v);
    }
    // The mechanism: flat layers decay longer than they grow; patterns centre the apogee.
    for (const TracedRun& p : traced) {
      const std::string where =
          p.name + "; Gamma = " + fixed(p.gamma, 2) + "; L = " + fixed(p.box, 0) + " D; " + p.pattern;
      if (p.pattern == "flat")
        v.csv << "t_d > t_g in the flat f/4 layer: " << where << ",yes,t_d - t_g = " << fixed(p.flight.td_minus_tg, 4)
          << " T," << fixed(p.flight.td_minus_tg_error, 4) << ",above twice its error,"
          << (p.flight.td_minus_tg > 2.0 * p.flight.td_minus_tg_error ? "agrees" : "differs") << ',' << p.core_hours << '\n';
      else if (patterned(p.pattern))
        v.csv << "t_d = t_g in the f/4 patterns: " << where << ",yes,t_d - t_g = " << fixed(p.flight.td_minus_tg, 4)
          << " T," << fixed(p.flight.td_minus_tg_error, 4) << ',' << fixed(kCenteredWithin, 2) << " T,"
          << (std::abs(p.flight.td_minus_tg) <= kCenteredWithin ? "agrees" : "differs") << ',' << p.core_hours
          << '\n';
    }
    write_text_atomically(root + "/gamma_c2/verdict.csv", v.csv.str());
    std::printf("%s/gamma_c2/verdict.csv written (%zu runs in %zu boxes)\n", root.c_str(), traced.size(),
                by_box.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gamma_c2: %s\n", e.what());
    return 2;
  }
}
