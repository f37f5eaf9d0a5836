// regularisation: does the engine's named regularisation move what is
// measured? (configs/sweeps/regularisation.toml, docs/model.md). At panels (e)
// and (f), where the rebound floor acts most, each setting (the floor ten times
// lower; the floor off with the TC rule) is set beside the default floor, two
// seeds each. The statements, per panel and setting, with tolerances fixed
// before the runs:
//   class     every seed's class and response period is one the default's seeds show;
//   lambda    the seeds' mean wavelength within kLambdaTolerance of the default's
//             (a flat layer's wavelength is the peak of a featureless spectrum: not judged);
//   energy    at the default, the floor adds at most kEnergyShare of what the
//             contacts dissipate per cycle (both in m g D per cycle).
// Beside them, collisions per sphere per cycle: the cost of each setting, not
// an observable (a lower floor lets a resting sphere bounce more often).
//
//   regularisation run [--jobs J] | point NAME... | list | verdict   (model/run/sweep_cli.hpp)
// Writes data/regularisation/summary.csv (one row per point) and verdict.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/run/recorded.hpp"
#include "model/run/sweep_cli.hpp"

using namespace granular;

namespace {

constexpr double kLambdaTolerance = 0.05;  // relative, on the two-seed mean
constexpr double kEnergyShare = 0.01;      // floor energy / dissipated energy, per cycle

// One setting of one panel: the recorded rows of its seeds.
struct Setting {
  std::vector<std::size_t> rows;
  std::set<std::string> classes;  // "class at period", one per seed
  double lambda = 0.0, lambda_error = 0.0;  // the seeds' mean, and its standard error (half their difference)
  double collisions = 0.0, floor_per_cycle = 0.0, loss_per_cycle = 0.0, core_hours = 0.0;
};

std::string panel_of(const Scene& s) { return s.gamma < 5.5 ? "e" : "f"; }

std::string exponent_text(double x) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%.0e", x);
  return buffer;
}

// "floor 1e-04", or "floor off with TC 1e-04" (the floor off, the TC duration); no comma, as it is a CSV cell.
std::string setting_of(const Scene& s) {
  if (s.contact.min_rebound_speed == 0.0) return "floor off with TC " + exponent_text(s.tc_duration);
  return "floor " + exponent_text(s.contact.min_rebound_speed);
}

int verdict(const Sweep& sweep) {
  const CsvTable t = CsvTable::read(sweep.out_dir + "/summary.csv");
  // panel -> setting -> its seeds, for the recorded rows (settled, or at their cap).
  std::map<std::string, std::map<std::string, Setting>> panels;
  double core_hours = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    core_hours += t.number(r, "core_hours");
    const bool recorded = row_recorded(t, r);
    const Scene& scene = sweep.points[find_point(sweep, t.cell(r, "point"))].scene;
    const double cycles = t.number(r, "cycles");
    std::printf("%-62s %4.0f cycles%s: %s at %s, lambda %s D, %s collisions per sphere per cycle, floor %s and "
                "contacts %s m g D per cycle\n",
                t.cell(r, "point").c_str(), cycles, recorded ? "" : " (not recorded yet)", t.cell(r, "pattern").c_str(),
                t.cell(r, "period").c_str(), t.cell(r, "lambda").c_str(),
                t.cell(r, "collisions_per_particle_per_cycle").c_str(),
                number_or_empty(t.number(r, "floor_energy") / cycles).c_str(),
                number_or_empty(t.number(r, "collision_loss") / cycles).c_str());
    if (!recorded) continue;
    Setting& s = panels[panel_of(scene)][setting_of(scene)];
    s.rows.push_back(r);
    s.classes.insert(t.cell(r, "pattern") + " at " + t.cell(r, "period"));
  }
  for (auto& [panel, settings] : panels)
    for (auto& [name, s] : settings) {
      const double n = static_cast<double>(s.rows.size());
      for (const std::size_t r : s.rows) {
        s.lambda += t.number(r, "lambda") / n;
        s.collisions += t.number(r, "collisions_per_particle_per_cycle") / n;
        s.floor_per_cycle += t.number(r, "floor_energy") / t.number(r, "cycles") / n;
        s.loss_per_cycle += t.number(r, "collision_loss") / t.number(r, "cycles") / n;
        s.core_hours += t.number(r, "core_hours");
      }
      if (s.rows.size() == 2)
        s.lambda_error = 0.5 * std::abs(t.number(s.rows[0], "lambda") - t.number(s.rows[1], "lambda"));
    }

  std::ostringstream v;
  v << "# the regularisation study at panels (e) and (f) in L = 60 D (experiments/regularisation.cpp); "
       "lambda in D; energies in m g D per cycle; cost in core-hours\n"
    << "statement,paper,ours,uncertainty,tolerance,verdict,cost_core_hours\n";
  const std::string default_name = setting_of(Scene{});
  const std::size_t seeds_wanted = 2;
  for (const std::string panel : {"e", "f"}) {
    const auto& settings = panels[panel];
    const auto base = settings.find(default_name);
    const bool have_base = base != settings.end() && base->second.rows.size() == seeds_wanted;
    if (have_base) {
      const Setting& d = base->second;
      const double share = d.floor_per_cycle / d.loss_per_cycle;
      const std::string verdict = std::isfinite(share) ? (share <= kEnergyShare ? "agrees" : "differs")
                                                       : "not yet decided";
      std::printf("panel (%s), %s: the floor adds %.3e m g D per cycle, the contacts dissipate %.3e: a share of "
                  "%.2e (tolerance %.2f): %s\n",
                  panel.c_str(), default_name.c_str(), d.floor_per_cycle, d.loss_per_cycle, share, kEnergyShare,
                  verdict.c_str());
      v << "panel (" << panel << ") the floor's energy beside the dissipation (share per cycle),0,"
        << number_or_empty(share) << ",," << kEnergyShare << ',' << verdict << ',' << d.core_hours << '\n';
    }
    for (const std::string setting : {"floor 1e-05", "floor off with TC 1e-04"}) {
      const auto it = settings.find(setting);
      std::string class_verdict = "not yet decided", lambda_verdict = "not yet decided", ours, change, error;
      double cost = it == settings.end() ? 0.0 : it->second.core_hours;
      if (have_base && it != settings.end() && it->second.rows.size() == seeds_wanted) {
        const Setting& d = base->second;
        const Setting& s = it->second;
        cost += d.core_hours;
        const bool same_class = std::includes(d.classes.begin(), d.classes.end(), s.classes.begin(), s.classes.end());
        class_verdict = same_class ? "agrees" : "differs";
        for (const std::string& c : s.classes) ours += (ours.empty() ? "" : " / ") + c;
        // Flat at any period: a flat layer's class reads "flat at f/4" as well as "flat at unknown".
        const auto is_flat = [](const std::string& c) { return c.starts_with("flat at "); };
        const bool flat = std::any_of(d.classes.begin(), d.classes.end(), is_flat) ||
                          std::any_of(s.classes.begin(), s.classes.end(), is_flat);
        const double relative = s.lambda / d.lambda - 1.0;
        change = fixed(relative, 3);
        error = fixed(std::hypot(s.lambda_error, d.lambda_error) / d.lambda, 3);
        lambda_verdict = flat ? "not judged (flat)" : (std::abs(relative) <= kLambdaTolerance ? "agrees" : "differs");
        std::printf("panel (%s), %s against the default: %s (%s); lambda %.2f +- %.2f against %.2f +- %.2f D "
                    "(%+.1f %%, tolerance %.0f %%): %s; collisions per sphere per cycle %.1f against %.1f\n",
                    panel.c_str(), setting.c_str(), ours.c_str(), class_verdict.c_str(), s.lambda, s.lambda_error,
                    d.lambda, d.lambda_error, 100.0 * relative, 100.0 * kLambdaTolerance, lambda_verdict.c_str(),
                    s.collisions, d.collisions);
      }
      v << "panel (" << panel << ") " << setting << ": class and period as at the default floor,," << ours << ",,,"
        << class_verdict << ',' << cost << '\n'
        << "panel (" << panel << ") " << setting << ": lambda as at the default floor (relative change),0," << change
        << ',' << error << ',' << kLambdaTolerance << ',' << lambda_verdict << ',' << cost << '\n';
    }
  }
  write_text_atomically(sweep.out_dir + "/verdict.csv", v.str());
  std::printf("cost so far %.2f core-hours\n", core_hours);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sweep_main(argc, argv, {"regularisation",
                                 "regularisation: the rebound floor at its default, ten times lower and off (with TC), "
                                 "at panels (e) and (f) in L = 60 D",
                                 "configs/sweeps/regularisation.toml", verdict});
}
