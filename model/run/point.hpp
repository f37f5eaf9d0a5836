#pragma once
// A point: one scene run until its layer has settled (settling.hpp) or its
// cycle cap, resuming from its run folder, and what it writes besides that
// folder. Figure 1's panels and every sweep's points (sweep.hpp) are points.
//
// The loop runs the scene in chunks of chunk_cycles cycles and applies the
// settle rule at chunk boundaries (and at the cap) only, so that a resumed
// point stops at exactly the cycle an uninterrupted one does. The layer record
// (layer_record.hpp) lives in the checkpoint, so the two always agree.
//
// Run folder (docs/scenes.md, "The runner"): checkpoint.h5 (with /layer),
// cycles.csv, scene.toml, lock, and snapshot.h5 + snapshot.xdmf (the spheres at
// the end of the latest chunk, for ParaView).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/observe/layer_record.hpp"
#include "model/observe/settling.hpp"
#include "model/run/run.hpp"

namespace granular {

struct PointPlan {
  std::string name;    // in messages: "panel b", "f_star0.44_seed1"
  Scene scene;         // scene.cycles is the cap
  std::string folder;  // the run folder
  SettleCriterion settle;
  std::int64_t chunk_cycles = 10;
  std::int64_t run_on_to = 0;  // once settled, run on to this many cycles (at most the cap); 0: stop there
  // A file that gets a line (append_provenance) when a session starts, so that
  // a session killed outright still names the commit that computed its cycles,
  // and one when it ends: command, cycles, wall and CPU times, the verdict.
  std::string provenance;  // "": none
  std::string command;     // as typed, for those lines
  // The point's row of results, written by its caller after each session. A
  // run that would start from cycle 0 while this row exists (its checkpoint
  // gone, as in a fresh clone of committed results) is refused: it would
  // replace a finished row with a partial one as it goes.
  std::string row;  // "": none
};

struct PointRun {
  explicit PointRun(LayerRecord r) : record(std::move(r)) {}
  RunStatus status = RunStatus::finished;
  std::int64_t first_cycle = 0;  // cycles done before this session
  std::int64_t cycles = 0;       // cycles done now
  LayerRecord record;
  RunRecord run;            // the cycle log, over every session
  Diagnostics diagnostics;  // over the whole run, from its latest checkpoint
  // The rule applied to the cycles done. Not settled when interrupted, or when
  // analysed (simulate = false) between two checks: the reason then says so.
  SettleVerdict verdict;
  double session_wall = 0.0, session_cpu = 0.0;  // s, this call's
};

// Runs (simulate = true) or only reads (false: from the latest checkpoint,
// which must exist) one point. Running holds the run folder's lock (waiting for
// another process that holds it) and prints a line per check on stdout.
[[nodiscard]] PointRun run_point(const PointPlan& plan, bool simulate);

// Holds an exclusive lock on folder/lock while it lives, waiting for it if
// another process holds it (make -j can start a point twice), so that a run
// folder has one writer at a time.
class FolderLock {
 public:
  explicit FolderLock(const std::string& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

// ---- What a point writes, from its record (each file written atomically) ----

// The kept fields of the last `cycles` cycles at every field phase (HDF5,
// float32 kept to 1e-2 D and deflated: /heights [samples, n, n] in D, /sample,
// /time), with the
// scene and the record's geometry as attributes; `label` names the point.
void write_recent_fields(const std::string& path, const std::string& label, const Scene& scene,
                         const LayerRecord& record, std::int64_t cycles);
// The decimals (in D) a point's height fields are kept to.
inline constexpr int kPointHeightDecimals = 2;
// The kept fields at one field phase (oldest first), the same layout.
void write_fields_at_phase(const std::string& path, const std::string& label, const Scene& scene,
                           const LayerRecord& record, std::int64_t phase);
// One row per cycle: strongest phase, class, lambda, Q2/Q4/Q6, contrast, peak
// fraction, plate contacts, contacts per sphere, the layer's landings.
[[nodiscard]] std::string cycle_states_csv(const std::vector<CycleState>& states);
// The states back from such a file (to six digits, as written), for judging a
// committed history by the settle rule without its checkpoint.
[[nodiscard]] std::vector<CycleState> read_cycle_states_csv(const std::string& path);
// The plate and the layer bottom at every sample of the last `cycles` cycles
// (Figure 4, the flights of experiments/gamma_c2): every point writes its last
// kLayerTraceCycles, which hold four flights of an f/4 layer.
inline constexpr std::int64_t kLayerTraceCycles = 8;
[[nodiscard]] std::string layer_trace_csv(const Scene& scene, const LayerRecord& record, std::int64_t cycles);
// Such a file read back: the drive period and amplitude of its first line and
// its columns. Throws std::runtime_error naming the file if the first line
// lacks either number or fewer than 3 samples follow.
struct LayerTrace {
  std::string path;
  double period = 0.0, amplitude = 0.0;  // T, sqrt(D/g); A, D
  std::vector<double> time, phase, plate, bottom;  // sqrt(D/g); the plate's phase t/T mod 1; D; D
  [[nodiscard]] double gamma() const;  // 4 pi^2 A / (g T^2)
};
[[nodiscard]] LayerTrace read_layer_trace(const std::string& path);
// The standard deviation of the per-cycle wavelength over the verdict's window (D; 0 for one cycle).
[[nodiscard]] double window_wavelength_spread(const std::vector<CycleState>& states, const WindowSummary& w);
// Appends "date | what | commit | machine" to a provenance file.
void append_provenance(const std::string& path, const std::string& what);
// A point's one-row file (NAME.row.csv) rewritten with some cells replaced
// (column -> new text), atomically, and a line in its provenance naming each
// cell that changed and the command. Returns whether any cell changed.
bool rewrite_row_cells(const std::string& row_path, const std::string& provenance_path,
                       const std::vector<std::pair<std::string, std::string>>& cells, const std::string& command);

}  // namespace granular
