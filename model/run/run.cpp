#include "model/run/run.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "model/io/atomic_file.hpp"
#include "model/io/hdf5_file.hpp"
#include "model/io/provenance.hpp"
#include "model/engine/initial_condition.hpp"
#include "model/run/scene_file.hpp"

namespace granular {

namespace {

volatile std::sig_atomic_t stop_flag = 0;

extern "C" void on_stop_signal(int) { stop_flag = 1; }

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  void show(std::int64_t cycle, std::int64_t cycles, double t, std::uint64_t events, double wall) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    const double dt = std::chrono::duration<double>(now - last_).count();
    const double rate = last_events_ > 0 ? (events - last_events_) / dt : 0.0;
    last_ = now;
    last_events_ = events;
    const double per_cycle = cycle > first_cycle_ ? wall / (cycle - first_cycle_) : 0.0;
    std::fprintf(stderr, "\rcycle %lld/%lld  t = %.2f  %.3g events/s  ETA %.0f s   ", static_cast<long long>(cycle),
                 static_cast<long long>(cycles), t, rate, per_cycle * (cycles - cycle));
  }
  void start(std::int64_t cycle) { first_cycle_ = cycle; }
  void done() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
  std::uint64_t last_events_ = 0;
  std::int64_t first_cycle_ = 0;
};

void write_outputs(const RunOptions& options, const Simulation& sim, const RunRecord& record) {
  const std::string& folder = options.folder;
  save_checkpoint(checkpoint_path(folder), sim, record, options.save_with_checkpoint);
  write_text_atomically(folder + "/cycles.csv", cycles_csv(record, sim.scene().period()));
}

}  // namespace

std::string checkpoint_path(const std::string& folder) { return folder + "/checkpoint.h5"; }

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}
bool stop_requested() { return stop_flag != 0; }
void request_stop() { stop_flag = 1; }
void clear_stop() { stop_flag = 0; }

std::string cycles_csv(const RunRecord& record, double period) {
  std::ostringstream out;
  out.precision(10);
  out << "# one row per drive cycle; time in sqrt(D/g), counts are events in that cycle\n"
      << "# drive period T = " << period << "\n"
      << "# deepest_overlap: D, at a contact in that cycle (empty: a cycle run before it was recorded)\n"
      << "cycle,time,wall_s";
  for (const auto& field : EventCounts::fields) out << ',' << field.name;
  out << ",deepest_overlap\n";
  EventCounts before;
  double wall_before = 0.0;
  for (const CycleRecord& r : record.cycles) {
    const EventCounts in_cycle = r.counts - before;
    out << r.cycle << ',' << r.time << ',' << r.wall_seconds - wall_before;
    for (const auto& field : EventCounts::fields) out << ',' << in_cycle.*field.member;
    out << ',';
    if (!std::isnan(r.deepest_overlap)) out << r.deepest_overlap;
    out << '\n';
    before = r.counts;
    wall_before = r.wall_seconds;
  }
  return out.str();
}

namespace {

[[noreturn]] void refuse(const std::string& key, const std::string& what) {
  throw SceneError("scene key '" + key + "' " + what);
}

std::string text(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

// The cycles a run folder's checkpoint has done, for the refusal's message ("" if unreadable).
std::string cycles_done(const std::string& checkpoint) {
  try {
    const RunRecord record = read_run_record(H5File::open_read(checkpoint));
    return " at cycle " + std::to_string(record.cycles.size());
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

void check_runnable(const Scene& s) {
  s.validate();
  if (s.container != Container::vibrated_box)
    refuse("container.kind", "= \"periodic_gas\" cannot be run: the runner sets up a vibrated_box's initial layer "
                             "(a periodic gas is set up by its caller); allowed \"vibrated_box\"");
  if (s.lattice_columns() < 2)
    refuse("layer.box", "= " + text(s.box) + " is too small for a layer: the initial lattice needs 2 columns a side; "
                        "allowed layer.box >= " + text(2.0 * s.lattice_spacing()) +
                        " (twice the lattice spacing (1 + layer.diameter_spread)(1 + initial.gap))");
  const double H = s.depth();
  if (H > s.box)
    refuse("layer.particles", "(or layer.depth) gives a depth H = " + text(H) + " D above the box side layer.box = " +
                              text(s.box) + " D: allowed H <= L");
  if (s.lid_height) {
    if (H >= *s.lid_height)
      refuse("container.lid_height", "= " + text(*s.lid_height) + " is below the depth H = " + text(H) +
                                     " D: allowed above H");
    if (s.lattice_top() > *s.lid_height)
      refuse("container.lid_height", "= " + text(*s.lid_height) + " is below the top of the initial lattice: allowed "
                                     "at least " + text(s.lattice_top()) + " D for these layer and drive keys");
  }
  const double A = s.drive().amplitude;
  if (A > s.box)
    refuse("drive.f_star", "(with drive.gamma) gives a plate amplitude A = " + text(A) + " D above the box side "
                           "layer.box = " + text(s.box) + " D: allowed A <= L (raise drive.f_star or lower drive.gamma)");
  const double cells = s.grid_cells();
  const double allowed = std::max(min_grid_cells_allowed, grid_cells_per_sphere * static_cast<double>(s.particles));
  if (!(cells <= allowed))
    refuse("layer.box", "(with the drive and the depth) needs a neighbour grid of " + text(cells) +
                        " cells: allowed at most max(1e6, 100 P) = " + text(allowed) +
                        " (a smaller box, fewer layers above the plate: a higher drive.f_star or lower drive.gamma)");
}

RunResult run_scene(const Scene& scene, const RunOptions& options, const Observer& observe) {
  check_runnable(scene);
  if (options.resume && options.overwrite)
    throw std::invalid_argument("run_scene: resume and overwrite together; choose one");
  const std::string cp = checkpoint_path(options.folder);
  const bool existing = std::filesystem::exists(cp);
  if (existing && !options.resume && !options.overwrite)
    throw std::runtime_error("run folder '" + options.folder + "' already holds a run (checkpoint.h5" + cycles_done(cp) +
                             "); refusing to replace it: continue it with --resume, or start over with --overwrite");
  std::filesystem::create_directories(options.folder);
  std::optional<Simulation> sim;
  RunRecord record;
  RunResult result;
  if (existing && options.resume) {
    Restored restored = load_checkpoint(cp, scene);
    sim.emplace(std::move(restored.simulation));
    record = std::move(restored.record);
    result.resumed_at = record.next_sample;
    if (options.progress) {
      const std::int64_t done = record.next_sample - 1, into = done % scene.samples_per_cycle;
      std::printf("resuming %s from its checkpoint after cycle %lld of %lld", options.folder.c_str(),
                  static_cast<long long>(done / scene.samples_per_cycle), static_cast<long long>(scene.cycles));
      if (into > 0)
        std::printf(" and %lld of the %lld samples of the next", static_cast<long long>(into),
                    static_cast<long long>(scene.samples_per_cycle));
      std::printf(" (t = %.6f)\n", sim->time());
      std::fflush(stdout);
    }
  } else {
    // Overwriting: the old state goes first, so that the folder never pairs it with the new scene.toml.
    if (existing) std::filesystem::remove(cp);
    if (options.resume && options.progress) std::printf("no checkpoint in %s: starting afresh\n", options.folder.c_str());
    sim.emplace(scene, make_initial_layer(scene));
  }
  // Only now, after a resume was accepted: the folder's files describe one run.
  write_text_atomically(options.folder + "/scene.toml", to_toml(scene));

  const std::int64_t per_cycle = scene.samples_per_cycle;
  const std::int64_t last_sample = scene.cycles * per_cycle;
  const double wall_before = record.wall_seconds;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const double cpu_before = record.cpu_seconds, cpu_start = process_cpu_seconds();
  const auto cpu = [&] { return cpu_before + (process_cpu_seconds() - cpu_start); };
  auto last_checkpoint = wall_start;
  const auto checkpoint = [&] {
    write_outputs(options, *sim, record);
    last_checkpoint = std::chrono::steady_clock::now();
  };
  const auto minutes_since_checkpoint = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() / 60.0;
  };
  const auto stop = [&](const Simulation& s) { return stop_requested() || (options.stop_when && options.stop_when(s)); };
  Progress progress(options.progress);
  progress.start(record.next_sample / per_cycle);
  // Asked every poll_interval events: the progress line on wall time, and the stop.
  const auto poll = [&](const Simulation& s) {
    progress.show((record.next_sample - 1) / per_cycle, scene.cycles, s.time(), s.counts().all(), wall() - wall_before);
    return stop(s);
  };

  for (std::int64_t s = record.next_sample; s <= last_sample; ++s) {
    const double t = scene.sample_time(s);
    if (!sim->run_until(t, poll)) {  // stopped between samples: record.next_sample is still s
      result.status = RunStatus::interrupted;
      break;
    }
    if (observe) observe(*sim, s, t);
    record.next_sample = s + 1;
    bool written = false;
    if (s % per_cycle == 0) {
      const std::int64_t cycle = s / per_cycle;
      record.wall_seconds = wall();
      record.cpu_seconds = cpu();
      record.cycles.push_back({cycle, t, record.wall_seconds, sim->counts(), sim->close_overlap_window()});
      if (scene.checkpoint_every > 0 && cycle % scene.checkpoint_every == 0 && s != last_sample) {
        checkpoint();
        written = true;
      }
    }
    if (!written && scene.checkpoint_minutes > 0.0 && s != last_sample &&
        minutes_since_checkpoint() >= scene.checkpoint_minutes) {
      record.wall_seconds = wall();
      record.cpu_seconds = cpu();
      checkpoint();
    }
    progress.show(s / per_cycle, scene.cycles, t, sim->counts().all(), wall() - wall_before);
    if (s != last_sample && stop(*sim)) {
      result.status = RunStatus::interrupted;
      break;
    }
  }
  progress.done();
  record.wall_seconds = wall();
  record.cpu_seconds = cpu();
  write_outputs(options, *sim, record);
  result.record = record;
  result.counts = sim->counts();
  result.diagnostics = sim->diagnostics();
  result.time = sim->time();
  result.final_overlap = sim->deepest_overlap_now();
  return result;
}

}  // namespace granular
