#pragma once
// What is recorded of the layer while a scene runs: the time series behind
// Figures 1 and 4 (docs/scenes.md, "Layer record"). A LayerRecord is an Observer of
// run_scene (run.hpp), written into every checkpoint file (group /layer), so
// that it always ends at the checkpoint's sample and an interrupted and resumed
// run records exactly what an uninterrupted one does.
//
// At every sample s (t = s T / samples_per_cycle, phase s mod samples_per_cycle):
//   the plate's height and velocity; the layer bottom, the kLayerBottomPercentile
//   percentile of the sphere bottoms z - d/2 (1 %: the lowest of 60000 spheres
//   but 600, so a few rattlers left on the plate while the layer flies do not
//   count); the layer's mean centre height; and the cumulative contacts by kind.
// At every field_stride-th sample (the field phases, 32 per cycle when
// samples_per_cycle = 64): the pattern observables of the height field
// (height_field.hpp, pattern.hpp), and the field itself as float, kept for the
// last kept_cycles cycles only (a 100 x 100 field is 40 kB).
#include <cstdint>
#include <string>
#include <vector>

#include "model/io/hdf5_file.hpp"
#include "model/observe/pattern.hpp"
#include "model/engine/simulation.hpp"

namespace granular {

inline constexpr double kLayerBottomPercentile = 1.0;
inline constexpr std::int64_t kFieldPhases = 32;  // height fields per cycle (docs/scenes.md, Layer record)
inline constexpr std::int64_t kKeptCycles = 8;    // cycles of fields kept: the correlation 4 cycles apart needs 5

struct LayerSample {
  std::int64_t sample = 0;
  double time = 0.0;            // sqrt(D/g)
  double plate_height = 0.0;    // D
  double plate_velocity = 0.0;  // sqrt(gD)
  double layer_bottom = 0.0;    // D, absolute (the plate's frame is z - plate_height)
  double layer_mean = 0.0;      // D, mean sphere centre height
  EventCounts counts;           // cumulative since t = 0
};

struct FieldSample {
  std::int64_t sample = 0;
  double time = 0.0;
  PatternObservables pattern;  // as read back, wavenumber is 2 pi / wavelength
};

struct KeptField {
  std::int64_t sample = 0;
  std::vector<float> heights;  // row-major n x n, smoothed, mean removed (HeightField::heights), D
};

class LayerRecord {
 public:
  // field_stride must divide samples_per_cycle; kept_cycles >= 1.
  LayerRecord(std::int64_t samples_per_cycle, std::int64_t field_stride, std::int64_t kept_cycles);

  // The Observer of run_scene.
  void observe(const Simulation& sim, std::int64_t sample, double t);

  // Writes the whole record under group (docs/scenes.md, "Layer record").
  void write(H5File& file, const std::string& group = "/layer") const;
  // Reads a record written by write() with the same layout. Throws
  // std::runtime_error if the layout differs or the record does not end at
  // sample next_sample - 1 (a checkpoint's RunRecord::next_sample).
  void read(const H5File& file, std::int64_t next_sample, const std::string& group = "/layer");
  // The record of a checkpoint file, in the layout it was taken with.
  [[nodiscard]] static LayerRecord from_checkpoint(const H5File& checkpoint, const std::string& group = "/layer");

  [[nodiscard]] std::int64_t samples_per_cycle() const { return samples_per_cycle_; }
  [[nodiscard]] std::int64_t field_stride() const { return field_stride_; }
  [[nodiscard]] std::int64_t field_phases() const { return samples_per_cycle_ / field_stride_; }
  [[nodiscard]] int cells_per_side() const { return cells_per_side_; }
  [[nodiscard]] double cell_side() const { return cell_side_; }
  [[nodiscard]] const std::vector<LayerSample>& samples() const { return samples_; }
  [[nodiscard]] const std::vector<FieldSample>& fields() const { return fields_; }
  [[nodiscard]] const std::vector<KeptField>& kept() const { return kept_; }

  // The kept field of a sample, if it is still kept.
  [[nodiscard]] const KeptField* kept_field(std::int64_t sample) const;
  // A kept field as a HeightField (for field_correlation and the spectrum).
  [[nodiscard]] HeightField as_height_field(const KeptField& field) const;
  // The field phase of a sample: (sample mod samples_per_cycle) / field_stride.
  [[nodiscard]] std::int64_t field_phase(std::int64_t sample) const {
    return (sample % samples_per_cycle_) / field_stride_;
  }
  // The kept fields at one field phase, oldest first.
  [[nodiscard]] std::vector<HeightField> kept_at_phase(std::int64_t phase) const;

 private:
  std::int64_t samples_per_cycle_, field_stride_, kept_cycles_;
  int cells_per_side_ = 0;
  double cell_side_ = 0.0;
  std::vector<LayerSample> samples_;
  std::vector<FieldSample> fields_;
  std::vector<KeptField> kept_;
};

// The record a run folder continues with: the one its checkpoint holds when
// resuming from one, else a fresh record of kFieldPhases fields per cycle.
// Throws std::invalid_argument if samples_per_cycle is not a multiple of
// kFieldPhases, std::runtime_error if the checkpoint holds no record.
LayerRecord open_layer_record(const Scene& scene, const std::string& checkpoint_file, bool resume);

// The percentile (0..100) of values, by the nearest-rank rule on a copy.
double percentile(std::vector<double> values, double percent);

}  // namespace granular
