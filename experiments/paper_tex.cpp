// paper_tex: the numbers of the reproduction paper (paper/reproduction.tex) as
// LaTeX macros, every one read from the data or the model's defaults, never
// typed (make paper runs it before latexmk; make verify checks it).
//
//   paper_tex [--root data] [--out paper/generated.tex]
//
// Defines the model's parameters (\ModelEpsilon, ...), the rows of the paper's
// tables (\FigOneRows, \FigFourRows, \ClaimRows, \OneBallRows) and a few counts.
// A claim not run yet gives a row that says so.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "model/engine/scene.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/claims.hpp"

using namespace granular;

namespace {

// Text for LaTeX: its special characters escaped, and the few non-ASCII
// symbols the data use set in math; any other non-ASCII character is refused
// (named), not passed to pdflatex.
std::string tex(const std::string& text) {
  static const std::vector<std::pair<std::string, std::string>> symbols = {
      {"λ", "$\\lambda$"}, {"Γ", "$\\Gamma$"}, {"ε", "$\\varepsilon$"}, {"μ", "$\\mu$"}, {"±", "$\\pm$"},
      {"≈", "$\\approx$"}, {"≤", "$\\le$"},     {"≥", "$\\ge$"},         {"—", "---"},     {"−", "$-$"},
      {"×", "$\\times$"}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool matched = false;
    for (const auto& [symbol, latex] : symbols)
      if (text.compare(i, symbol.size(), symbol) == 0) {
        out += latex;
        i += symbol.size();
        matched = true;
        break;
      }
    if (matched) continue;
    const char c = text[i++];
    if (static_cast<unsigned char>(c) >= 0x80)  // a symbol pdflatex would stop at: map it above
      throw std::runtime_error("no LaTeX for the character at byte " + std::to_string(i - 1) + " of '" + text + "'");
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '&': case '%': case '$': case '#': case '_': case '{': case '}': out += std::string("\\") + c; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '*': out += "$^*$"; break;
      default: out += c;
    }
  }
  return out;
}

std::string cell_or_dash(const CsvTable& t, std::size_t r, const std::string& column, int digits = -1) {
  if (!t.has(column) || t.cell(r, column).empty()) return "---";
  return digits < 0 ? tex(t.cell(r, column)) : fixed(t.number(r, column), digits);
}

void define(std::ostream& out, const std::string& name, const std::string& value) {
  out << "\\newcommand{\\" << name << "}{" << value << "}\n";
}

// Figure 1: each panel of the paper beside ours, with fig1's verdict
// (ROOT/fig1/verdict.csv, experiments/fig1.cpp).
void figure1(std::ostream& out, const std::string& root) {
  const CsvTable paper = CsvTable::read("paper/fig1_expected.csv");
  const std::string path = root + "/fig1/summary.csv";
  std::ostringstream rows;
  int reproduced = 0, judged = 0;
  const bool have = std::filesystem::exists(path);
  const CsvTable ours = have ? CsvTable::read(path) : paper;
  const CsvTable verdicts = have ? CsvTable::read(root + "/fig1/verdict.csv") : paper;
  for (std::size_t p = 0; p < paper.rows(); ++p) {
    const std::string panel = paper.cell(p, "panel");
    rows << tex(panel) << " & " << tex(paper.cell(p, "gamma")) << " & " << tex(paper.cell(p, "f_star")) << " & "
         << tex(paper.cell(p, "pattern")) << ", " << tex(paper.cell(p, "period")) << " & ";
    const std::optional<std::size_t> row = have ? ours.find("panel", panel) : std::nullopt;
    if (!row) {
      rows << "\\multicolumn{5}{l}{not run} \\\\\n";
      continue;
    }
    const std::size_t r = *row;
    const bool settled = ours.cell(r, "settled") == "yes";
    const std::optional<std::size_t> judged_row = verdicts.find("panel", panel);
    const std::string verdict = judged_row ? verdicts.cell(*judged_row, "verdict") : "";
    const bool ok = verdict == "reproduced";
    judged += settled;
    reproduced += ok;
    rows << tex(ours.cell(r, "pattern")) << ", " << tex(ours.cell(r, "period")) << " & "
         << cell_or_dash(ours, r, "lambda_star", 2) << " & " << tex(ours.cell(r, "cycles")) << " & "
         << fixed(ours.number(r, "wall_s") / 3600.0, 1) << " & "
         << (!settled ? "not settled" : ok ? "\\textbf{reproduced}" : "differs") << " \\\\\n";
  }
  define(out, "FigOneRows", rows.str());
  define(out, "FigOneReproduced", std::to_string(reproduced));
  define(out, "FigOneJudged", std::to_string(judged));
  define(out, "FigOnePanels", std::to_string(paper.rows()));
}

void figure4(std::ostream& out, const std::string& root) {
  const std::string path = root + "/fig4/tgtd.csv";
  std::ostringstream rows;
  if (std::filesystem::exists(path)) {
    const CsvTable t = CsvTable::read(path);
    for (std::size_t r = 0; r < t.rows(); ++r)
      rows << tex(t.cell(r, "panel")) << " & " << tex(t.cell(r, "flights")) << " & " << cell_or_dash(t, r, "td_over_T", 3)
           << " & " << cell_or_dash(t, r, "tg_over_T", 3) << " & " << cell_or_dash(t, r, "periods_between_collisions", 2)
           << " & " << cell_or_dash(t, r, "paper_td_over_T", 2) << " \\\\\n";
  } else {
    rows << "\\multicolumn{6}{l}{not run} \\\\\n";
  }
  define(out, "FigFourRows", rows.str());
}

// The commits that made a claim's recorded points, from its summary.csv.
std::string commits(const std::string& summary) {
  if (!std::filesystem::exists(summary)) return "---";
  const CsvTable t = CsvTable::read(summary);
  std::set<std::string> all;
  for (std::size_t r = 0; t.has("commit") && r < t.rows(); ++r)
    if (!t.cell(r, "commit").empty()) all.insert(tex(t.cell(r, "commit").substr(0, 7)));
  std::string text;
  for (const std::string& c : all) text += (text.empty() ? "" : ", ") + std::string("\\texttt{") + c + "}";
  return text.empty() ? "---" : text;
}

void claims(std::ostream& out, const std::string& root) {
  std::ostringstream rows;
  const CsvTable registry = CsvTable::read(kClaimsFile);
  for (std::size_t c = 0; c < registry.rows(); ++c) {
    const std::string& claim = registry.cell(c, "claim");
    const std::string& title = registry.cell(c, "tex");
    const std::string path = root + "/" + claim + "/verdict.csv";
    if (!std::filesystem::exists(path)) {
      rows << title << " & \\multicolumn{7}{l}{not run yet} \\\\\n";
      continue;
    }
    const CsvTable t = CsvTable::read(path);
    const std::string made_by = commits(root + "/" + claim + "/summary.csv");
    for (std::size_t r = 0; r < t.rows(); ++r)
      rows << (r == 0 ? title : std::string()) << " & " << tex(t.cell(r, "statement")) << " & "
           << cell_or_dash(t, r, "paper") << " & " << cell_or_dash(t, r, "ours") << " & "
           << cell_or_dash(t, r, "uncertainty") << " & " << cell_or_dash(t, r, "tolerance") << " & \\textbf{"
           << tex(t.cell(r, "verdict")) << "} & " << cell_or_dash(t, r, "cost_core_hours", 2) << " & "
           << (r == 0 ? made_by : std::string()) << " \\\\\n";
  }
  define(out, "ClaimRows", rows.str());

  std::ostringstream one_ball;
  const std::string path = root + "/one_ball/summary.csv";
  if (std::filesystem::exists(path)) {
    const CsvTable t = CsvTable::read(path);
    for (std::size_t r = 0; r < t.rows(); ++r)
      one_ball << tex(t.cell(r, "claim")) << " & " << tex(t.cell(r, "quantity")) << " & "
               << cell_or_dash(t, r, "paper_value", 4) << " & " << cell_or_dash(t, r, "model_value", 4) << " & "
               << cell_or_dash(t, r, "tolerance", 3) << " & "
               << (t.cell(r, "decides") == "yes" ? "\\textbf{" + tex(t.cell(r, "verdict")) + "}" : tex(t.cell(r, "verdict")))
               << " \\\\\n";
  } else {
    one_ball << "\\multicolumn{6}{l}{not run} \\\\\n";
  }
  define(out, "OneBallRows", one_ball.str());
}

// The model's parameters, from the defaults the engine runs with.
void model(std::ostream& out) {
  const Scene s;
  define(out, "ModelEpsilon", number_or_empty(s.contact.restitution.epsilon));
  define(out, "ModelAlpha", number_or_empty(s.contact.restitution.alpha));
  define(out, "ModelVzero", number_or_empty(s.contact.restitution.v0));
  define(out, "ModelMu", number_or_empty(s.contact.mu));
  define(out, "ModelBetaZero", number_or_empty(s.contact.beta0));
  define(out, "ModelFloor", number_or_empty(s.contact.min_rebound_speed));
  define(out, "ModelSpread", number_or_empty(s.diameter_spread));
  define(out, "ModelPacking", number_or_empty(packing_fraction));
}

// The benchmark's seconds per cycle of scene (b), from its last "s/cycle:" line.
void speed(std::ostream& out, const std::string& root) {
  std::ifstream in(root + "/bench/engine_bench.txt");
  std::string line, seconds = "---", rate = "---";
  while (std::getline(in, line)) {
    if (line.starts_with("s/cycle: ")) seconds = line.substr(9);
    if (line.starts_with("collisions/s: ")) rate = tex(line.substr(14));
  }
  define(out, "SpeedSecondsPerCycle", seconds);
  define(out, "SpeedCollisionsPerSecond", rate);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"paper_tex: the reproduction paper's numbers as LaTeX macros, from the data"};
  std::string root = "data", out = "paper/generated.tex";
  app.add_option("--root", root, "the data tree");
  app.add_option("--out", out, "the macro file");
  CLI11_PARSE(app, argc, argv);
  try {
    std::ostringstream tex_file;
    tex_file << "% Written by build/experiments/paper_tex --root " << root
             << " (make paper) from the files named in experiments/paper_tex.cpp; do not edit.\n";
    model(tex_file);
    figure1(tex_file, root);
    figure4(tex_file, root);
    claims(tex_file, root);
    speed(tex_file, root);
    write_text_atomically(out, tex_file.str());
    std::printf("%s written\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "paper_tex: %s\n", e.what());
    return 2;
  }
}
