// granular: run a scene from a TOML file, with checkpoints and resume.
//
//   granular run SCENE.toml [--out DIR] [--resume | --overwrite] [--quiet] [--record]
//                [--snapshot-phases P,... [--snapshot-every N]]   spheres for ParaView at those phases
//                                 a folder that holds a run is refused unless --resume or --overwrite
//   granular check SCENE.toml     every check `run` makes of the scene, and the derived parameters
//   granular summary DIR [--from N]
//                                 a run's means per cycle from cycle N on, from its checkpoint
//   granular pattern DIR [--window W]
//                                 the pattern of a run made with --record, over its last W cycles
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <span>

#include "model/io/csv_table.hpp"
#include "model/io/hdf5_file.hpp"
#include "model/io/provenance.hpp"
#include "model/run/run.hpp"
#include "model/run/scene_file.hpp"
#include "model/run/snapshot.hpp"
#include "model/observe/settling.hpp"

using namespace granular;

namespace {

void print_derived(const Scene& s) {
  const PlateDrive d = s.drive();
  std::printf("particles P = %lld, box L = %g D, depth H = %.4f D (N = H/D)\n", static_cast<long long>(s.particles),
              s.box, s.depth());
  std::printf("Gamma = %g, f* = %g: f = %.6f sqrt(g/D), T = %.6f sqrt(D/g), A = %.6f D\n", s.gamma, s.f_star,
              s.frequency(), s.period(), d.amplitude);
  std::printf("neighbour grid: %.0f cells (%.1f per sphere)\n", s.grid_cells(),
              s.grid_cells() / static_cast<double>(s.particles));
}

// The scene of a file, with every check the runner makes of it.
Scene runnable_scene(const std::string& path) {
  const Scene scene = load_scene(path);
  try {
    check_runnable(scene);
  } catch (const SceneError& e) {
    throw SceneError(path + ": " + e.what());
  }
  return scene;
}

// An energy counter in m g D, or "unknown" (a checkpoint written before it was counted).
std::string energy_text(double e) {
  if (std::isnan(e)) return "unknown";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3e", e);
  return buffer;
}

// Snapshots for a viewer (model/run/snapshot.hpp) at chosen phases of the
// drive, every `every` cycles: FOLDER/snapshots/cycleCCCCC_phaseP.h5 and .xdmf
// at t = (C + P) T. A phase must fall on a sample (P S a whole number, S the
// scene's samples_per_cycle), where the run is stopped anyway.
struct SnapshotPlan {
  std::vector<double> phases;  // in [0, 1); none: no snapshots
  std::int64_t every = 1;      // cycles
};

// The sample offsets within a cycle (0 .. S-1) of the plan's phases; throws
// naming the option when a phase is off the samples or out of [0, 1).
std::vector<std::int64_t> snapshot_offsets(const SnapshotPlan& plan, std::int64_t S) {
  std::vector<std::int64_t> offsets;
  for (const double p : plan.phases) {
    const double k = p * static_cast<double>(S);
    if (!(p >= 0.0 && p < 1.0) || std::abs(k - std::round(k)) > 1e-9)
      throw SceneError("option --snapshot-phases: " + number_or_empty(p) + " is not a phase in [0, 1) on the " +
                       std::to_string(S) + " samples of a cycle (a multiple of 1/" + std::to_string(S) + ")");
    offsets.push_back(static_cast<std::int64_t>(std::llround(k)));
  }
  return offsets;
}

// record_layer: keep a layer record (layer_record.hpp). A resumed run whose
// checkpoint holds one keeps it anyway, so that a resume never drops it.
int run(const std::string& path, const std::string& out, bool resume, bool overwrite, bool quiet, bool record_layer,
        const SnapshotPlan& snapshots) {
  const Scene scene = runnable_scene(path);
  const std::vector<std::int64_t> offsets = snapshot_offsets(snapshots, scene.samples_per_cycle);
  const std::string folder = out.empty() ? std::filesystem::path(path).stem().string() : out;
  if (!quiet) print_derived(scene);
  const std::string cp = checkpoint_path(folder);
  if (resume && !record_layer && std::filesystem::exists(cp) && H5File::open_read(cp).has("/layer")) {
    record_layer = true;
    if (!quiet) std::printf("the checkpoint holds a layer record: recording on\n");
  }
  std::optional<LayerRecord> record;
  RunOptions options{.folder = folder, .resume = resume, .progress = !quiet, .overwrite = overwrite};
  Observer observe;
  if (record_layer) {
    record.emplace(open_layer_record(scene, cp, resume));
    options.save_with_checkpoint = [&](H5File& f) { record->write(f); };
  }
  if (record_layer || !offsets.empty()) {
    if (!offsets.empty()) std::filesystem::create_directories(folder + "/snapshots");
    const std::int64_t S = scene.samples_per_cycle;
    observe = [&, S](const Simulation& sim, std::int64_t sample, double t) {
      if (record) record->observe(sim, sample, t);
      const std::int64_t cycle = sample / S, offset = sample % S;  // sample s is at t = s T / S
      if (cycle % snapshots.every != 0 || std::find(offsets.begin(), offsets.end(), offset) == offsets.end()) return;
      char stem[64];
      std::snprintf(stem, sizeof stem, "/snapshots/cycle%05lld_phase%.3f", static_cast<long long>(cycle),
                    static_cast<double>(offset) / static_cast<double>(S));
      write_snapshot(folder + stem, sim, t);
    };
  }
  install_stop_handlers();
  const RunResult r = run_scene(scene, options, observe);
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
  std::printf("deepest overlap at a contact: %.3e D, in the final state: %.3e D; rebound-floor kicks: %llu "
              "(energy added: %s m g D); dissipated by contacts: %s m g D; TC elastic: %llu\n",
              r.diagnostics.deepest_overlap, r.final_overlap, static_cast<unsigned long long>(r.diagnostics.floor_kicks),
              energy_text(r.diagnostics.floor_energy).c_str(), energy_text(r.diagnostics.collision_loss).c_str(),
              static_cast<unsigned long long>(r.diagnostics.tc_elastic));
  std::printf("outputs in %s/: checkpoint.h5%s, cycles.csv, scene.toml%s\n", folder.c_str(),
              record_layer ? " (with the layer record)" : "", offsets.empty() ? "" : ", snapshots/");
  return r.status == RunStatus::finished ? 0 : 130;
}

// Means per cycle over cycles from..last of a run folder, read from its
// checkpoint's cycle log, and the run's overlap and regularisation counters.
int summary(const std::string& folder, std::int64_t from) {
  const H5File f = H5File::open_read(checkpoint_path(folder));
  const Scene scene = parse_scene(f.read_attribute<std::string>("/", "scene"), folder);
  const std::vector<CycleRecord> rows = read_run_record(f).cycles;
  if (rows.empty() || rows.back().cycle <= from) throw std::runtime_error("summary: no cycles after --from");
  const std::size_t first = static_cast<std::size_t>(std::max<std::int64_t>(from, 1) - 1);
  const std::size_t last = rows.size() - 1;
  const double cycles = static_cast<double>(last - first);
  // Over the cycles first+1 .. last, as the difference of cumulative counts.
  const EventCounts mean = rows[last].counts - rows[first].counts;
  std::printf("run %s: P = %lld, Gamma = %g, f* = %g; %lld cycles, %.0f s wall in all\n", folder.c_str(),
              static_cast<long long>(scene.particles), scene.gamma, scene.f_star,
              static_cast<long long>(rows.back().cycle), rows.back().wall_seconds);
  std::printf("per cycle over cycles %lld..%lld:", static_cast<long long>(rows[first].cycle + 1),
              static_cast<long long>(rows[last].cycle));
  for (const auto& field : EventCounts::fields)
    std::printf(" %s %.0f", field.name, static_cast<double>(mean.*field.member) / cycles);
  std::printf("\ncontacts per particle per cycle %.2f; wall %.2f s per cycle\n",
              mean.contacts_per_particle(scene.particles) / cycles,
              (rows[last].wall_seconds - rows[first].wall_seconds) / cycles);
  const RecordedOverlap recorded = recorded_overlap(std::span(rows).subspan(first + 1));
  if (recorded.cycles > 0)
    std::printf("deepest overlap at a contact over these cycles: %.3e D (%zu of them recorded it)\n",
                recorded.deepest, recorded.cycles);
  const Diagnostics diag = read_diagnostics(f);
  std::printf("deepest overlap at a contact %.3e D; rebound-floor kicks %llu (energy added: %s m g D); "
              "dissipated by contacts %s m g D; TC elastic %llu (whole run)\n",
              diag.deepest_overlap, static_cast<unsigned long long>(diag.floor_kicks),
              energy_text(diag.floor_energy).c_str(), energy_text(diag.collision_loss).c_str(), static_cast<unsigned long long>(diag.tc_elastic));
  if (f.has_attribute("/", "commit"))
    std::printf("latest session: commit %s on %s\n", f.read_attribute<std::string>("/", "commit").c_str(),
                f.read_attribute<std::string>("/", "machine").c_str());
  return 0;
}

const char* landing(Response layer_flight) {
  switch (layer_flight) {
    case Response::f1: return "repeat every cycle";
    case Response::f2: return "repeat every 2 cycles";
    case Response::f4: return "repeat every 4 cycles";
    case Response::unknown: break;
  }
  return "do not repeat";
}

// The state of a recorded run over its last `window` cycles (settling.hpp).
int pattern(const std::string& folder, std::int64_t window) {
  const H5File f = H5File::open_read(checkpoint_path(folder));
  const Scene scene = parse_scene(f.read_attribute<std::string>("/", "scene"), folder);
  const LayerRecord record = LayerRecord::from_checkpoint(f);
  const std::vector<CycleState> states = cycle_states(record, scene.particles);
  if (states.empty()) throw std::runtime_error("pattern: the record holds no complete cycle");
  const auto n = static_cast<std::size_t>(std::min<std::int64_t>(window, static_cast<std::int64_t>(states.size())));
  const WindowSummary w = summarize_window(states, states.size() - n, n);
  const std::int64_t phase = strongest_phase(record, w.first_cycle, w.cycles);
  const WavePeriod waves = wave_period(record, phase);
  const auto opt = [](const std::optional<double>& v) { return v ? *v : std::nan(""); };
  std::printf("run %s: Gamma = %g, f* = %g, P = %lld, L = %g D, H = %.4f D\n", folder.c_str(), scene.gamma,
              scene.f_star, static_cast<long long>(scene.particles), scene.box, scene.depth());
  std::printf("cycles %lld..%lld: %s (%.0f %% of cycles), waves %s (C1 %.3f, C2 %.3f, C4 %.3f), "
              "the layer's landings %s\n",
              static_cast<long long>(w.first_cycle), static_cast<long long>(w.first_cycle + w.cycles - 1),
              std::string(to_string(w.pattern_class)).c_str(), 100.0 * w.class_share,
              std::string(to_string(waves.period)).c_str(), opt(waves.correlations.c1), opt(waves.correlations.c2),
              opt(waves.correlations.c4), landing(w.layer_flight));
  std::printf("lambda %.3f D (lambda/H %.3f), Q2 %.3f, Q4 %.3f, Q6 %.3f, contrast %.3f D, strongest phase %lld/%lld; "
              "%.1f contacts per sphere per cycle\n",
              w.wavelength, w.wavelength / scene.depth(), w.q2, w.q4, w.q6, w.contrast, static_cast<long long>(phase),
              static_cast<long long>(record.field_phases()), w.contacts_per_particle_per_cycle);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granular: event-driven simulation of a vertically vibrated granular layer"};
  app.require_subcommand(1);
  // Files and folders are not checked here (CLI11 would exit 105): a missing
  // one is an input error like any other, named with status 2 below.
  std::string path, out;
  bool resume = false, overwrite = false, quiet = false;
  auto* run_cmd = app.add_subcommand("run", "run a scene, checkpointing as it goes");
  run_cmd->add_option("scene", path, "scene file (TOML)")->required();
  run_cmd->add_option("--out", out, "run folder (default: the scene file's name)");
  auto* resume_flag =
      run_cmd->add_flag("--resume", resume, "continue from the run folder's checkpoint if there is one");
  run_cmd->add_flag("--overwrite", overwrite, "start over, replacing the run the folder holds")->excludes(resume_flag);
  run_cmd->add_flag("--quiet", quiet, "no progress line and no parameter summary");
  bool record_layer = false;
  run_cmd->add_flag("--record", record_layer, "record the layer and its height fields (docs/scenes.md, \"Layer record\")");
  SnapshotPlan snapshots;
  run_cmd->add_option("--snapshot-phases", snapshots.phases,
                      "write the spheres for ParaView at these phases of the drive, in [0, 1) on the samples "
                      "(HDF5 + XDMF in FOLDER/snapshots/)")
      ->delimiter(',');
  run_cmd->add_option("--snapshot-every", snapshots.every, "... every this many cycles")->check(CLI::PositiveNumber);
  auto* check_cmd = app.add_subcommand("check", "validate a scene file and print its derived parameters");
  check_cmd->add_option("scene", path, "scene file (TOML)")->required();
  std::int64_t from = 0;
  auto* summary_cmd = app.add_subcommand("summary", "a run's means per cycle, from its checkpoint");
  summary_cmd->add_option("folder", out, "run folder")->required();
  summary_cmd->add_option("--from", from, "skip the cycles up to this one (the transient)")->check(CLI::NonNegativeNumber);
  std::int64_t window = 20;
  auto* pattern_cmd = app.add_subcommand("pattern", "the pattern of a run made with --record, over its last cycles");
  pattern_cmd->add_option("folder", out, "run folder")->required();
  pattern_cmd->add_option("--window", window, "cycles to average over")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help exits 0; an input error exits 2, as every other one below does.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*summary_cmd) return summary(out, from);
    if (*pattern_cmd) return pattern(out, window);
    if (*check_cmd) {
      print_derived(runnable_scene(path));
      return 0;
    }
    return run(path, out, resume, overwrite, quiet, record_layer, snapshots);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granular: %s\n", e.what());
    return 2;
  }
}
