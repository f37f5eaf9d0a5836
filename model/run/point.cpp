#include "model/run/point.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "model/engine/units.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/io/provenance.hpp"
#include "model/run/scene_file.hpp"
#include "model/run/snapshot.hpp"

namespace granular {

namespace {

// Fields in the HDF5 layout of write_recent_fields, for the kept samples that pass `keep`.
template <class Keep>
void write_fields(const std::string& path, const std::string& label, const Scene& scene, const LayerRecord& record,
                  Keep keep) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    H5File f = H5File::create(tmp.string());
    const std::int64_t S = record.samples_per_cycle();
    std::vector<std::int64_t> samples;
    std::vector<double> times;
    std::vector<float> heights;
    for (const KeptField& k : record.kept()) {
      if (!keep(k.sample)) continue;
      samples.push_back(k.sample);
      times.push_back(static_cast<double>(k.sample) * scene.period() / static_cast<double>(S));
      heights.insert(heights.end(), k.heights.begin(), k.heights.end());
    }
    const auto n = static_cast<std::size_t>(record.cells_per_side());
    f.write_dataset<std::int64_t>("/sample", samples, {samples.size()}, {.unit = unit::one});
    f.write_dataset<double>("/time", times, {times.size()}, {.unit = unit::time});
    // A hundredth of a diameter (a rounding error of at most 0.005 D) is far
    // below a field's cell-to-cell noise of tenths of D, and the committed file
    // takes under half the bytes of the exact float32.
    f.write_dataset<float>("/heights", heights, {samples.size(), n, n},
                           {.compress = true,
                            .deflate_level = 6,
                            .decimals = kPointHeightDecimals,
                            .unit = unit::length});
    f.set_attribute("/", "panel", label);
    f.set_attribute("/", "scene", to_toml(scene));
    f.set_attribute("/", "samples_per_cycle", S);
    f.set_attribute("/", "field_stride", record.field_stride());
    f.set_attribute("/", "cell_side", record.cell_side());
    f.set_attribute("/", "commit", build_commit());
    f.close();
  });
}

}  // namespace

FolderLock::FolderLock(const std::string& folder) : fd_(::open((folder + "/lock").c_str(), O_RDWR | O_CREAT, 0644)) {
  if (fd_ < 0) throw std::runtime_error("cannot open " + folder + "/lock");
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  std::printf("%s is being run by another process: waiting for %s/lock\n", folder.c_str(), folder.c_str());
  std::fflush(stdout);
  if (::flock(fd_, LOCK_EX) != 0) throw std::runtime_error("cannot lock " + folder + "/lock");
}

FolderLock::~FolderLock() { ::close(fd_); }

PointRun run_point(const PointPlan& plan, bool simulate) {
  Scene scene = plan.scene;
  const std::int64_t cap = scene.cycles;
  std::filesystem::create_directories(plan.folder);
  std::optional<FolderLock> lock;
  if (simulate) lock.emplace(plan.folder);
  const std::string cp = checkpoint_path(plan.folder);
  if (!simulate && !std::filesystem::exists(cp)) throw std::runtime_error(plan.name + " has not been run yet");
  if (simulate && !std::filesystem::exists(cp) && !plan.row.empty() && std::filesystem::exists(plan.row))
    throw std::runtime_error(plan.name + " is recorded in " + plan.row + " and its checkpoint is not in " +
                             plan.folder + ": a run from cycle 0 would replace that row as it goes; run it into "
                             "another tree (--root), or remove the row to start it again");
  PointRun out(open_layer_record(scene, cp, true));
  LayerRecord& record = out.record;
  RunRecord& run = out.run;
  if (!record.samples().empty()) run.next_sample = record.samples().back().sample + 1;
  out.first_cycle = (run.next_sample - 1) / scene.samples_per_cycle;
  if (simulate && !plan.provenance.empty())
    append_provenance(plan.provenance, plan.command + " | started at cycle " + std::to_string(out.first_cycle));
  const auto session_start = std::chrono::steady_clock::now();
  const double session_cpu_start = process_cpu_seconds();
  if (simulate) install_stop_handlers();
  std::int64_t done = out.first_cycle;
  RunStatus status = RunStatus::finished;
  SettleVerdict& verdict = out.verdict;
  while (simulate) {
    if (done % plan.chunk_cycles == 0 || done >= cap) {
      verdict = assess_settling(cycle_states(record, scene.particles), plan.settle);
      std::printf("%s: %lld cycles: %s\n", plan.name.c_str(), static_cast<long long>(done), verdict.reason.c_str());
      std::fflush(stdout);
      if ((verdict.settled && done >= plan.run_on_to) || done >= cap) break;
    }
    scene.cycles = std::min(cap, (done / plan.chunk_cycles + 1) * plan.chunk_cycles);
    RunOptions options;
    options.folder = plan.folder;
    options.resume = true;
    options.save_with_checkpoint = [&](H5File& f) { record.write(f); };
    const std::int64_t last_sample = scene.cycles * scene.samples_per_cycle;
    const RunResult result = run_scene(scene, options, [&](const Simulation& sim, std::int64_t sample, double t) {
      record.observe(sim, sample, t);
      if (sample == last_sample) write_snapshot(plan.folder + "/snapshot", sim, t);
    });
    run = result.record;
    done = static_cast<std::int64_t>(run.cycles.size());
    status = result.status;
    if (status == RunStatus::interrupted) break;
  }
  out.status = status;
  out.cycles = done;
  // Interrupted, or analysed without running: the verdict describes the cycles
  // done so far, and a point not at a check goes on when it is run again.
  const bool interrupted = status == RunStatus::interrupted;
  if (interrupted || !simulate) {
    verdict = assess_settling(cycle_states(record, scene.particles), plan.settle);
    if (interrupted || (out.cycles % plan.chunk_cycles != 0 && out.cycles < cap)) {
      verdict.settled = false;
      verdict.reason = std::string(interrupted ? "interrupted" : "analysed between checks,") + " at cycle " +
                       std::to_string(out.cycles) + "; so far: " + verdict.reason;
    }
  }
  if (std::filesystem::exists(cp)) {
    const H5File f = H5File::open_read(cp);
    if (run.cycles.empty()) run = read_run_record(f);  // not run here
    out.diagnostics = read_diagnostics(f);
  }
  out.session_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
  out.session_cpu = process_cpu_seconds() - session_cpu_start;
  // CPU beside wall, over the same span: a session (one thread) whose CPU falls
  // short of its wall shared its core or was paused.
  if (simulate && !plan.provenance.empty())
    append_provenance(plan.provenance, plan.command + " | cycles " + std::to_string(out.first_cycle) + " -> " +
                                           std::to_string(done) + " | wall so far " + fixed(run.wall_seconds, 0) +
                                           " s | this session: wall " + fixed(out.session_wall, 0) + " s, CPU " +
                                           fixed(out.session_cpu, 0) + " s | " + verdict.reason);
  return out;
}

void write_recent_fields(const std::string& path, const std::string& label, const Scene& scene,
                         const LayerRecord& record, std::int64_t cycles) {
  const std::int64_t newest = record.kept().empty() ? 0 : record.kept().back().sample;
  const std::int64_t S = record.samples_per_cycle();
  write_fields(path, label, scene, record, [&](std::int64_t sample) { return sample > newest - cycles * S; });
}

void write_fields_at_phase(const std::string& path, const std::string& label, const Scene& scene,
                           const LayerRecord& record, std::int64_t phase) {
  const std::int64_t S = record.samples_per_cycle(), stride = record.field_stride();
  write_fields(path, label, scene, record, [&](std::int64_t sample) { return (sample % S) / stride == phase; });
}

std::string cycle_states_csv(const std::vector<CycleState>& states) {
  std::ostringstream sc;
  sc.precision(6);
  sc << "cycle,strongest_phase,pattern,lambda,q2,q4,q6,contrast,peak_fraction,plate_contacts,contacts_per_particle,"
        "landings\n";
  for (const CycleState& s : states) {
    sc << s.cycle << ',' << s.strongest_phase << ',' << to_string(s.pattern_class) << ','
       << s.pattern.wavelength.wavelength << ',' << s.pattern.symmetry.q2 << ',' << s.pattern.symmetry.q4 << ','
       << s.pattern.symmetry.q6 << ',' << s.pattern.contrast << ',' << number_or_empty(s.pattern.peak_fraction) << ','
       << s.plate_contacts << ',' << s.contacts_per_particle << ',';
    for (std::size_t i = 0; i < s.landings.size(); ++i) sc << (i ? " " : "") << s.landings[i];
    sc << '\n';
  }
  return sc.str();
}

std::vector<CycleState> read_cycle_states_csv(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  std::vector<CycleState> states(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    CycleState& s = states[r];
    s.cycle = static_cast<std::int64_t>(t.number(r, "cycle"));
    s.strongest_phase = static_cast<std::int64_t>(t.number(r, "strongest_phase"));
    s.pattern_class = pattern_from_string(t.cell(r, "pattern"));
    s.pattern.wavelength.wavelength = t.number(r, "lambda");
    s.pattern.wavelength.found = std::isfinite(s.pattern.wavelength.wavelength);
    s.pattern.symmetry = {t.number(r, "q2"), t.number(r, "q4"), t.number(r, "q6")};
    s.pattern.contrast = t.number(r, "contrast");
    s.pattern.peak_fraction = t.cell(r, "peak_fraction").empty() ? std::numeric_limits<double>::quiet_NaN()
                                                                   : t.number(r, "peak_fraction");
    s.plate_contacts = static_cast<std::uint64_t>(t.number(r, "plate_contacts"));
    s.contacts_per_particle = t.number(r, "contacts_per_particle");
    std::istringstream landings(t.cell(r, "landings"));
    for (double x; landings >> x;) s.landings.push_back(x);
  }
  return states;
}

std::string layer_trace_csv(const Scene& scene, const LayerRecord& record, std::int64_t cycles) {
  std::ostringstream tr;
  tr.precision(10);
  tr << "# drive period T = " << scene.period() << " sqrt(D/g), amplitude A = " << scene.drive().amplitude
     << " D; layer_bottom is the " << kLayerBottomPercentile << " % percentile of sphere bottoms\n"
     << "sample,time,phase_over_T,plate_height,plate_velocity,layer_bottom,layer_mean,plate_contacts\n";
  const std::int64_t S = record.samples_per_cycle();
  const auto& samples = record.samples();
  const std::int64_t last = samples.empty() ? 0 : samples.back().sample;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const LayerSample& s = samples[i];
    if (s.sample <= last - cycles * S) continue;
    const std::uint64_t plate = i ? s.counts.plate - samples[i - 1].counts.plate : s.counts.plate;
    tr << s.sample << ',' << s.time << ',' << static_cast<double>(s.sample % S) / static_cast<double>(S) << ','
       << s.plate_height << ',' << s.plate_velocity << ',' << s.layer_bottom << ',' << s.layer_mean << ',' << plate
       << '\n';
  }
  return tr.str();
}

namespace {

// The positive number after `key` in a trace's first line.
double number_after(const std::string& line, const std::string& key, const std::string& path) {
  const auto at = line.find(key);
  if (at == std::string::npos) throw std::runtime_error(path + ": first line names no '" + key + "'");
  const char* begin = line.c_str() + at + key.size();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v) || v <= 0.0)
    throw std::runtime_error(path + ": no positive number after '" + key + "'");
  return v;
}

}  // namespace

double LayerTrace::gamma() const { return 4.0 * pi * pi * amplitude / (period * period) / gravity; }

LayerTrace read_layer_trace(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  if (table.comments().empty()) throw std::runtime_error(path + ": no comment line");
  LayerTrace tr;
  tr.path = path;
  tr.period = number_after(table.comments().front(), "T = ", path);
  tr.amplitude = number_after(table.comments().front(), "A = ", path);
  tr.time = table.numbers("time");
  tr.phase = table.numbers("phase_over_T");
  tr.plate = table.numbers("plate_height");
  tr.bottom = table.numbers("layer_bottom");
  if (tr.time.size() < 3) throw std::runtime_error(path + ": fewer than 3 samples");
  return tr;
}

double window_wavelength_spread(const std::vector<CycleState>& states, const WindowSummary& w) {
  double sum = 0.0, sum2 = 0.0;
  std::int64_t n = 0;
  for (const CycleState& s : states) {
    if (s.cycle < w.first_cycle || s.cycle >= w.first_cycle + w.cycles) continue;
    const double l = s.pattern.wavelength.wavelength;
    if (!std::isfinite(l)) continue;
    sum += l;
    sum2 += l * l;
    ++n;
  }
  if (n < 2) return 0.0;
  const double mean = sum / static_cast<double>(n);
  return std::sqrt(std::max(0.0, (sum2 - static_cast<double>(n) * mean * mean) / static_cast<double>(n - 1)));
}

void append_provenance(const std::string& path, const std::string& what) {
  std::ofstream prov(path, std::ios::app);
  prov << utc_timestamp() << " | " << what << " | commit " << build_commit() << " | " << machine_class() << '\n';
}

bool rewrite_row_cells(const std::string& row_path, const std::string& provenance_path,
                       const std::vector<std::pair<std::string, std::string>>& cells, const std::string& command) {
  const CsvTable row = CsvTable::read(row_path);
  std::string changes;
  CsvRow updated;
  for (const std::string& column : row.header()) {
    std::string cell = row.cell(0, column);
    for (const auto& [name, text] : cells)
      if (name == column && text != cell) {
        changes += (changes.empty() ? "" : ", ") + column + " " + cell + " -> " + text;
        cell = text;
      }
    updated.add(column, cell);
  }
  if (changes.empty()) return false;
  write_text_atomically(row_path, updated.header() + "\n" + updated.line() + "\n");
  append_provenance(provenance_path, changes + " from its committed states (" + command + "); every other cell unchanged");
  return true;
}

}  // namespace granular
