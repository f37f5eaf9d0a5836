// granular: run a scene from a TOML file, with checkpoints and resume.
//
//   granular run SCENE.toml [--out DIR] [--resume] [--quiet]
//   granular check SCENE.toml     validate and print the derived parameters
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "model/provenance.hpp"
#include "model/run.hpp"
#include "model/scene_file.hpp"

using namespace granular;

namespace {

void print_derived(const Scene& s) {
  const PlateDrive d = s.drive();
  std::printf("particles P = %lld, box L = %g D, depth H = %.4f D (N = H/D)\n", static_cast<long long>(s.particles),
              s.box, s.depth());
  std::printf("Gamma = %g, f* = %g: f = %.6f sqrt(g/D), T = %.6f sqrt(D/g), A = %.6f D\n", s.gamma, s.f_star,
              s.frequency(), s.period(), d.amplitude);
}

int run(const std::string& path, const std::string& out, bool resume, bool quiet) {
  const Scene scene = load_scene(path);
  const std::string folder = out.empty() ? std::filesystem::path(path).stem().string() : out;
  if (!quiet) print_derived(scene);
  install_stop_handlers();
  const RunResult r = run_scene(scene, {folder, resume, !quiet});
  const double cycles = static_cast<double>(r.record.cycles.size());
  const auto& c = r.counts;
  std::printf("%s at t = %.6f after %zu cycles, %.1f s wall (commit %s)\n",
              r.status == RunStatus::finished ? "finished" : "interrupted; checkpoint written", r.time,
              r.record.cycles.size(), r.record.wall_seconds, build_commit().c_str());
  std::printf("contacts: pair %llu, side wall %llu, lid %llu, plate %llu; bookkeeping: cell %llu, recheck %llu, "
              "stale %llu\n",
              static_cast<unsigned long long>(c.pair), static_cast<unsigned long long>(c.side_wall),
              static_cast<unsigned long long>(c.lid), static_cast<unsigned long long>(c.plate),
              static_cast<unsigned long long>(c.cell_cross), static_cast<unsigned long long>(c.recheck),
              static_cast<unsigned long long>(c.stale));
  if (cycles > 0)
    std::printf("collisions per particle per cycle: %.2f\n",
                c.contacts_per_particle(scene.particles) / cycles);
  std::printf("deepest overlap at a contact: %.3e D, in the final state: %.3e D; rebound-floor kicks: %llu; "
              "TC elastic: %llu\n",
              r.diagnostics.deepest_overlap, r.final_overlap, static_cast<unsigned long long>(r.diagnostics.floor_kicks),
              static_cast<unsigned long long>(r.diagnostics.tc_elastic));
  std::printf("outputs in %s/: checkpoint.h5, cycles.csv, scene.toml\n", folder.c_str());
  return r.status == RunStatus::finished ? 0 : 130;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granular: event-driven simulation of a vertically vibrated granular layer"};
  app.require_subcommand(1);
  std::string path, out;
  bool resume = false, quiet = false;
  auto* run_cmd = app.add_subcommand("run", "run a scene, checkpointing as it goes");
  run_cmd->add_option("scene", path, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", out, "run folder (default: the scene file's name)");
  run_cmd->add_flag("--resume", resume, "continue from the run folder's checkpoint if there is one");
  run_cmd->add_flag("--quiet", quiet, "no progress line and no parameter summary");
  auto* check_cmd = app.add_subcommand("check", "validate a scene file and print its derived parameters");
  check_cmd->add_option("scene", path, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    if (*check_cmd) {
      print_derived(load_scene(path));
      return 0;
    }
    return run(path, out, resume, quiet);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granular: %s\n", e.what());
    return 2;
  }
}
