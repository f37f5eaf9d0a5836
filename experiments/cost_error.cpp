// cost_error: what a wavelength costs and how far it is from the settled one
// when it is bought with fewer cycles or a shorter averaging window (every
// claim states its cost next to its error). From the committed
// per-cycle states of the paper-scale Figure 1 panels (data/fig1), no new run:
//
//   for each settled panel, each window W in {5, 10, 20, 40} cycles and each
//   end cycle K (every 10 cycles from 2W on): lambda* averaged over the cycles
//   K-W .. K-1 at their strongest phase, its relative difference from the
//   panel's reference (the last 20 cycles of the whole run: the converged value,
//   not the truth, which only seeds and boxes can give), the window's most
//   frequent class and whether it is the settled one, and the core-hours to K.
//
// Per panel and window it also gives the least K from which every later K stays
// within kTolerance of the reference (the cycles a wavelength of that tolerance
// needs, and their cost), and the least K from which every later window's class
// is the settled one (what the class needs). They differ by far: lambda* is
// within a few per cent of its settled value long before the class settles.
//
//   cost_error [--data data]   writes DATA/cost_error/cycles_window.csv and converged.csv
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/io/provenance.hpp"

using namespace granular;

namespace {

constexpr double kTolerance = 0.05;            // relative, in lambda*: the settle rule's wavelength tolerance
constexpr std::int64_t kReferenceWindow = 20;  // the settle rule's window at paper scale
const std::vector<std::int64_t> kWindows = {5, 10, 20, 40};

struct Window {
  double lambda = 0.0;
  std::string pattern;
  double share = 0.0;
};

Window over(const CsvTable& states, std::size_t first, std::size_t count) {
  Window w;
  std::map<std::string, int> classes;
  for (std::size_t r = first; r < first + count; ++r) {
    w.lambda += states.number(r, "lambda") / static_cast<double>(count);
    ++classes[states.cell(r, "pattern")];
  }
  const auto best = std::max_element(classes.begin(), classes.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  w.pattern = best->first;
  w.share = static_cast<double>(best->second) / static_cast<double>(count);
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cost_error: lambda* error and class against cycles run and averaging window, from data/fig1"};
  std::string data = "data";
  app.add_option("--data", data, "the folder holding fig1/ and receiving cost_error/");
  CLI11_PARSE(app, argc, argv);
  try {
    const CsvTable summary = CsvTable::read(data + "/fig1/summary.csv");
    std::ostringstream all, converged;
    all << "# lambda* over a window of W cycles ending at cycle K, against the panel's last " << kReferenceWindow
        << " cycles (experiments/cost_error.cpp); lambda_star and error dimensionless, core_hours in h (one core, "
           "the panel's mean wall per cycle)\n"
        << "panel,window,cycles,core_hours,lambda_star,reference_lambda_star,relative_error,pattern,class_share,"
           "settled_pattern,class_agrees\n";
    converged << "# per panel and window: the least K from which every later window is within " << kTolerance
              << " of the reference and of the settled class; cycles and core-hours to reach it (experiments/"
                 "cost_error.cpp)\n"
              << "panel,window,tolerance,lambda_cycles,lambda_core_hours,class_cycles,class_core_hours,total_cycles,"
                 "total_core_hours,settled_pattern,commit\n";
    for (std::size_t p = 0; p < summary.rows(); ++p) {
      const std::string panel = summary.cell(p, "panel");
      if (summary.cell(p, "settled") != "yes") continue;
      const std::string path = data + "/fig1/panel_" + panel + ".states.csv";
      if (!std::filesystem::exists(path)) continue;
      const CsvTable states = CsvTable::read(path);
      const std::size_t n = states.rows();
      const double depth = summary.number(p, "lambda") / summary.number(p, "lambda_star");
      const double hours_per_cycle = summary.number(p, "wall_s_per_cycle") / 3600.0;
      const std::string settled = summary.cell(p, "pattern");
      if (n < static_cast<std::size_t>(2 * kReferenceWindow)) continue;
      const double reference = over(states, n - kReferenceWindow, kReferenceWindow).lambda / depth;
      for (const std::int64_t W : kWindows) {
        std::int64_t from = -1, class_from = -1;  // the least K from which all later K agree
        for (std::int64_t K = 2 * W; K <= static_cast<std::int64_t>(n); K += 10) {
          const Window w = over(states, static_cast<std::size_t>(K - W), static_cast<std::size_t>(W));
          const double error = w.lambda / depth / reference - 1.0;
          const bool agrees = w.pattern == settled;
          all << panel << ',' << W << ',' << K << ',' << K * hours_per_cycle << ',' << w.lambda / depth << ','
              << reference << ',' << error << ',' << w.pattern << ',' << w.share << ',' << settled << ','
              << (agrees ? "yes" : "no") << '\n';
          if (std::abs(error) > kTolerance) from = -1;
          else if (from < 0) from = K;
          if (!agrees) class_from = -1;
          else if (class_from < 0) class_from = K;
        }
        const auto cycles = [](std::int64_t k) { return k < 0 ? std::string() : std::to_string(k); };
        const auto hours = [&](std::int64_t k) {
          return k < 0 ? std::string() : number_or_empty(static_cast<double>(k) * hours_per_cycle);
        };
        converged << panel << ',' << W << ',' << kTolerance << ',' << cycles(from) << ',' << hours(from) << ','
                  << cycles(class_from) << ',' << hours(class_from) << ',' << n << ','
                  << static_cast<double>(n) * hours_per_cycle << ',' << settled << ',' << build_commit() << '\n';
        std::printf("panel %s, window %2lld: lambda* within %.0f %% from cycle %s (%s core-hours), the settled "
                    "class from cycle %s (%s), of %zu cycles (%.2f core-hours)\n",
                    panel.c_str(), static_cast<long long>(W), 100.0 * kTolerance, cycles(from).c_str(),
                    hours(from).c_str(), cycles(class_from).c_str(), hours(class_from).c_str(), n,
                    static_cast<double>(n) * hours_per_cycle);
      }
    }
    std::filesystem::create_directories(data + "/cost_error");
    write_text_atomically(data + "/cost_error/cycles_window.csv", all.str());
    write_text_atomically(data + "/cost_error/converged.csv", converged.str());
    std::printf("%s/cost_error/cycles_window.csv and converged.csv written\n", data.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cost_error: %s\n", e.what());
    return 2;
  }
}
