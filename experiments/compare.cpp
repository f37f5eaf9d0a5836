// compare: a regenerated tree of results (make all, OUT) beside the committed
// one (data/), claim by claim (make compare).
//
//   compare [--committed data] [--regenerated results]
//
// Trajectories differ with the compiler and the machine's maths library, so
// bits are not compared: statistics and verdicts are.
//   Figure 1   per panel: the class and the period of the waves must be the
//              same and lambda* within kLambdaTolerance (the tolerance of
//              data/cost_error/converged.csv);
//   Figure 4   per panel: t_d/T and t_g/T within kTimingTolerance (the report's);
//   one-ball   every model value within kModelTolerance, relative (arithmetic only);
//   the sweeps (fig2, eps_fit, gamma_c, panel_f): per statement of verdict.csv,
//              the same verdict.
// Writes REGENERATED/compare.md and prints it; exits 1 if anything regenerated
// differs, 0 otherwise (what is not regenerated yet is listed, not failed).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/claims.hpp"

using namespace granular;

namespace {

constexpr double kLambdaTolerance = 0.05;  // relative
constexpr double kTimingTolerance = 0.05;  // in T
constexpr double kModelTolerance = 1e-9;   // relative

struct Tally {
  int same = 0, different = 0, missing = 0;
};

// The rows of a table by the value of its key column, or nothing if the file is absent.
std::map<std::string, std::size_t> rows_by(const CsvTable& t, const std::string& key) {
  std::map<std::string, std::size_t> rows;
  for (std::size_t r = 0; r < t.rows(); ++r) rows[t.cell(r, key)] = r;
  return rows;
}

// Compares the tables at the same path under both trees, row by key, with
// `judge` returning "" when the two rows agree or what differs.
template <class Judge>
void compare_table(std::ostream& md, Tally& tally, const std::string& title, const std::string& committed,
                   const std::string& regenerated, const std::string& file, const std::string& key, Judge judge) {
  md << "## " << title << "\n\n";
  const std::string a_path = committed + "/" + file, b_path = regenerated + "/" + file;
  if (!std::filesystem::exists(a_path)) {
    md << "Nothing committed (`" << a_path << "`).\n\n";
    return;
  }
  if (!std::filesystem::exists(b_path)) {
    md << "Not regenerated yet (`" << b_path << "`).\n\n";
    ++tally.missing;
    return;
  }
  const CsvTable a = CsvTable::read(a_path), b = CsvTable::read(b_path);
  const auto b_rows = rows_by(b, key);
  md << "`" << a_path << "` beside `" << b_path << "`:\n\n| " << key << " | committed | regenerated | verdict |\n"
     << "|---|---|---|---|\n";
  for (std::size_t r = 0; r < a.rows(); ++r) {
    const std::string name = a.cell(r, key);
    const auto it = b_rows.find(name);
    if (it == b_rows.end()) {
      md << "| " << name << " | | not regenerated | |\n";
      ++tally.missing;
      continue;
    }
    const auto [shown_a, shown_b, difference] = judge(a, r, b, it->second);
    (difference.empty() ? tally.same : tally.different)++;
    md << "| " << name << " | " << shown_a << " | " << shown_b << " | "
       << (difference.empty() ? std::string("same") : "**differs**: " + difference) << " |\n";
  }
  md << "\n";
}

struct Judged {
  std::string committed, regenerated, difference;
};

Judged judge_panel(const CsvTable& a, std::size_t i, const CsvTable& b, std::size_t j) {
  const auto shown = [](const CsvTable& t, std::size_t r) {
    return t.cell(r, "pattern") + ", " + t.cell(r, "period") + ", λ* " + t.cell(r, "lambda_star") + ", " +
           t.cell(r, "cycles") + " cycles" + (t.cell(r, "settled") == "yes" ? "" : " (not settled)");
  };
  std::string difference;
  if (a.cell(i, "pattern") != b.cell(j, "pattern")) difference += "class; ";
  if (a.cell(i, "period") != b.cell(j, "period")) difference += "period; ";
  const bool flat = a.cell(i, "pattern") == "flat" && b.cell(j, "pattern") == "flat";  // no wavelength to compare
  if (!flat && !a.cell(i, "lambda_star").empty() && !b.cell(j, "lambda_star").empty()) {
    const double rel = b.number(j, "lambda_star") / a.number(i, "lambda_star") - 1.0;
    if (std::abs(rel) > kLambdaTolerance) difference += "λ* by " + fixed(100.0 * rel, 1) + " %; ";
  }
  return {shown(a, i), shown(b, j), difference};
}

Judged judge_timing(const CsvTable& a, std::size_t i, const CsvTable& b, std::size_t j) {
  const auto shown = [](const CsvTable& t, std::size_t r) {
    return "t_d " + t.cell(r, "td_over_T") + " T, t_g " + t.cell(r, "tg_over_T") + " T";
  };
  std::string difference;
  for (const char* column : {"td_over_T", "tg_over_T"})
    if (a.cell(i, column).empty() != b.cell(j, column).empty() ||
        (!a.cell(i, column).empty() && std::abs(a.number(i, column) - b.number(j, column)) > kTimingTolerance))
      difference += std::string(column) + "; ";
  return {shown(a, i), shown(b, j), difference};
}

Judged judge_model(const CsvTable& a, std::size_t i, const CsvTable& b, std::size_t j) {
  const double x = a.number(i, "model_value"), y = b.number(j, "model_value");
  const bool same = std::abs(y - x) <= kModelTolerance * std::abs(x) && a.cell(i, "verdict") == b.cell(j, "verdict");
  return {a.cell(i, "model_value") + " (" + a.cell(i, "verdict") + ")",
          b.cell(j, "model_value") + " (" + b.cell(j, "verdict") + ")", same ? "" : "value or verdict"};
}

Judged judge_verdict(const CsvTable& a, std::size_t i, const CsvTable& b, std::size_t j) {
  return {a.cell(i, "ours") + " (" + a.cell(i, "verdict") + ")", b.cell(j, "ours") + " (" + b.cell(j, "verdict") + ")",
          a.cell(i, "verdict") == b.cell(j, "verdict") ? "" : "verdict"};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"compare: a regenerated tree of results beside the committed one, claim by claim"};
  std::string committed = "data", regenerated = "results";
  app.add_option("--committed", committed, "the committed tree");
  app.add_option("--regenerated", regenerated, "the regenerated tree (make all, OUT)");
  CLI11_PARSE(app, argc, argv);
  try {
    // A tree beside itself says nothing, and compare.md would land among the committed results.
    if (std::filesystem::weakly_canonical(committed) == std::filesystem::weakly_canonical(regenerated))
      throw std::invalid_argument("--committed and --regenerated are the same tree (" + committed +
                                  "): compare a tree that make all wrote (OUT) with the committed one");
    std::ostringstream md;
    Tally tally;
    md << "# Regenerated beside committed\n\nWritten by `build/experiments/compare --committed " << committed
       << " --regenerated " << regenerated << "` (`make compare`). Bits differ with the compiler, so statistics "
       << "and verdicts are compared: Figure 1's class and period, and λ* within " << fixed(100.0 * kLambdaTolerance, 0)
       << " %; Figure 4's t_d and t_g within " << kTimingTolerance << " T; the one-ball values within "
       << kModelTolerance << " relative; every other claim's verdict, statement by statement.\n\n";
    compare_table(md, tally, "Figure 1", committed, regenerated, "fig1/summary.csv", "panel", judge_panel);
    compare_table(md, tally, "Figure 4", committed, regenerated, "fig4/tgtd.csv", "panel", judge_timing);
    compare_table(md, tally, "The one-ball model", committed, regenerated, "one_ball/summary.csv", "quantity",
                  judge_model);
    const CsvTable claims = CsvTable::read(kClaimsFile);
    for (std::size_t r = 0; r < claims.rows(); ++r)
      compare_table(md, tally, claims.cell(r, "title"), committed, regenerated,
                    claims.cell(r, "claim") + "/verdict.csv", "statement", judge_verdict);
    md << tally.same << " the same, " << tally.different << " different, " << tally.missing
       << " not regenerated yet.\n";
    std::filesystem::create_directories(regenerated);
    write_text_atomically(regenerated + "/compare.md", md.str());
    std::printf("%s", md.str().c_str());
    return tally.different > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return 2;
  }
}
