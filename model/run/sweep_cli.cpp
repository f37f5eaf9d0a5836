#include "model/run/sweep_cli.hpp"

#include <CLI/CLI.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <span>
#include <string>
#include <thread>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/observe/settling.hpp"
#include "model/run/point.hpp"

extern char** environ;

namespace granular {

std::vector<int> run_processes(const std::vector<std::vector<std::string>>& commands, int jobs) {
  std::vector<int> status(commands.size(), -1);
  std::vector<std::pair<pid_t, std::size_t>> running;
  std::size_t next = 0;
  bool forwarded = false;
  while (next < commands.size() || !running.empty()) {
    while (!stop_requested() && next < commands.size() && static_cast<int>(running.size()) < jobs) {
      std::vector<char*> argv;
      for (const std::string& a : commands[next]) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      pid_t pid = 0;
      if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
        status[next++] = 127;
        continue;
      }
      running.emplace_back(pid, next++);
    }
    if (stop_requested() && !forwarded) {
      for (const auto& [pid, _] : running) ::kill(pid, SIGTERM);
      forwarded = true;
    }
    if (running.empty()) break;
    int ws = 0;
    const pid_t done = ::waitpid(-1, &ws, WNOHANG);
    if (done <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    for (auto it = running.begin(); it != running.end(); ++it)
      if (it->first == done) {
        status[it->second] = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
        running.erase(it);
        break;
      }
  }
  return status;
}

namespace {

std::string self_path(const char* argv0) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : self.string();
}

std::string status_of(const Sweep& sweep, const SweepPoint& pt) {
  if (point_recorded(sweep, pt)) {
    const CsvTable row = CsvTable::read(point_paths(sweep, pt).row);
    return "recorded: " + row.cell(0, "cycles") + " cycles, " + row.cell(0, "pattern") + ", " +
           (row.cell(0, "settled") == "yes" ? "settled" : "at its cap");
  }
  if (std::filesystem::exists(checkpoint_path(point_paths(sweep, pt).folder))) return "partial (has a checkpoint)";
  return "not run";
}

// This build's classifier and settle rule on a recorded point's committed
// cycle states (its checkpoint is not needed): each cycle classified anew at
// the point's box and depth, then the rule applied at every check of the run
// (each chunk of cycles, point.hpp). One line per recorded point, whether its
// row would change. Returns how many would: those must be run again, not
// edited, because a row holds what only the run's fields give (the wave
// period, the spreads); and so must every later step of a ramp, which began
// from the changed step's final state. A row compares in its class, share,
// settled and cycles. Limits: a row run past today's cap is judged over all its
// cycles (it is recorded, point_recorded); the states hold 6 significant
// digits, so a value at a threshold could read otherwise; and a point resumed
// across builds was checked by the older build before its resume, so a change
// there is cleared only by running it from the start.
// With rewrite, a row whose cycles, settledness and class stay and whose class
// share alone changes (a change to how the share is counted) is rewritten
// from its committed states, with a line in its provenance; the share and the
// settle reason are all a row takes from the class rule besides those.
int rejudge(const Sweep& sweep, bool rewrite, const std::string& command) {
  int changed = 0, recorded = 0, rewritten = 0;
  std::set<std::string> changed_names;  // a ramp step after a changed one began from a state that is gone
  for (const SweepPoint& pt : sweep.points) {
    if (!point_recorded(sweep, pt)) continue;
    ++recorded;
    if (!pt.continues_from.empty() && changed_names.contains(pt.continues_from)) {
      changed_names.insert(pt.name);
      ++changed;
      std::printf("%-48s CHANGES: it continues from %s, which does\n", pt.name.c_str(), pt.continues_from.c_str());
      continue;
    }
    const PointPaths paths = point_paths(sweep, pt);
    const CsvTable row = CsvTable::read(paths.row);
    std::vector<CycleState> states = read_cycle_states_csv(paths.states);
    const int n = static_cast<int>(std::lround(pt.scene.box));  // the height field's cells (height_field.hpp)
    for (CycleState& c : states) c.pattern_class = classify_cycle(c, n, pt.scene.box / n, pt.scene.particles);
    // The rule is applied where the run applies it: every chunk, and at the cap.
    const std::span<const CycleState> all(states);
    const auto chunk = static_cast<std::size_t>(PointPlan{}.chunk_cycles);
    std::size_t stop = states.size();
    for (std::size_t k = chunk; k <= states.size(); k += chunk)
      if (assess_settling(all.first(k), sweep.settle).settled) {
        stop = k;
        break;
      }
    const SettleVerdict now = assess_settling(all.first(stop), sweep.settle);
    const std::string then = row.cell(0, "pattern") + " after " + row.cell(0, "cycles") + " cycles, " +
                             (row.cell(0, "settled") == "yes" ? "settled" : "at its cap");
    const std::string after = std::string(to_string(now.last.pattern_class)) + " after " + std::to_string(stop) +
                              " cycles, " + (now.settled ? "settled" : "not settled");
    const bool same_verdict = std::to_string(stop) == row.cell(0, "cycles") &&
                              now.settled == (row.cell(0, "settled") == "yes") &&
                              std::string(to_string(now.last.pattern_class)) == row.cell(0, "pattern");
    const bool same = same_verdict && std::abs(now.last.class_share - row.number(0, "class_share")) < 1e-9;
    const bool share_only = same_verdict && !same;
    if (rewrite && share_only) {
      rewrite_row_cells(paths.row, paths.provenance,
                        {{"class_share", number_or_empty(now.last.class_share)}, {"settle_reason", now.reason}}, command);
      ++rewritten;
      std::printf("%-48s REWRITTEN: class share %s -> %s\n", pt.name.c_str(), row.cell(0, "class_share").c_str(),
                  number_or_empty(now.last.class_share).c_str());
      continue;
    }
    changed += !same;
    if (!same) changed_names.insert(pt.name);
    std::printf("%-48s %s%s%s\n", pt.name.c_str(), same ? "unchanged: " : "CHANGES: ",
                same ? then.c_str() : (then + " -> " + after).c_str(),
                share_only ? " (its class share alone: rejudge --rewrite rewrites it)" : "");
  }
  std::printf("%s: %d of %d recorded points would change under this build's rule", sweep.claim.c_str(), changed,
              recorded);
  if (rewrite) std::printf("; %d rows rewritten", rewritten);
  std::printf("\n");
  return changed;
}

}  // namespace

int sweep_main(int argc, char** argv, const ClaimDriver& claim) {
  CLI::App app{claim.summary};
  app.require_subcommand(1);
  std::string preset = "paper", root = "data";
  int jobs = 2;
  std::vector<std::string> names;
  std::string one;
  const auto common = [&](CLI::App* c) {
    c->add_option("--preset", preset, "paper or quick (a preset of " + claim.sweep_file + ")");
    c->add_option("--root", root, "the folder that holds the outputs (ROOT/" + claim.name + ")");
  };
  auto* list_cmd = app.add_subcommand("list", "the points and whether each is recorded");
  common(list_cmd);
  bool pending = false;
  list_cmd->add_flag("--pending", pending,
                     "only the points not recorded: a line per task, its point names (a ramp's steps together)");
  auto* run_cmd = app.add_subcommand("run", "run the points not yet recorded, then the summary and the verdict");
  common(run_cmd);
  run_cmd->add_option("--jobs", jobs, "points at a time")->check(CLI::Range(1, 64));
  run_cmd->add_option("points", names, "only these points (names or indices)");
  auto* point_cmd = app.add_subcommand("point", "run points in this process, one after the other");
  common(point_cmd);
  point_cmd->add_option("points", names, "names or indices (a ramp's steps in order)")->required();
  auto* analyse_cmd = app.add_subcommand("analyse", "a point's outputs from its checkpoint, without running it");
  common(analyse_cmd);
  analyse_cmd->add_option("point", one, "a name or an index")->required();
  auto* verdict_cmd = app.add_subcommand("verdict", "the summary and the verdict from the recorded points");
  common(verdict_cmd);
  auto* rejudge_cmd = app.add_subcommand(
      "rejudge", "this build's class and settle rule on each recorded point's committed cycle states: which rows "
                 "it would change (exit status 3 if any)");
  common(rejudge_cmd);
  bool rewrite = false;
  rejudge_cmd->add_flag("--rewrite", rewrite,
                        "rewrite the rows whose class share alone changes, from their committed states");
  CLI11_PARSE(app, argc, argv);
  std::string command = claim.name;
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  try {
    const Sweep sweep = load_sweep(claim.sweep_file, preset, root);
    if (*list_cmd) {
      // --pending: the points not recorded, one line per task as run groups them (a ramp's steps on one line).
      std::string task, last;
      for (std::size_t k = 0; k < sweep.points.size(); ++k) {
        const SweepPoint& pt = sweep.points[k];
        if (!pending) {
          std::printf("%3zu %-40s %s\n", k, pt.name.c_str(), status_of(sweep, pt).c_str());
        } else if (!point_recorded(sweep, pt)) {
          if (!task.empty() && (pt.continues_from.empty() || pt.continues_from != last)) {
            std::printf("%s\n", task.c_str());
            task.clear();
          }
          task += (task.empty() ? "" : " ") + pt.name;
          last = pt.name;
        }
      }
      if (!task.empty()) std::printf("%s\n", task.c_str());
      return 0;
    }
    if (*rejudge_cmd) return rejudge(sweep, rewrite, command) > 0 ? 3 : 0;
    if (*analyse_cmd) return run_sweep_point(sweep, find_point(sweep, one), false, command);
    if (*point_cmd) {
      for (const std::string& n : names)
        if (const int status = run_sweep_point(sweep, find_point(sweep, n), true, command); status != 0) return status;
      return 0;
    }
    if (*run_cmd) {
      std::vector<std::size_t> chosen;
      if (names.empty()) {
        for (std::size_t k = 0; k < sweep.points.size(); ++k)
          if (!point_recorded(sweep, sweep.points[k])) chosen.push_back(k);
      } else {
        for (const std::string& n : names) chosen.push_back(find_point(sweep, n));
      }
      std::vector<std::vector<std::string>> commands;
      const std::string self = self_path(argv[0]);
      // A ramp's steps in one command, in order: each begins from the one before.
      std::vector<std::vector<std::size_t>> tasks;
      for (const std::size_t k : chosen) {
        const std::string& before = sweep.points[k].continues_from;
        if (!before.empty() && !tasks.empty() && sweep.points[tasks.back().back()].name == before)
          tasks.back().push_back(k);
        else
          tasks.push_back({k});
      }
      std::printf("%s: %zu of %zu points to run, in %zu tasks, %d at a time\n", claim.name.c_str(), chosen.size(),
                  sweep.points.size(), tasks.size(), jobs);
      std::fflush(stdout);
      for (const auto& task : tasks) {
        std::vector<std::string> c = {self, "point"};
        for (const std::size_t k : task) c.push_back(sweep.points[k].name);
        c.insert(c.end(), {"--preset", preset, "--root", root});
        commands.push_back(std::move(c));
      }
      install_stop_handlers();
      const std::vector<int> status = run_processes(commands, jobs);
      bool failed = false, interrupted = stop_requested();
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        if (status[i] == 0) continue;
        if (status[i] == 130 || status[i] == -1) {
          interrupted = true;
          continue;
        }
        failed = true;
        std::fprintf(stderr, "%s: %s %s failed (exit status %d); the others went on\n", claim.name.c_str(),
                     tasks[i].size() > 1 ? "the ramp from" : "point", sweep.points[tasks[i].front()].name.c_str(),
                     status[i]);
      }
      const std::vector<std::string> missing = write_sweep_summary(sweep);
      if (!missing.empty()) std::printf("%s: %zu points not run yet\n", claim.name.c_str(), missing.size());
      claim.verdict(sweep);
      return failed ? 1 : interrupted ? 130 : 0;
    }
    write_sweep_summary(sweep);
    return claim.verdict(sweep);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", claim.name.c_str(), e.what());
    return 2;
  }
}

}  // namespace granular
