#include "model/run/run.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/io/atomic_file.hpp"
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

RunResult run_scene(const Scene& scene, const RunOptions& options, const Observer& observe) {
  std::filesystem::create_directories(options.folder);
  const std::string cp = checkpoint_path(options.folder);
  std::optional<Simulation> sim;
  RunRecord record;
  if (options.resume && std::filesystem::exists(cp)) {
    Restored restored = load_checkpoint(cp, scene);
    sim.emplace(std::move(restored.simulation));
    record = std::move(restored.record);
  } else {
    sim.emplace(scene, make_initial_layer(scene));
  }
  // Only now, after a resume was accepted: the folder's files describe one run.
  write_text_atomically(options.folder + "/scene.toml", to_toml(scene));

  const double period = scene.period();
  const std::int64_t per_cycle = scene.samples_per_cycle;
  const std::int64_t last_sample = scene.cycles * per_cycle;
  const double wall_before = record.wall_seconds;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  Progress progress(options.progress);
  progress.start(record.next_sample / per_cycle);

  RunResult result;
  for (std::int64_t s = record.next_sample; s <= last_sample; ++s) {
    const double t = static_cast<double>(s) * period / static_cast<double>(per_cycle);
    sim->run_until(t);
    if (observe) observe(*sim, s, t);
    record.next_sample = s + 1;
    if (s % per_cycle == 0) {
      const std::int64_t cycle = s / per_cycle;
      record.wall_seconds = wall();
      record.cycles.push_back({cycle, t, record.wall_seconds, sim->counts(), sim->close_overlap_window()});
      if (scene.checkpoint_every > 0 && cycle % scene.checkpoint_every == 0 && s != last_sample)
        write_outputs(options, *sim, record);
    }
    progress.show(s / per_cycle, scene.cycles, t, sim->counts().all(), wall() - wall_before);
    if (stop_requested() && s != last_sample) {
      result.status = RunStatus::interrupted;
      break;
    }
  }
  progress.done();
  record.wall_seconds = wall();
  write_outputs(options, *sim, record);
  result.record = record;
  result.counts = sim->counts();
  result.diagnostics = sim->diagnostics();
  result.time = sim->time();
  result.final_overlap = sim->deepest_overlap_now();
  return result;
}

}  // namespace granular
