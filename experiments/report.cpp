// report: the reproduction report, every number read from data/ (never typed).
//
//   report [--preset paper|quick]
//
// paper: writes paper/report.md from data/fig1, data/fig4, data/regularisation
// and data/bench; quick: writes data/quick/report.md from data/quick/fig1 and
// data/quick/fig4 (the paper's scenes for their first cycles) beside data/fig1
// and data/cost_error, with data/quick/one_ball and data/fig2's committed verdicts.
// The paper's statements come from paper/fig1_expected.csv
// (Figure 1) and from the text (t_d = t_g = T/2). A missing input is reported
// as not run, not an error. The verdict rules are stated in the report.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "model/engine/scene.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/claims.hpp"
#include "model/run/sweep.hpp"

using namespace granular;

namespace {

constexpr double kTimingTolerance = 0.05;  // in T: 3 samples of 64 per cycle, and the contact gap's spread

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A table's number rounded to `digits`, or a dash where it was not measured (empty).
std::string number_or_dash(const CsvTable& t, std::size_t row, const std::string& column, int digits) {
  return t.cell(row, column).empty() ? std::string("—") : fixed(t.number(row, column), digits);
}

// Replicas of panels from other initial conditions (`fig1 run PANEL --seed N`),
// each from its panel_PANEL-seedN.row.csv, beside the panels they repeat.
void replicas(std::ostream& md, const std::string& dir) {
  std::vector<std::string> rows;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("panel_") && name.find("-seed") != std::string::npos && name.ends_with(".row.csv"))
      rows.push_back(entry.path().string());
  }
  if (rows.empty()) return;
  std::sort(rows.begin(), rows.end());
  md << "Replicas from other initial conditions (`build/experiments/fig1 run PANEL --seed N`; the same scene "
        "with its seed replaced), from `"
     << dir << "/panel_PANEL-seedN.row.csv`:\n\n"
     << "| replica | seed | ours | waves (C1, C2, C4) | λ* | Q2, Q4, Q6 | contrast (D) | cycles | wall (s/cycle) "
        "| state |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& path : rows) {
    const CsvTable t = CsvTable::read(path);
    const auto num = [&](const std::string& c, int d) { return number_or_dash(t, 0, c, d); };
    md << "| " << t.cell(0, "panel") << " | " << t.cell(0, "seed") << " | " << t.cell(0, "pattern") << " | "
       << t.cell(0, "period") << " (" << num("c1", 2) << ", " << num("c2", 2) << ", " << num("c4", 2) << ") | "
       << num("lambda_star", 2) << " | " << num("q2", 2) << ", " << num("q4", 2) << ", " << num("q6", 2) << " | "
       << num("contrast", 2) << " | " << t.cell(0, "cycles") << " | " << num("wall_s_per_cycle", 1) << " | "
       << (t.cell(0, "settled") == "yes" ? "settled" : "not settled") << " (" << t.cell(0, "settle_reason") << ") |\n";
  }
  md << "\n";
}

// The runs whose state first settled, by this build's rule at the run's checks,
// before the end of the run or in another state than at its end (settle.csv,
// fig1 table): a settled window near a transition can be an episode.
void settle_replays(std::ostream& md, const std::string& dir) {
  const std::string file = dir + "/settle.csv";
  if (!std::filesystem::exists(file)) return;
  const CsvTable t = CsvTable::read(file);
  std::string lines;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::string first = t.cell(r, "first_settled_cycle");
    if (first.empty() || (first == t.cell(r, "cycles") && t.cell(r, "end_settled") == "yes")) continue;
    lines += "- " + t.cell(r, "panel") + ": settled first after " + first + " cycles, in " +
             t.cell(r, "first_settled_class") + " (" + fixed(100.0 * t.number(r, "first_settled_share"), 0) +
             " % of its flight phase's cycles); after all " + t.cell(r, "cycles") + " cycles " +
             (t.cell(r, "end_settled") == "yes" ? "settled" : "not settled") + ", " + t.cell(r, "end_class") + " (" +
             t.cell(r, "end_reason") + ")\n";
  }
  if (lines.empty()) return;
  md << "This build's settle rule replayed on each run's committed cycle states at the run's checks (`" << file
     << "`, `fig1 settle PANEL`), where a run settled before its end or in another state than at its end:\n\n"
     << lines << "\n";
}

void figure1(std::ostream& md, const std::string& dir, const std::string& figure) {
  md << "## Figure 1: the patterns\n\n";
  const std::string summary = dir + "/summary.csv";
  if (!std::filesystem::exists(summary)) {
    md << "Not run yet (`" << summary << "` is missing).\n\n";
    return;
  }
  const CsvTable ours = CsvTable::read(summary);
  const CsvTable paper = CsvTable::read("paper/fig1_expected.csv");
  md << "From `" << summary << "` (`experiments/fig1`); the paper's states from `paper/fig1_expected.csv`. "
     << "A panel is *reproduced* when it has settled (docs/figures.md, \"When a scene has settled\") in the paper's "
     << "class and, for a pattern, with the paper's period of the waves (the correlations of same-phase fields); "
     << "a flat layer has no waves, so there only the class is judged and the layer's flight is shown.\n\n"
     << "| panel | Γ | f* | paper | ours | waves (C1, C2, C4) | layer's landings repeat every | λ* | Q2, Q4, Q6 "
        "| contrast (D) | cycles | wall (s/cycle, total h) | collisions per sphere per cycle | verdict |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const CsvTable verdicts = CsvTable::read(dir + "/verdict.csv");  // fig1 table's verdicts (experiments/fig1.cpp)
  std::map<std::string, std::string> verdict_of;
  for (std::size_t r = 0; r < verdicts.rows(); ++r) verdict_of[verdicts.cell(r, "panel")] = verdicts.cell(r, "verdict");
  int reproduced = 0, judged = 0;
  for (std::size_t p = 0; p < paper.rows(); ++p) {
    const std::string panel = paper.cell(p, "panel");
    const std::string expected = paper.cell(p, "pattern") + ", " + paper.cell(p, "period");
    const std::optional<std::size_t> row = ours.find("panel", panel);
    if (!row) {
      md << "| " << panel << " | " << paper.cell(p, "gamma") << " | " << paper.cell(p, "f_star") << " | " << expected
         << " | not run | | | | | | | | | |\n";
      continue;
    }
    const std::size_t r = *row;
    const std::string pattern = ours.cell(r, "pattern"), period = ours.cell(r, "period");
    const std::string given = verdict_of[panel];
    const bool settled = ours.cell(r, "settled") == "yes";
    std::string verdict = given == "reproduced" ? "**reproduced**" : given;
    if (!settled) verdict = "not settled (" + ours.cell(r, "settle_reason") + ")";
    if (settled) ++judged;
    if (given == "reproduced") ++reproduced;
    const std::string landing = ours.cell(r, "layer_flight_period") == "f"     ? "cycle"
                                : ours.cell(r, "layer_flight_period") == "f/2" ? "2 cycles"
                                : ours.cell(r, "layer_flight_period") == "f/4" ? "4 cycles"
                                                                                : "?";
    const auto num = [&](const std::string& c, int d) { return number_or_dash(ours, r, c, d); };
    md << "| " << panel << " | " << ours.cell(r, "gamma") << " | " << ours.cell(r, "f_star") << " | " << expected
       << " | " << pattern << " | " << period << " (" << num("c1", 2) << ", " << num("c2", 2) << ", " << num("c4", 2)
       << ") | " << landing << " | " << num("lambda_star", 2) << " | " << num("q2", 2) << ", " << num("q4", 2) << ", "
       << num("q6", 2) << " | " << num("contrast", 2) << " | " << ours.cell(r, "cycles") << " | "
       << num("wall_s_per_cycle", 1) << ", " << fixed(ours.number(r, "wall_s") / 3600.0, 1) << " | "
       << num("collisions_per_particle_per_cycle", 0) << " | " << verdict << " |\n";
  }
  md << "\n" << reproduced << " of " << judged << " settled panels reproduced; " << paper.rows() - judged
     << " not settled or not run. Commit and machine of each panel: the `commit` and `machine` columns of `"
     << summary << "`, and `" << dir << "/panel_*.provenance` (one line per session).\n\n"
     << "![Figure 1](" << figure << ")\n\n";
  settle_replays(md, dir);
  replicas(md, dir);

  // The hard cases at scale (docs/testing.md): the deepest overlap of
  // every run and what its regularisations did, over all its cycles.
  if (!ours.has("deepest_overlap")) return;  // a summary written before these columns
  md << "Robustness over each whole run (from the checkpoint's diagnostics; the bound is 1e-9 D, as in the hard-case "
        "tests of docs/testing.md):\n\n"
     << "| panel | cycles | deepest overlap at a contact (D) | recorded per cycle from cycle | deepest since (D) "
        "| rebound-floor kicks | contacts made elastic (TC) |\n"
     << "|---|---|---|---|---|---|---|\n";
  const bool per_cycle = ours.has("deepest_overlap_recorded");
  const auto cell_or_dash = [&](std::size_t r, const char* column) {
    return per_cycle && !ours.cell(r, column).empty() ? ours.cell(r, column) : std::string("—");
  };
  double deepest = 0.0;
  std::optional<double> deepest_recorded;  // over the panels that recorded it per cycle
  for (std::size_t r = 0; r < ours.rows(); ++r) {
    deepest = std::max(deepest, ours.number(r, "deepest_overlap"));
    if (per_cycle && !ours.cell(r, "deepest_overlap_recorded").empty())
      deepest_recorded = std::max(deepest_recorded.value_or(0.0), ours.number(r, "deepest_overlap_recorded"));
    md << "| " << ours.cell(r, "panel") << " | " << ours.cell(r, "cycles") << " | " << ours.cell(r, "deepest_overlap")
       << " | " << cell_or_dash(r, "overlap_recorded_from") << " | " << cell_or_dash(r, "deepest_overlap_recorded")
       << " | " << ours.cell(r, "floor_kicks") << " | " << ours.cell(r, "tc_elastic") << " |\n";
  }
  const auto verdict = [](double d) { return d <= 1e-9 ? ", within the bound" : ", **beyond the bound**"; };
  md << "\nDeepest of all, over whole runs: " << deepest << " D" << verdict(deepest);
  if (deepest_recorded)
    md << "; over the cycles recorded per cycle: " << *deepest_recorded << " D" << verdict(*deepest_recorded);
  md << ". Per-cycle values: the `deepest_overlap` column of `" << dir << "/runs/PANEL/cycles.csv`.\n\n";
}

// Panel -> "squares, f/2, settled" (or "..., not settled") from a summary.csv; empty if it is absent.
std::map<std::string, std::string> panel_states(const std::string& summary) {
  std::map<std::string, std::string> states;
  if (!std::filesystem::exists(summary)) return states;
  const CsvTable t = CsvTable::read(summary);
  for (std::size_t r = 0; r < t.rows(); ++r)
    states[t.cell(r, "panel")] = t.cell(r, "pattern") + ", " + t.cell(r, "period") +
                                 (t.cell(r, "settled") == "yes" ? ", settled" : ", not settled");
  return states;
}

void figure4(std::ostream& md, const std::string& dir, const std::string& fig1_dir, const std::string& figure) {
  md << "## Figure 4 and the growth/decay split t_g = t_d = T/2\n\n";
  const std::string path = dir + "/tgtd.csv";
  if (!std::filesystem::exists(path)) {
    md << "Not run yet (`" << path << "` is missing).\n\n";
    return;
  }
  const CsvTable t = CsvTable::read(path);
  std::map<std::string, std::string> state = panel_states(fig1_dir + "/summary.csv");
  md << "From `" << path << "` (`experiments/fig4`, collisions and apogees by the rule of "
     << "`model/observe/layer_flight.hpp`). The paper: t_d = t_g = T/2 for the squares (a) and stripes (b), and the "
     << "apogee centred between collisions 2T apart for f/4 (g). *Consistent* means both within " << kTimingTolerance
     << " T of the paper's value (three samples of 64 per cycle; the contact gap δ of the rule moves t_d by about "
     << "as much, shown in a column). The timing is only the paper's claim for a panel in the paper's state, so "
     << "each row also shows the state its Figure 1 run was in.\n\n"
     << "| panel | state (Figure 1 run) | flights | t_d / T | t_g / T | periods between collisions | paper "
        "| t_d / T at δ = 0.01, 0.1 D | verdict |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (t.cell(r, "td_over_T").empty()) {
      md << "| " << t.cell(r, "panel") << " | " << state[t.cell(r, "panel")] << " | 0 | | | | | | no complete flight |\n";
      continue;
    }
    const double td = t.number(r, "td_over_T"), tg = t.number(r, "tg_over_T");
    const double ptd = t.number(r, "paper_td_over_T"), ptg = t.number(r, "paper_tg_over_T");
    const bool ok = std::abs(td - ptd) <= kTimingTolerance && std::abs(tg - ptg) <= kTimingTolerance;
    md << "| " << t.cell(r, "panel") << " | " << state[t.cell(r, "panel")] << " | "
       << t.cell(r, "flights") << " | " << fixed(td, 3) << " ± "
       << fixed(t.number(r, "td_std"), 3) << " | " << fixed(tg, 3) << " ± " << fixed(t.number(r, "tg_std"), 3)
       << " | " << fixed(t.number(r, "periods_between_collisions"), 2) << " | " << fixed(ptd, 2) << ", "
       << fixed(ptg, 2) << " | " << t.cell(r, "td_over_T_contact_gap_0.01") << ", "
       << t.cell(r, "td_over_T_contact_gap_0.1") << " | " << (ok ? "**consistent**" : "differs") << " |\n";
  }
  md << "\n![Figure 4](" << figure << ")\n\n";
}

void embedded(std::ostream& md, const std::string& title, const std::string& path, const std::string& what) {
  md << "## " << title << "\n\n";
  if (!std::filesystem::exists(path)) {
    md << "Not run yet (`" << path << "` is missing).\n\n";
    return;
  }
  md << what << " `" << path << "`:\n\n```\n" << file_text(path) << "```\n\n";
}

// Items as prose lists them: "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t k = 0; k < items.size(); ++k) text += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return text;
}

// The caps the recorded points ran with, where they differ from the sweep's
// present one (a cap changed after some points ran): " (its recorded points
// ran with caps of 150 and 300)", or nothing.
std::string recorded_caps(const Sweep& s, const std::string& summary) {
  if (!std::filesystem::exists(summary)) return "";
  const CsvTable t = CsvTable::read(summary);
  if (!t.has("cap")) return "";
  std::set<long long> caps;
  for (std::size_t r = 0; r < t.rows(); ++r) caps.insert(std::llround(t.number(r, "cap")));
  if (caps.empty() || (caps.size() == 1 && *caps.begin() == s.points.front().scene.cycles)) return "";
  std::vector<std::string> list;
  for (const long long cap : caps) list.push_back(std::to_string(cap));
  return " (its recorded points ran with caps of " + listed(list) + ")";
}

// The engine's speed on Figure 1 scene (b) (make bench-b's table) against the
// target, with the commit the table was taken at.
void speed(std::ostream& md, const std::string& path) {
  constexpr double kTargetSecondsPerCycle = 7.0;
  embedded(md, "Speed", path,
           "Figure 1 scene (b) at full size after a warm-up (`make bench-b`); the target is at most " +
               fixed(kTargetSecondsPerCycle, 0) + " s per cycle,");
  if (!std::filesystem::exists(path)) return;
  std::istringstream in(file_text(path));
  std::string line, commit;
  double seconds = NAN;
  while (std::getline(in, line)) {
    if (line.starts_with("s/cycle: ")) seconds = std::strtod(line.c_str() + 9, nullptr);
    if (const auto at = line.find("commit "); commit.empty() && at != std::string::npos)
      commit = line.substr(at + 7, line.find(',', at) - at - 7);
  }
  if (std::isnan(seconds)) return;
  md << "Measured " << fixed(seconds, 2) << " s per cycle" << (commit.empty() ? "" : " at commit `" + commit + "`")
     << " against the target's " << fixed(kTargetSecondsPerCycle, 0) << ": **"
     << (seconds <= kTargetSecondsPerCycle ? "met" : "not met") << "**.\n\n";
}

// What a sweep file runs, read from it (never typed): each [[points]] group
// with its keys' values (numbers in increasing order, so that values added
// later land among the others) and its seeds, ramps as their sequence of
// steps, and the base scene's drive, depth and box where they are not varied.
std::string sweep_points(const std::string& sweep_file, const std::string& summary) {
  const Sweep s = load_sweep(sweep_file, "paper");
  const auto number_of = [](const std::string& text) {  // NaN for a string or a boolean
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    return !text.empty() && *end == '\0' ? x : NAN;
  };
  // Each [[points]] group apart (a group is the product of its lists), with its seeds.
  std::vector<std::string> groups;
  int last_group = -1;
  for (const SweepPoint& pt : s.points) last_group = std::max(last_group, pt.group);
  for (int g = 0; g <= last_group; ++g) {
    std::vector<std::string> keys;                             // in order of first appearance
    std::map<std::string, std::vector<std::string>> values;  // distinct
    std::set<std::uint64_t> seeds;
    for (const SweepPoint& pt : s.points) {
      if (pt.group != g) continue;
      seeds.insert(pt.scene.seed);
      for (const auto& [key, value] : pt.values) {
        if (!values.count(key)) keys.push_back(key);
        auto& v = values[key];
        if (std::find(v.begin(), v.end(), value) == v.end()) v.push_back(value);
      }
    }
    if (seeds.empty()) continue;
    std::string text;
    for (const std::string& key : keys) {
      auto& v = values[key];
      if (std::none_of(v.begin(), v.end(), [&](const std::string& x) { return std::isnan(number_of(x)); }))
        std::sort(v.begin(), v.end(), [&](const std::string& a, const std::string& b) { return number_of(a) < number_of(b); });
      text += "`" + key + "` ";
      for (std::size_t k = 0; k < v.size(); ++k) text += (k ? ", " : "") + v[k];
      text += "; ";
    }
    text += seeds.size() == 1 ? "seed " : "seeds ";
    std::size_t k = 0;
    for (const std::uint64_t seed : seeds) text += (k++ ? ", " : "") + std::to_string(seed);
    groups.push_back(text);
  }
  std::ostringstream text;
  text << "Its points (`" << sweep_file << "`, " << s.points.size() << " in all): ";
  for (std::size_t g = 0; g < groups.size(); ++g)
    text << (g == 0 ? "" : "; and ") << (groups.size() > 1 ? "(" + std::to_string(g + 1) + ") " : "") << groups[g];
  if (!groups.empty()) text << "; ";
  // Each ramp: what it holds fixed, and the steps of the key it changes, in order.
  for (const SweepPoint& pt : s.points) {
    if (!pt.continues_from.empty()) continue;
    std::vector<const SweepPoint*> chain{&pt};
    for (bool more = true; more;) {
      more = false;
      for (const SweepPoint& next : s.points)
        if (next.continues_from == chain.back()->name) chain.push_back(&next), more = true;
    }
    if (chain.size() < 2) continue;
    std::string held, ramped;
    for (std::size_t i = 0; i < chain[0]->values.size(); ++i) {
      const auto& [key, value] = chain[0]->values[i];
      if (value != chain[1]->values[i].second) {
        ramped = "`" + key + "` through";
        for (const SweepPoint* step : chain) ramped += " " + step->values[i].second;
      } else if (key != "initial.seed") {
        held += (held.empty() ? "" : ", ") + ("`" + key + "` " + value);
      }
    }
    text << "a ramp " << (held.empty() ? "" : "at " + held + " ") << "steps " << ramped << "; ";
  }
  if (std::any_of(s.points.begin(), s.points.end(), [](const SweepPoint& p) { return !p.continues_from.empty(); }))
    text << "each step begins from the final state of the one before; ";
  // The scene of the first point that sets none of `keys`, where the base
  // scene's value holds; "elsewhere" when other points set them.
  const auto left_to_base = [&](std::initializer_list<const char*> keys) -> const Scene* {
    for (const SweepPoint& p : s.points)
      if (std::none_of(keys.begin(), keys.end(), [&](const char* key) {
            return std::any_of(p.values.begin(), p.values.end(), [&](const auto& kv) { return kv.first == key; });
          }))
        return &p.scene;
    return nullptr;
  };
  std::set<std::string> varied;  // the keys some point sets
  for (const SweepPoint& p : s.points)
    for (const auto& kv : p.values) varied.insert(kv.first);
  const auto elsewhere = [&](std::initializer_list<const char*> keys) {
    return std::any_of(keys.begin(), keys.end(), [&](const char* key) { return varied.count(key) > 0; })
               ? std::string(" elsewhere")
               : std::string();
  };
  std::vector<std::string> sets;
  if (const Scene* b = left_to_base({"drive.gamma"}))
    sets.push_back("Γ = " + number_or_empty(b->gamma) + elsewhere({"drive.gamma"}));
  if (const Scene* b = left_to_base({"drive.f_star"}))
    sets.push_back("f* = " + number_or_empty(b->f_star) + elsewhere({"drive.f_star"}));
  if (const Scene* b = left_to_base({"layer.depth", "layer.particles"}))
    sets.push_back("N = " + fixed(b->depth(), 2) + elsewhere({"layer.depth", "layer.particles"}));
  if (const Scene* b = left_to_base({"layer.box"}))
    sets.push_back("L = " + number_or_empty(b->box) + " D" + elsewhere({"layer.box"}));
  sets.push_back("a cap of " + std::to_string(s.points.front().scene.cycles) + " cycles" + recorded_caps(s, summary));
  text << "the base scene sets " << listed(sets) << ".";
  return text.str();
}

// A claim's verdict.csv (statement, paper, ours, uncertainty, tolerance,
// verdict, ..., cost_core_hours) as a table, with the make target that rewrites
// it and, for a sweep, what the sweep file runs.
void verdicts(std::ostream& md, const std::string& title, const std::string& dir, const std::string& what,
              const std::string& sweep_file = "") {
  md << "## " << title << "\n\n"
     << what << (sweep_file.empty() ? "" : " " + sweep_points(sweep_file, dir + "/summary.csv")) << "\n\n";
  const std::string path = dir + "/verdict.csv";
  if (!std::filesystem::exists(path)) {
    md << "Not run yet (`" << path << "` is missing).\n\n";
    return;
  }
  const CsvTable t = CsvTable::read(path);
  const std::string summary = dir + "/summary.csv";
  const std::size_t rows = std::filesystem::exists(summary) ? CsvTable::read(summary).rows() : 0;
  std::string recorded =
      std::to_string(rows) + (rows == 1 ? " recorded point in `" : " recorded points in `") + summary + "`";
  // A claim that draws another's steps beside its own (the phase diagram's diagram.csv, column claim).
  const std::string drawn = dir + "/diagram.csv";
  if (std::filesystem::exists(drawn)) {
    const CsvTable d = CsvTable::read(drawn);
    const std::string own = std::filesystem::path(dir).filename().string();
    std::map<std::string, int> borrowed;
    for (std::size_t r = 0; d.has("claim") && r < d.rows(); ++r)
      if (d.cell(r, "claim") != own) ++borrowed[d.cell(r, "claim")];
    for (const auto& [claim, steps] : borrowed)
      recorded += ", and " + count_of(steps, "step") + " of " + claim + "'s in `" + drawn + "`";
  }
  if (t.rows() == 0) {
    md << "`" << path << "` judges no statement yet (" << recorded << ").\n\n";
    return;
  }
  md << "From `" << path << "` (" << recorded << "):\n\n"
     << "| statement | paper | ours | uncertainty | tolerance | verdict | cost (core-hours) |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.rows(); ++r)
    md << "| " << t.cell(r, "statement") << " | " << t.cell(r, "paper") << " | " << t.cell(r, "ours") << " | "
       << t.cell(r, "uncertainty") << " | " << t.cell(r, "tolerance") << " | **" << t.cell(r, "verdict") << "** | "
       << number_or_dash(t, r, "cost_core_hours", 3) << " |\n";
  md << "\n";
}

// Every claim of the registry (configs/claims.csv) in its order: what it runs,
// the make targets that rewrite it, its verdicts and its figure, if it has one.
void claims(std::ostream& md, const std::string& root, const std::string& figures) {
  const CsvTable registry = CsvTable::read(kClaimsFile);
  for (std::size_t r = 0; r < registry.rows(); ++r) {
    const std::string& claim = registry.cell(r, "claim");
    const std::string& target = registry.cell(r, "target");
    const std::string& sweep = registry.cell(r, "sweep");
    const std::string& figure = registry.cell(r, "figure");
    const std::string make = sweep.empty() ? " `make " + target + "` recomputes it from those points."
                                           : " `make " + target + "` reprints it from the recorded points, `make " +
                                                 target + "-run` runs those not yet recorded.";
    verdicts(md, registry.cell(r, "title"), root + "/" + claim, registry.cell(r, "what") + make, sweep);
    if (!figure.empty()) md << "![" << registry.cell(r, "title") << "](" << figures << figure << ".png)\n\n";
  }
}

// The one-ball model's transition claims (DIR/summary.csv: data/one_ball from make one-ball, or the quick preset's).
void one_ball(std::ostream& md, const std::string& dir) {
  md << "## The transitions on the one-ball model\n\n";
  const std::string path = dir + "/summary.csv";
  if (!std::filesystem::exists(path)) {
    md << "Not run yet (`" << path << "` is missing).\n\n";
    return;
  }
  const CsvTable t = CsvTable::read(path);
  md << "A completely inelastic ball on the plate (`model/theory/one_ball.hpp`; `make one-ball`), from `" << path
     << "`; the rows marked decides give the claim's verdict, the others stand beside them:\n\n"
     << "| claim | quantity | unit | paper | model | difference | tolerance | verdict | decides | cost (ms) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.rows(); ++r)
    md << "| " << t.cell(r, "claim") << " | " << t.cell(r, "quantity") << " | "
       << (t.cell(r, "unit") == "1" ? "—" : t.cell(r, "unit")) << " | " << number_or_dash(t, r, "paper_value", 4)
       << " | " << number_or_dash(t, r, "model_value", 4) << " | " << number_or_dash(t, r, "difference", 4) << " | "
       << number_or_dash(t, r, "tolerance", 3) << " | **" << t.cell(r, "verdict") << "** | " << t.cell(r, "decides")
       << " | " << number_or_dash(t, r, "wall_ms", 3) << " |\n";
  md << "\n";
}

// The layer bottom's flights of the same panels at the two depths (fig4's
// tgtd.csv of data/shallow/fig4 and data/fig4): the paper's mechanism has a
// flat layer's t_d above its t_g, and a layer that flies as one inelastic body
// landing every other cycle at Gamma = 6.
void shallow_flights(std::ostream& md, const std::string& root) {
  const std::string path = root + "/shallow/fig4/tgtd.csv", full = root + "/fig4/tgtd.csv";
  if (!std::filesystem::exists(path) || !std::filesystem::exists(full)) return;
  const CsvTable s = CsvTable::read(path), f = CsvTable::read(full);
  md << "The layer bottom's flights in the same runs (`fig4 --preset shallow`, from `" << path << "`, beside `"
     << full << "`): t_d from a landing to the apogee and t_g from the apogee to the next landing, in drive periods, "
     << "mean ± standard deviation over the traced flights, and the drive periods between landings. The paper's "
     << "mechanism has t_d > t_g in a flat layer and t_d = t_g in a patterned one:\n\n"
     << "| panel | Γ | shallow: t_d/T | t_g/T | periods between landings | paper scale: t_d/T | t_g/T | periods "
        "between landings |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  const auto flight = [](const CsvTable& t, std::size_t r) {  // a panel with no whole flight has empty cells
    return number_or_dash(t, r, "td_over_T", 3) + " ± " + number_or_dash(t, r, "td_std", 3) + " | " +
           number_or_dash(t, r, "tg_over_T", 3) + " ± " + number_or_dash(t, r, "tg_std", 3) + " | " +
           number_or_dash(t, r, "periods_between_collisions", 2);
  };
  for (std::size_t r = 0; r < s.rows(); ++r) {
    md << "| " << s.cell(r, "panel") << " | " << fixed(s.number(r, "gamma"), 2) << " | " << flight(s, r) << " | ";
    const std::optional<std::size_t> k = f.find("panel", s.cell(r, "panel"));
    md << (k ? flight(f, *k) : std::string("— | — | —")) << " |\n";
  }
  md << "\n";
  // The mechanism's first half on the shallow runs: their flat panels that land every cycle.
  const std::string classes = root + "/shallow/fig1/summary.csv";
  if (!std::filesystem::exists(classes)) return;
  const CsvTable c = CsvTable::read(classes);
  int flat = 0, longer = 0;
  std::vector<std::string> against;  // the flat panels with t_d <= t_g
  for (std::size_t r = 0; r < s.rows(); ++r) {
    const std::optional<std::size_t> k = c.find("panel", s.cell(r, "panel"));
    if (!k || c.cell(*k, "pattern") != "flat" || s.cell(r, "td_over_T").empty() || s.cell(r, "tg_over_T").empty() ||
        std::abs(s.number(r, "periods_between_collisions") - 1.0) > 0.25)
      continue;  // not flat, or no whole flight
    ++flat;
    if (s.number(r, "td_over_T") > s.number(r, "tg_over_T")) ++longer;
    else against.push_back(s.cell(r, "panel"));
  }
  if (flat == 0) return;
  md << "Of the shallow runs' flat panels that land every cycle, " << longer << " of " << flat
     << " have t_d > t_g, which the mechanism asks of a flat layer";
  md << (against.empty() ? ""
                         : "; in " + listed(against) +
                               " the bottom takes longer from its apogee to the landing than from the landing to it")
     << ".\n\n";
}

// The paper's scaling tried as a cheap stand-in: Figure 1's drives at half the
// depth in a quarter of the box (data/shallow/fig1), beside the paper-scale panels.
void shallow(std::ostream& md, const std::string& root) {
  md << "## The paper's scaling at half the depth\n\n";
  const std::string path = root + "/shallow/fig1/summary.csv", full = root + "/fig1/summary.csv";
  if (!std::filesystem::exists(path) || !std::filesystem::exists(full)) {
    md << "Not run yet (`" << path << "` or `" << full << "` is missing).\n\n";
    return;
  }
  const CsvTable s = CsvTable::read(path), f = CsvTable::read(full);
  Scene shallow_scene;  // its depth from the rows' particles and box
  shallow_scene.particles = s.rows() ? static_cast<std::int64_t>(s.number(0, "particles")) : 0;
  shallow_scene.box = s.rows() ? s.number(0, "box") : 0.0;
  md << "Figure 1's (Gamma, f*) at N = " << fixed(shallow_scene.depth(), 2) << " in L = " << number_or_empty(shallow_scene.box)
     << " D (" << shallow_scene.particles << " spheres; `fig1 run PANEL --preset shallow`), from `"
     << path << "`, beside the paper-scale panels of `" << full << "`. The class is kept where both runs settled and agree:\n\n"
     << "| panel | shallow: class | λ* | cycles | s/cycle | paper scale: class | λ* | s/cycle | class kept |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < s.rows(); ++r) {
    const std::optional<std::size_t> row = f.find("panel", s.cell(r, "panel"));
    const std::string cls = s.cell(r, "pattern") + (s.cell(r, "settled") == "yes" ? "" : " (not settled)");
    md << "| " << s.cell(r, "panel") << " | " << cls << " | " << number_or_dash(s, r, "lambda_star", 2) << " | "
       << s.cell(r, "cycles") << " | " << number_or_dash(s, r, "wall_s_per_cycle", 2) << " | ";
    if (!row) {
      md << "— | — | — | — |\n";
      continue;
    }
    const std::size_t k = *row;
    const bool kept = s.cell(r, "settled") == "yes" && f.cell(k, "settled") == "yes" &&
                      s.cell(r, "pattern") == f.cell(k, "pattern");
    md << f.cell(k, "pattern") << (f.cell(k, "settled") == "yes" ? "" : " (not settled)") << " | "
       << number_or_dash(f, k, "lambda_star", 2) << " | " << number_or_dash(f, k, "wall_s_per_cycle", 1) << " | "
       << (kept ? "yes" : "no") << " |\n";
  }
  md << "\n";
  shallow_flights(md, root);
}

// The quick preset's Figure 1: the paper's own scenes for their first cycles
// (configs/quick), each beside the settled paper-scale run of the same scene
// (data/fig1) and the paper. Judged is what a dozen cycles can give: the
// wavelength, within kQuickLambdaTolerance of the settled run's, and the period
// of the waves; the class, which takes hundreds of cycles, is shown beside the
// cycles and core-hours the settled run needed for it (data/cost_error).
constexpr double kQuickLambdaTolerance = 0.05;  // the tolerance of data/cost_error/converged.csv

void quick_figure1(std::ostream& md, const std::string& root, const std::string& figure) {
  md << "## Figure 1 at paper scale, the first cycles\n\n";
  const std::string quick = root + "/quick/fig1/summary.csv", full = root + "/fig1/summary.csv";
  const std::string converged = root + "/cost_error/converged.csv";
  if (!std::filesystem::exists(quick) || !std::filesystem::exists(full)) {
    md << "Not run yet (`" << quick << "` or `" << full << "` is missing).\n\n";
    return;
  }
  const CsvTable q = CsvTable::read(quick), f = CsvTable::read(full), paper = CsvTable::read("paper/fig1_expected.csv");
  std::map<std::string, std::string> class_cost;  // panel -> "K cycles, H core-hours" (window 20)
  if (std::filesystem::exists(converged)) {
    const CsvTable c = CsvTable::read(converged);
    for (std::size_t r = 0; r < c.rows(); ++r)
      if (c.cell(r, "window") == "20" && !c.cell(r, "class_cycles").empty())
        class_cost[c.cell(r, "panel")] = c.cell(r, "class_cycles") + " cycles, " +
                                         fixed(c.number(r, "class_core_hours"), 1) + " core-hours";
  }
  const std::string size = q.rows() ? "P = " + q.cell(0, "particles") + ", L = " + q.cell(0, "box") + " D; " : "";
  md << "The paper's scenes (" << size << "`configs/quick/`) from the fresh layer for their first cycles "
        "(`fig1 run PANEL --preset quick`), from `" << quick << "`, beside the settled paper-scale run of the same "
        "scene and seed (`" << full << "`) and the paper (`paper/fig1_expected.csv`). A wavelength *agrees* when "
        "λ* is within " << fixed(100.0 * kQuickLambdaTolerance, 0) << " % of the settled run's; the class is shown, "
        "not judged (it settles only after the cycles in the last column).\n\n"
     << "| panel | Γ | f* | paper | settled run: class, waves, λ* | first cycles: class, waves, λ* | λ* difference "
        "| wavelength | cycles, wall (s) | the class took |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  int agree = 0, judged = 0;
  for (std::size_t r = 0; r < q.rows(); ++r) {
    const std::string panel = q.cell(r, "panel");
    const std::optional<std::size_t> k = f.find("panel", panel), p = paper.find("panel", panel);
    const std::string expected = p ? paper.cell(*p, "pattern") + ", " + paper.cell(*p, "period") : "—";
    md << "| " << panel << " | " << q.cell(r, "gamma") << " | " << q.cell(r, "f_star") << " | " << expected << " | ";
    if (!k) md << "— | ";
    else
      md << f.cell(*k, "pattern") << ", " << f.cell(*k, "period") << ", " << number_or_dash(f, *k, "lambda_star", 2)
         << (f.cell(*k, "settled") == "yes" ? "" : " (not settled)") << " | ";
    md << q.cell(r, "pattern") << ", " << q.cell(r, "period") << ", " << number_or_dash(q, r, "lambda_star", 2) << " | ";
    if (!k || q.cell(r, "lambda_star").empty() || f.cell(*k, "lambda_star").empty()) {
      md << "— | — | ";
    } else {
      const double difference = q.number(r, "lambda_star") / f.number(*k, "lambda_star") - 1.0;
      const bool ok = std::abs(difference) <= kQuickLambdaTolerance;
      ++judged;
      agree += ok;
      md << (difference >= 0 ? "+" : "") << fixed(100.0 * difference, 1) << " % | " << (ok ? "**agrees**" : "differs")
         << " | ";
    }
    md << q.cell(r, "cycles") << ", " << fixed(q.number(r, "wall_s"), 0) << " | "
       << (class_cost.count(panel) ? class_cost[panel] : std::string("—")) << " |\n";
  }
  md << "\n" << agree << " of " << judged << " wavelengths agree with the settled paper-scale runs.\n\n"
     << "![Figure 1, first cycles](" << figure << ")\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"report: the reproduction report, from data/"};
  std::string preset = "paper";
  app.add_option("--preset", preset, "paper (paper/report.md) or quick (ROOT/quick/report.md)")
      ->check(CLI::IsMember({"paper", "quick"}));
  std::string root = "data";
  app.add_option("--root", root, "the data tree to read (default data, the committed results; make all: its own "
                                 "tree, whose report is ROOT/report.md beside ROOT/figures)");
  CLI11_PARSE(app, argc, argv);
  try {
    const bool paper = preset == "paper";
    // The committed report is paper/report.md, with the figures in figures/; a
    // regenerated tree holds its own report and figures (make all).
    const bool committed = root == "data";
    const std::string out = !paper ? root + "/quick/report.md" : committed ? "paper/report.md" : root + "/report.md";
    std::ostringstream md;
    md << "# Reproduction report" << (paper ? "" : " (quick preset)")
       << "\n\nBizon, Shattuck, Swift, McCormick & Swinney, Phys. Rev. Lett. 80, 57 (1998). Written by "
       << "`build/experiments/report --preset " << preset << "` (`make " << (paper ? "report" : "quick")
       << "`); every number below is read from the files it names, and `make verify` checks that it still follows "
          "from them.\n\n";
    if (!paper)
      md << "**What this is.** Minutes of the paper's own scenes at full size from a fresh start, the one-ball "
            "model's transition claims (milliseconds), and the committed paper-scale verdicts, which `make quick` "
            "has just recomputed from the committed data (`make verify`) before writing this. **What it is not.** "
            "Not Figure 1 from nothing: at paper scale a wavelength settles within the first cycles but a "
            "pattern's class takes far longer (the last column of the table below gives what each settled run "
            "needed), so the classes here are shown, not judged; the paper-scale verdicts are in `paper/report.md` "
            "(`make all` regenerates them).\n\n";
    const std::string figures = !paper ? "../../figures/quick/" : committed ? "../figures/" : "figures/";
    if (paper) figure1(md, root + "/fig1", figures + "fig1.png");
    else quick_figure1(md, root, figures + "fig1.png");
    figure4(md, root + (paper ? "/fig4" : "/quick/fig4"), root + (paper ? "/fig1" : "/quick/fig1"), figures + "fig4.png");
    if (paper) {
      one_ball(md, root + "/one_ball");
      claims(md, root, figures);
      shallow(md, root);
      speed(md, root + "/bench/engine_bench.txt");
    } else {
      one_ball(md, root + "/quick/one_ball");
      verdicts(md, "Figure 2 at paper scale (committed)", root + "/fig2",
               "The committed verdicts of Figure 2 (`make fig2`; see `paper/report.md`).");
    }
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    write_text_atomically(out, md.str());
    std::printf("%s written\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report: %s\n", e.what());
    return 2;
  }
}
