// fig1: the seven scenes of Figure 1 of Bizon et al. (1998), each run until
// its pattern has settled (model/observe/settling.hpp) or its cycle cap, resuming from
// checkpoints, and the table of what was measured.
//
//   fig1 run PANEL [--preset paper|quick|shallow] [--run-on-to N]   one panel: a, b, c (c and d), e, f, g, h
//                                           (--run-on-to: once settled, on to N cycles, to see it stay)
//   fig1 analyse PANEL [--preset ...]       its outputs from the latest checkpoint, without running
//   fig1 spectrum PANEL [--preset ...]      the spectrum of its latest fields (panel_PANEL.h5)
//   fig1 table [--preset paper|quick|shallow]       summary.csv from the panels done
//   fig1 settle PANEL [--preset ...] [--rewrite]   the settle rule of this build on the panel's
//                                           committed history (panel_PANEL.states.csv): the first
//                                           chunk's end where it holds, and its verdict on the whole
//                                           history (--rewrite: the row's class share, where alone changed)
//
// --root R (every command): the data tree, data by default (the committed
// results); make all runs into a tree of its own (Makefile, OUT).
//
// --seed N (run, analyse, spectrum): a replica of the panel from another initial
// condition, the scene's [initial] seed replaced by N; it runs in runs/PANEL-seedN
// and writes panel_PANEL-seedN.*, beside the panel and outside summary.csv.
//
// Presets: paper reads configs/scene_PANEL.toml (P = 60000, L = 100 D) and
// writes data/fig1/; quick reads configs/quick/scene_PANEL.toml (the paper's
// scenes (a), (b) and (g) for their first 12 cycles: the wavelength, not the
// class; settle window 5) and writes data/quick/fig1/; shallow reads configs/shallow/ (the
// same Gamma and f* at N = 2.71 in L = 50 D, the paper's scaling at an eighth of
// the spheres) and writes data/shallow/fig1/. A scene file's run.cycles is the
// panel's cycle cap. Outputs per panel (docs/figures.md, "Figure 1"):
//   runs/PANEL/          the run folder: checkpoint.h5 (with the layer record), cycles.csv,
//                        snapshot.h5 + snapshot.xdmf (the spheres at the end of the latest chunk, for ParaView)
//   panel_PANEL.h5       height fields of the last cycles at the 32 field phases (deflate)
//   panel_PANEL.field    the field at the strongest phase, last cycle and the one before (gnuplot matrices)
//   panel_PANEL.states.csv  the state of every cycle (strongest phase, class, lambda, Q, contrast, peak fraction)
//   panel_PANEL.trace.csv   plate and layer bottom at every sample of the last cycles (Figure 4)
//   panel_PANEL.row.csv     the panel's row of summary.csv
//   panel_PANEL.provenance  one line per session: command, commit, machine, cycles, wall time
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/io/provenance.hpp"
#include "model/observe/spectrum.hpp"
#include "model/run/point.hpp"
#include "model/run/scene_file.hpp"

using namespace granular;

namespace {

const std::vector<std::string> panels = {"a", "b", "c", "e", "f", "g", "h"};

struct Preset {
  std::string name, config_dir, out_dir;
  SettleCriterion settle;
};

// root: the data tree, data (the committed results) unless --root names another.
Preset preset(const std::string& name, const std::string& root) {
  if (name == "paper") return {"paper", "configs", root + "/fig1", {.window = 20, .min_cycles = 100}};
  if (name == "quick") return {"quick", "configs/quick", root + "/quick/fig1", {.window = 5, .min_cycles = 12}};
  if (name == "shallow") return {"shallow", "configs/shallow", root + "/shallow/fig1", {.window = 20, .min_cycles = 100}};
  throw std::invalid_argument("--preset must be paper, quick or shallow, not '" + name + "'");
}

constexpr std::int64_t output_cycles = 4;   // cycles of fields in panel_PANEL.h5: one f/4 period
constexpr std::int64_t chunk_cycles = 10;   // the settle rule is checked every chunk

std::string join(const std::string& dir, const std::string& name) { return dir + "/" + name; }

// The name of a panel's run and outputs: the panel, or PANEL-seedN for a replica.
std::string run_name(const std::string& panel, std::optional<std::uint64_t> seed) {
  return seed ? panel + "-seed" + std::to_string(*seed) : panel;
}

void write_matrix(std::ostream& out, const HeightField& f) {
  const int n = f.cells_per_side;
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) out << (ix ? " " : "") << f.at(ix, iy);
    out << '\n';
  }
}

// The columns of a panel's row and of summary.csv, in order.
constexpr const char* panel_columns =
    "panel,gamma,f_star,particles,box,cycles,wall_s,collisions_per_particle_per_cycle,lambda,lambda_star,"
    "q2,q4,q6,contrast,pattern,period,layer_flight_period,c1,c2,c4,peak_fraction,class_share,strongest_phase,"
    "settled,settle_reason,settle_window,wall_s_per_cycle,deepest_overlap,overlap_recorded_from,"
    "deepest_overlap_recorded,floor_kicks,tc_elastic,seed,commit,machine";

struct PanelOutputs {
  std::string row_header, row;
};

// Everything a panel writes besides its run folder, from its record.
PanelOutputs write_panel(const std::string& panel, const Scene& scene, const LayerRecord& record,
                         const SettleVerdict& verdict, const RunRecord& run, const Diagnostics& diag,
                         const Preset& p) {
  const std::string dir = p.out_dir;
  const std::string stem = join(dir, "panel_" + panel);
  const WindowSummary& w = verdict.last;
  const std::int64_t phase = strongest_phase(record, w.first_cycle, w.cycles);
  const std::vector<HeightField> same_phase = record.kept_at_phase(phase);
  const WavePeriod waves = wave_period(record, phase);
  const TemporalCorrelations& c = waves.correlations;
  const Response response = waves.period;

  // The field at the strongest phase: the last cycle, then the one before.
  std::ostringstream field;
  field << "# panel " << panel << ": height field (D, mean removed) at field phase " << phase << " of "
        << record.field_phases() << "; block 0 the last cycle, block 1 the cycle before\n";
  field.precision(5);
  for (std::size_t k = 0; k < 2 && k < same_phase.size(); ++k) {
    if (k) field << "\n\n";
    write_matrix(field, same_phase[same_phase.size() - 1 - k]);
  }
  write_text_atomically(stem + ".field", field.str());

  write_recent_fields(stem + ".h5", panel, scene, record, output_cycles);
  const std::vector<CycleState> states = cycle_states(record, scene.particles);
  write_text_atomically(stem + ".states.csv", cycle_states_csv(states));
  write_text_atomically(stem + ".trace.csv", layer_trace_csv(scene, record, kLayerTraceCycles));

  const auto opt = [](const std::optional<double>& v) {
    std::ostringstream o;
    if (v) o << *v;
    return o.str();
  };
  // The deepest overlap over the cycles that recorded it (all, for a run begun after it was).
  const RecordedOverlap recorded = recorded_overlap(run.cycles);
  const double cycles = static_cast<double>(states.size());
  const double wall = run.wall_seconds;
  std::ostringstream row;
  row.precision(6);
  row << panel << ',' << scene.gamma << ',' << scene.f_star << ',' << scene.particles << ',' << scene.box << ','
      << states.size() << ',' << wall << ',' << w.contacts_per_particle_per_cycle << ',' << w.wavelength << ','
      << w.wavelength / scene.depth() << ',' << w.q2 << ',' << w.q4 << ',' << w.q6 << ',' << w.contrast << ','
      << to_string(w.pattern_class) << ',' << to_string(response) << ',' << to_string(w.layer_flight) << ','
      << opt(c.c1) << ',' << opt(c.c2) << ',' << opt(c.c4) << ',' << number_or_empty(w.peak_fraction) << ','
      << w.class_share << ',' << phase << ','
      << (verdict.settled ? "yes" : "no") << ',' << '"' << verdict.reason << '"' << ',' << p.settle.window << ','
      << (cycles > 0 ? wall / cycles : 0.0) << ',' << diag.deepest_overlap << ','
      << (recorded.cycles ? std::to_string(recorded.first_cycle) : "") << ','
      << (recorded.cycles ? number_or_empty(recorded.deepest) : "")
      << ',' << diag.floor_kicks << ',' << diag.tc_elastic << ',' << scene.seed << ',' << build_commit() << ',' << '"' << machine_class() << '"';
  return {panel_columns, row.str()};
}

// simulate = false: only the outputs, from the latest checkpoint (fig1 analyse;
// no lock is needed, a checkpoint being replaced atomically).
// run_on_to: keep running a settled panel to this many cycles (a check that
// the settled state stays), never beyond the cap; 0 stops at settling.
// seed: a replica's seed (see the header), named in every output of the run.
int run_panel(const std::string& scene_panel, const Preset& p, const std::string& command, bool simulate,
              std::int64_t run_on_to, std::optional<std::uint64_t> seed) {
  Scene scene = load_scene(join(p.config_dir, "scene_" + scene_panel + ".toml"));
  if (seed) scene.seed = *seed;
  const std::string panel = run_name(scene_panel, seed);
  const PointPlan plan{.name = "panel " + panel,
                       .scene = scene,
                       .folder = join(p.out_dir, "runs/" + panel),
                       .settle = p.settle,
                       .chunk_cycles = chunk_cycles,
                       .run_on_to = run_on_to,
                       .provenance = join(p.out_dir, "panel_" + panel + ".provenance"),
                       .command = command,
                       .row = join(p.out_dir, "panel_" + panel + ".row.csv")};
  const PointRun point = run_point(plan, simulate);
  const PanelOutputs out = write_panel(panel, scene, point.record, point.verdict, point.run, point.diagnostics, p);
  write_text_atomically(join(p.out_dir, "panel_" + panel + ".row.csv"), out.row_header + "\n" + out.row + "\n");
  std::printf("panel %s: %s after %lld cycles (%s); outputs in %s/\n", panel.c_str(),
              point.verdict.settled ? "settled" : "not settled", static_cast<long long>(point.cycles),
              point.verdict.reason.c_str(), p.out_dir.c_str());
  return point.status == RunStatus::interrupted ? 130 : 0;
}

// The classifier and settle rule of this build applied to a run's recorded
// history as the run applies them (at every chunk of chunk_cycles cycles), so
// that a change of the rule can be judged on the committed runs without their
// checkpoints: the first chunk's end where it holds, if any, and its verdict
// on the whole history.
struct SettleReplay {
  std::size_t cycles = 0;
  std::optional<SettleVerdict> first;  // at the first chunk's end where it holds
  std::size_t first_cycle = 0;
  SettleVerdict end;
};

SettleReplay replay_settling(const std::string& scene_panel, const std::string& name, const Preset& p) {
  std::vector<CycleState> states = read_cycle_states_csv(p.out_dir + "/panel_" + name + ".states.csv");
  // Each cycle classified by this build (classify_cycle), not as recorded.
  const Scene scene = load_scene(join(p.config_dir, "scene_" + scene_panel + ".toml"));
  const int n = static_cast<int>(std::lround(scene.box));
  for (CycleState& c : states) c.pattern_class = classify_cycle(c, n, scene.box / n, scene.particles);
  const std::span<const CycleState> all(states);
  SettleReplay r;
  r.cycles = states.size();
  for (std::size_t k = chunk_cycles; k <= states.size() && !r.first; k += chunk_cycles) {
    SettleVerdict v = assess_settling(all.first(k), p.settle);
    if (v.settled) r.first = std::move(v), r.first_cycle = k;
  }
  r.end = assess_settling(all, p.settle);
  return r;
}

// Prints the replay. With rewrite, a row whose verdict at its own end (settled
// or not, and the class) stays and whose class share alone changes is
// rewritten with this rule's share, and its provenance says so.
int settle(const std::string& scene_panel, const std::string& name, const Preset& p, bool rewrite,
           const std::string& command) {
  const SettleReplay r = replay_settling(scene_panel, name, p);
  std::printf("panel %s: %zu cycles recorded\n", name.c_str(), r.cycles);
  if (r.first)
    std::printf("  first settled after %zu cycles: %s, %.0f %% of the last window\n", r.first_cycle,
                std::string(to_string(r.first->last.pattern_class)).c_str(), 100.0 * r.first->last.class_share);
  else
    std::printf("  never settled at a chunk's end\n");
  const SettleVerdict& end = r.end;
  std::printf("  after all %zu cycles: %s (%s, %.0f %% of the last window, flight %s)\n", r.cycles,
              end.reason.c_str(), std::string(to_string(end.last.pattern_class)).c_str(),
              100.0 * end.last.class_share, std::string(to_string(end.last.layer_flight)).c_str());
  if (!rewrite) return 0;
  const std::string stem = p.out_dir + "/panel_" + name;
  const CsvTable row = CsvTable::read(stem + ".row.csv");
  const bool same_verdict = (row.cell(0, "settled") == "yes") == end.settled &&
                            row.cell(0, "pattern") == to_string(end.last.pattern_class) &&
                            row.number(0, "cycles") == static_cast<double>(r.cycles);
  if (!same_verdict) {
    std::printf("  not rewritten: the row's verdict (%s, settled %s) is not this rule's at its end\n",
                row.cell(0, "pattern").c_str(), row.cell(0, "settled").c_str());
    return 3;
  }
  const std::string share = number_or_empty(end.last.class_share);
  if (!rewrite_row_cells(stem + ".row.csv", stem + ".provenance", {{"class_share", share}}, command)) return 0;
  std::printf("  row rewritten: class share %s -> %s\n", row.cell(0, "class_share").c_str(), share.c_str());
  return 0;
}

// settle.csv: the replay of every run with committed cycle states, the panels
// and their seed replicas (panel_PANEL-seedN), for the report: where a state
// first settled at a check, beside what it was at the end of its run.
void write_settle_replays(const Preset& p) {
  std::ostringstream o;
  o << "# this build's settle rule replayed on each run's committed cycle states at the run's checks "
       "(experiments/fig1.cpp, fig1 settle); share: of the cycles of its flight phase\n"
    << "panel,cycles,first_settled_cycle,first_settled_class,first_settled_share,end_settled,end_class,end_share,"
       "end_reason\n";
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(p.out_dir)) {
    const std::string file = entry.path().filename().string(), suffix = ".states.csv";
    if (file.rfind("panel_", 0) == 0 && file.size() > suffix.size() + 6 &&
        file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.push_back(file.substr(6, file.size() - suffix.size() - 6));
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const SettleReplay r = replay_settling(name.substr(0, name.find("-seed")), name, p);
    o << name << ',' << r.cycles << ',';
    if (r.first)
      o << r.first_cycle << ',' << to_string(r.first->last.pattern_class) << ','
        << number_or_empty(r.first->last.class_share);
    else
      o << ",,";
    o << ',' << (r.end.settled ? "yes" : "no") << ',' << to_string(r.end.last.pattern_class) << ','
      << number_or_empty(r.end.last.class_share) << ",\"" << r.end.reason << "\"\n";
  }
  write_text_atomically(join(p.out_dir, "settle.csv"), o.str());
}

// summary.csv from the panels' rows, in panel_columns. A row written before a
// column existed gets an empty cell there (its panel need not be analysed again
// for it); a row with a column no longer written is refused.
// Each panel of the paper (paper/fig1_expected.csv) beside ours, and the
// verdict: reproduced when it has settled in the paper's class and, for a
// pattern, with the paper's period of the waves (a flat layer has none); the
// report and the paper read it from verdict.csv.
void write_verdicts(const std::string& out_dir) {
  const CsvTable paper = CsvTable::read("paper/fig1_expected.csv");
  const CsvTable ours = CsvTable::read(join(out_dir, "summary.csv"));
  std::ostringstream v;
  v << "# Figure 1: each panel of the paper (paper/fig1_expected.csv) beside ours (summary.csv), "
       "experiments/fig1.cpp\n"
    << "panel,paper,ours,settled,verdict\n";
  int reproduced = 0, judged = 0;
  for (std::size_t p = 0; p < paper.rows(); ++p) {
    const std::string panel = paper.cell(p, "panel");
    const std::string expected = paper.cell(p, "pattern") + " " + paper.cell(p, "period");
    const std::optional<std::size_t> row = ours.find("panel", panel);
    if (!row) {
      v << panel << ',' << expected << ",,,not run\n";
      continue;
    }
    const std::size_t r = *row;
    const bool flat = paper.cell(p, "pattern") == "flat";
    const bool class_ok = ours.cell(r, "pattern") == paper.cell(p, "pattern");
    const bool period_ok = flat || ours.cell(r, "period") == paper.cell(p, "period");
    const bool settled = ours.cell(r, "settled") == "yes";
    std::string verdict = "not settled";
    if (settled && class_ok && period_ok) verdict = "reproduced";
    else if (settled)
      verdict = std::string("differs in ") + (!class_ok ? "class" : "") + (!class_ok && !period_ok ? " and " : "") +
                (!period_ok ? "period" : "");
    judged += settled;
    reproduced += verdict == "reproduced";
    v << panel << ',' << expected << ',' << ours.cell(r, "pattern") << ' ' << ours.cell(r, "period") << ','
      << (settled ? "yes" : "no") << ',' << verdict << '\n';
  }
  write_text_atomically(join(out_dir, "verdict.csv"), v.str());
  std::printf("%d of %d settled panels reproduced (%lld panels)\n", reproduced, judged,
              static_cast<long long>(paper.rows()));
}

int table(const Preset& p) {
  const std::vector<std::string> columns = split_csv_line(panel_columns);
  std::string body, missing;
  for (const std::string& panel : panels) {
    const std::string path = join(p.out_dir, "panel_" + panel + ".row.csv");
    if (!std::filesystem::exists(path)) {
      missing += " " + panel;
      continue;
    }
    const CsvTable row = CsvTable::read(path);
    for (const std::string& c : row.header())
      if (std::find(columns.begin(), columns.end(), c) == columns.end())
        throw std::runtime_error(path + " has the column '" + c + "', no longer written: run `fig1 analyse " + panel +
                                 "` to rewrite it");
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const std::string cell = row.has(columns[k]) ? row.cell(0, columns[k]) : "";
      body += (k ? "," : "") + (cell.find(',') != std::string::npos ? '"' + cell + '"' : cell);
    }
    body += "\n";
  }
  if (body.empty()) throw std::runtime_error("no panel of the " + p.name + " preset has been run yet");
  write_text_atomically(join(p.out_dir, "summary.csv"), std::string(panel_columns) + "\n" + body);
  write_verdicts(p.out_dir);
  write_settle_replays(p);
  std::printf("%s/summary.csv, verdict.csv and settle.csv written%s\n", p.out_dir.c_str(),
              missing.empty() ? "" : ("; panels not yet run:" + missing).c_str());
  return 0;
}

// What the spectrum of a panel's latest fields (panel_PANEL.h5) says: per
// complete cycle, at its field phase of largest contrast, the contrast, wavelength,
// peak power fraction, Q and class; and the radial spectrum of the last
// cycle's field, each shell's mean power over the mean of the resolved shells
// (spectrum.hpp), to stdout and to panel_PANEL.spectrum.csv.
int spectrum(const std::string& panel, const Preset& p) {
  const std::string stem = join(p.out_dir, "panel_" + panel);
  const H5File f = H5File::open_read(stem + ".h5");
  const ShapedArray<float> heights = f.read_dataset<float>("/heights");
  const std::vector<std::int64_t> samples = f.read_dataset<std::int64_t>("/sample").values;
  const auto S = f.read_attribute<std::int64_t>("/", "samples_per_cycle");
  const auto stride = f.read_attribute<std::int64_t>("/", "field_stride");
  const double cell_side = f.read_attribute<double>("/", "cell_side");
  if (heights.shape.size() != 3 || heights.shape[0] != samples.size() || heights.shape[1] != heights.shape[2])
    throw std::runtime_error(stem + ".h5: /heights is not one n x n field per sample");
  const int n = static_cast<int>(heights.shape[1]);
  const std::size_t cells = heights.shape[1] * heights.shape[2];
  const auto field = [&](std::size_t k) {
    HeightField h;
    h.cells_per_side = n;
    h.cell_side = cell_side;
    h.heights.assign(heights.values.begin() + static_cast<std::ptrdiff_t>(k * cells),
                     heights.values.begin() + static_cast<std::ptrdiff_t>((k + 1) * cells));
    return h;
  };
  std::printf("panel %s (%s): each cycle's field of largest contrast\n", panel.c_str(), (stem + ".h5").c_str());
  std::printf("cycle phase contrast_D lambda_D peak_fraction   q2   q4   q6 class\n");
  std::optional<std::size_t> last_best;  // the last complete cycle's field of largest contrast
  for (std::size_t first = 0; first < samples.size();) {
    const std::int64_t cycle = (samples[first] - 1) / S;  // cycle k holds samples kS + 1 .. (k + 1) S
    std::size_t end = first, best = first;
    double best_contrast = -1.0;
    for (; end < samples.size() && (samples[end] - 1) / S == cycle; ++end)
      if (const double c = contrast(field(end)); c > best_contrast) {
        best_contrast = c;
        best = end;
      }
    if (static_cast<std::int64_t>(end - first) < S / stride) {  // a cycle the file holds only part of
      first = end;
      continue;
    }
    const PatternObservables o = measure_pattern(field(best));
    std::printf("%5lld %5lld %10.3f %8.2f %13.3f %.2f %.2f %.2f %s\n", static_cast<long long>(cycle),
                static_cast<long long>((samples[best] % S) / stride), o.contrast,
                o.wavelength.wavelength, o.peak_fraction, o.symmetry.q2, o.symmetry.q4, o.symmetry.q6,
                std::string(to_string(classify_pattern_at(o, n, cell_side))).c_str());
    last_best = best;
    first = end;
  }
  if (!last_best) throw std::runtime_error(stem + ".h5 holds no complete cycle of fields");
  const PowerSpectrum power = power_spectrum(field(*last_best));
  const std::vector<double> shells = radial_average(power);
  double resolved_mean = 0.0;
  for (std::size_t s = kFirstResolvedShell; s < shells.size(); ++s) resolved_mean += shells[s];
  resolved_mean /= static_cast<double>(shells.size() - kFirstResolvedShell);
  std::ostringstream csv;
  csv << "# panel " << panel << ": radial spectrum of the last cycle's field of largest contrast; power is each "
      << "shell's mean over the mean of shells " << kFirstResolvedShell << " .. " << shells.size() - 1 << "\n"
      << "shell,wavenumber,wavelength,relative_power\n";
  std::printf("radial spectrum of the last of these (shell: mean power / mean over the resolved shells)\n");
  for (std::size_t s = 0; s < shells.size(); ++s) {
    const double k = static_cast<double>(s) * power.bin_spacing(), relative = shells[s] / resolved_mean;
    csv << s << ',' << k << ',' << (s ? 2.0 * std::numbers::pi / k : std::numeric_limits<double>::infinity()) << ','
        << relative << '\n';
    if (s < 16) std::printf("%zu:%.2f%s", s, relative, s + 1 < 16 ? " " : "\n");
  }
  write_text_atomically(stem + ".spectrum.csv", csv.str());
  std::printf("%s.spectrum.csv written\n", stem.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fig1: the Figure 1 scenes of Bizon et al. (1998), each until settled"};
  app.require_subcommand(1);
  std::string preset_name = "paper", panel, root = "data";
  std::optional<std::uint64_t> seed;
  // What every command on one panel takes: the panel, the preset and a replica's seed.
  const auto add_panel_options = [&](CLI::App* command) {
    command->add_option("panel", panel, "a, b, c (c and d), e, f, g or h")->required()->check(CLI::IsMember(panels));
    command->add_option("--preset", preset_name, "paper, quick or shallow")->check(CLI::IsMember({"paper", "quick", "shallow"}));
    command->add_option("--seed", seed, "a replica from another initial condition: the scene's seed replaced by this");
    command->add_option("--root", root, "the data tree (default data; make all writes its own)");
  };
  auto* run_cmd = app.add_subcommand("run", "run (or resume) one panel until it settles or reaches its cycle cap");
  add_panel_options(run_cmd);
  std::int64_t run_on_to = 0;
  run_cmd->add_option("--run-on-to", run_on_to, "once settled, run on to this many cycles (at most the cap): "
                                               "does the state stay?")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000}));
  auto* analyse_cmd = app.add_subcommand("analyse", "write one panel's outputs from its latest checkpoint, without running it");
  add_panel_options(analyse_cmd);
  auto* spectrum_cmd = app.add_subcommand("spectrum", "the spectrum of one panel's latest fields (panel_PANEL.h5)");
  add_panel_options(spectrum_cmd);
  auto* settle_cmd = app.add_subcommand("settle", "this build's settle rule on one panel's recorded history");
  add_panel_options(settle_cmd);
  bool rewrite = false;
  settle_cmd->add_flag("--rewrite", rewrite,
                       "rewrite the row's class share where this rule changes it alone, from its committed states");
  auto* table_cmd = app.add_subcommand("table", "write summary.csv from the panels run so far");
  table_cmd->add_option("--preset", preset_name, "paper, quick or shallow")->check(CLI::IsMember({"paper", "quick", "shallow"}));
  table_cmd->add_option("--root", root, "the data tree (default data)");
  CLI11_PARSE(app, argc, argv);
  try {
    const Preset p = preset(preset_name, root);
    std::filesystem::create_directories(p.out_dir);
    if (*table_cmd) return table(p);
    if (*spectrum_cmd) return spectrum(run_name(panel, seed), p);
    std::string command = "fig1";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    if (*settle_cmd) return settle(panel, run_name(panel, seed), p, rewrite, command);
    return run_panel(panel, p, command, !*analyse_cmd, run_on_to, seed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fig1: %s\n", e.what());
    return 2;
  }
}
