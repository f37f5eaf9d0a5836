#include "model/observe/layer_record.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "model/engine/units.hpp"

namespace granular {

double percentile(std::vector<double> values, double percent) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  const double rank = std::ceil(percent / 100.0 * static_cast<double>(values.size()));
  const auto k = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

LayerRecord::LayerRecord(std::int64_t samples_per_cycle, std::int64_t field_stride, std::int64_t kept_cycles)
    : samples_per_cycle_(samples_per_cycle), field_stride_(field_stride), kept_cycles_(kept_cycles) {
  if (samples_per_cycle < 1 || field_stride < 1 || samples_per_cycle % field_stride != 0)
    throw std::invalid_argument("layer record: field_stride must divide samples_per_cycle");
  if (kept_cycles < 1) throw std::invalid_argument("layer record: kept_cycles must be at least 1");
}

void LayerRecord::observe(const Simulation& sim, std::int64_t sample, double t) {
  const Particles& ps = sim.particles();
  const std::vector<Vec3> r = sim.positions_at(t);
  const std::size_t n = ps.size();
  std::vector<double> x(n), y(n), z(n), d(n), bottom(n);
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = r[i].x();
    y[i] = r[i].y();
    z[i] = r[i].z();
    d[i] = 2.0 * ps[i].radius;
    bottom[i] = z[i] - ps[i].radius;
    mean += z[i];
  }
  const PlateDrive& drive = sim.drive();
  samples_.push_back({sample, t, drive.height(t), drive.velocity(t), percentile(bottom, kLayerBottomPercentile),
                      mean / static_cast<double>(n), sim.counts()});
  if (sample % field_stride_ != 0) return;

  const HeightField field = height_field(x, y, z, d, drive.height(t), sim.scene().box);
  cells_per_side_ = field.cells_per_side;
  cell_side_ = field.cell_side;
  fields_.push_back({sample, t, measure_pattern(field)});
  kept_.push_back({sample, std::vector<float>(field.heights.begin(), field.heights.end())});
  const std::int64_t oldest = sample - kept_cycles_ * samples_per_cycle_;
  std::erase_if(kept_, [&](const KeptField& k) { return k.sample <= oldest; });
}

const KeptField* LayerRecord::kept_field(std::int64_t sample) const {
  const auto it = std::find_if(kept_.begin(), kept_.end(), [&](const KeptField& k) { return k.sample == sample; });
  return it == kept_.end() ? nullptr : &*it;
}

HeightField LayerRecord::as_height_field(const KeptField& field) const {
  HeightField h;
  h.cells_per_side = cells_per_side_;
  h.cell_side = cell_side_;
  h.heights.assign(field.heights.begin(), field.heights.end());
  return h;
}

LayerRecord LayerRecord::from_checkpoint(const H5File& f, const std::string& group) {
  if (!f.has(group)) throw std::runtime_error(f.path() + " holds no layer record (group " + group + ")");
  LayerRecord record(f.read_attribute<std::int64_t>(group, "samples_per_cycle"),
                     f.read_attribute<std::int64_t>(group, "field_stride"),
                     f.read_attribute<std::int64_t>(group, "kept_cycles"));
  record.read(f, f.read_attribute<std::int64_t>("/", "next_sample"), group);
  return record;
}

LayerRecord open_layer_record(const Scene& scene, const std::string& checkpoint_file, bool resume) {
  if (scene.samples_per_cycle % kFieldPhases != 0)
    throw std::invalid_argument("a layer record needs scene key 'run.samples_per_cycle' a multiple of " +
                                std::to_string(kFieldPhases) + ", not " + std::to_string(scene.samples_per_cycle));
  LayerRecord record(scene.samples_per_cycle, scene.samples_per_cycle / kFieldPhases, kKeptCycles);
  if (resume && std::filesystem::exists(checkpoint_file)) {
    const H5File f = H5File::open_read(checkpoint_file);
    if (!f.has("/layer"))
      throw std::runtime_error(checkpoint_file + " holds no layer record: the run was made without one; "
                               "resume it without recording, or start it afresh in another folder");
    record.read(f, f.read_attribute<std::int64_t>("/", "next_sample"));
  }
  return record;
}

std::vector<HeightField> LayerRecord::kept_at_phase(std::int64_t phase) const {
  std::vector<HeightField> out;
  for (const KeptField& k : kept_)
    if (field_phase(k.sample) == phase) out.push_back(as_height_field(k));
  return out;
}

namespace {

template <class Row, class T>
std::vector<T> column(const std::vector<Row>& rows, auto get) {
  std::vector<T> out;
  out.reserve(rows.size());
  for (const Row& row : rows) out.push_back(static_cast<T>(get(row)));
  return out;
}

}  // namespace

void LayerRecord::write(H5File& f, const std::string& group) const {
  const std::string prefix = group + "/";
  f.create_group(group);
  f.set_attribute(group, "samples_per_cycle", samples_per_cycle_);
  f.set_attribute(group, "field_stride", field_stride_);
  f.set_attribute(group, "kept_cycles", kept_cycles_);
  f.set_attribute(group, "cells_per_side", std::int64_t{cells_per_side_});
  f.set_attribute(group, "cell_side", cell_side_);
  f.set_attribute(group, "layer_bottom_percentile", kLayerBottomPercentile);

  const std::size_t s = samples_.size();
  const auto samples_column = [&](const char* name, const char* unit, auto get) {
    f.write_dataset<double>(prefix + std::string("samples/") + name, column<LayerSample, double>(samples_, get), {s},
                            {.unit = unit});
  };
  f.write_dataset<std::int64_t>(prefix + "samples/sample",
                                column<LayerSample, std::int64_t>(samples_, [](const LayerSample& r) { return r.sample; }),
                                {s}, {.unit = unit::one});
  samples_column("time", unit::time, [](const LayerSample& r) { return r.time; });
  samples_column("plate_height", unit::length, [](const LayerSample& r) { return r.plate_height; });
  samples_column("plate_velocity", unit::velocity, [](const LayerSample& r) { return r.plate_velocity; });
  samples_column("layer_bottom", unit::length, [](const LayerSample& r) { return r.layer_bottom; });
  samples_column("layer_mean", unit::length, [](const LayerSample& r) { return r.layer_mean; });
  for (const auto& field : EventCounts::fields) {
    // Cumulative counts (exact restore) and the contacts since the previous sample.
    std::vector<std::uint64_t> total, since(s);
    for (const LayerSample& r : samples_) total.push_back(r.counts.*field.member);
    for (std::size_t i = 0; i < s; ++i) since[i] = i == 0 ? total[0] : total[i] - total[i - 1];
    f.write_dataset<std::uint64_t>(std::string(prefix + "samples/total/") + field.name, total, {s},
                                   {.unit = unit::one});
    f.write_dataset<std::uint64_t>(std::string(prefix + "samples/since_previous/") + field.name, since, {s},
                                   {.unit = unit::one});
  }

  const std::size_t g = fields_.size();
  const auto pattern_column = [&](const char* name, const char* unit, auto get) {
    f.write_dataset<double>(prefix + std::string("patterns/") + name, column<FieldSample, double>(fields_, get), {g},
                            {.unit = unit});
  };
  f.write_dataset<std::int64_t>(prefix + "patterns/sample",
                                column<FieldSample, std::int64_t>(fields_, [](const FieldSample& r) { return r.sample; }),
                                {g}, {.unit = unit::one});
  pattern_column("time", unit::time, [](const FieldSample& r) { return r.time; });
  pattern_column("lambda", unit::length, [](const FieldSample& r) { return r.pattern.wavelength.wavelength; });
  pattern_column("q2", unit::one, [](const FieldSample& r) { return r.pattern.symmetry.q2; });
  pattern_column("q4", unit::one, [](const FieldSample& r) { return r.pattern.symmetry.q4; });
  pattern_column("q6", unit::one, [](const FieldSample& r) { return r.pattern.symmetry.q6; });
  pattern_column("contrast", unit::length, [](const FieldSample& r) { return r.pattern.contrast; });
  pattern_column("peak_fraction", unit::one, [](const FieldSample& r) { return r.pattern.peak_fraction; });

  const std::size_t k = kept_.size(), cells = static_cast<std::size_t>(cells_per_side_);
  std::vector<float> heights;
  heights.reserve(k * cells * cells);
  for (const KeptField& field : kept_) heights.insert(heights.end(), field.heights.begin(), field.heights.end());
  f.write_dataset<std::int64_t>(prefix + "fields/sample",
                                column<KeptField, std::int64_t>(kept_, [](const KeptField& r) { return r.sample; }), {k},
                                {.unit = unit::one});
  f.write_dataset<float>(prefix + "fields/heights", heights, {k, cells, cells}, {.compress = true, .unit = unit::length});
}

void LayerRecord::read(const H5File& f, std::int64_t next_sample, const std::string& group) {
  const std::string prefix = group + "/";
  const std::string& path = f.path();
  if (f.read_attribute<std::int64_t>(group, "samples_per_cycle") != samples_per_cycle_ ||
      f.read_attribute<std::int64_t>(group, "field_stride") != field_stride_ ||
      f.read_attribute<std::int64_t>(group, "kept_cycles") != kept_cycles_)
    throw std::runtime_error(path + ": the layer record was taken with another sampling layout");
  cells_per_side_ = static_cast<int>(f.read_attribute<std::int64_t>(group, "cells_per_side"));
  cell_side_ = f.read_attribute<double>(group, "cell_side");

  const auto doubles = [&](const std::string& name) { return f.read_dataset<double>(name).values; };
  const auto sample = f.read_dataset<std::int64_t>(prefix + "samples/sample").values;
  const auto time = doubles(prefix + "samples/time"), plate_height = doubles(prefix + "samples/plate_height"),
             plate_velocity = doubles(prefix + "samples/plate_velocity"), bottom = doubles(prefix + "samples/layer_bottom"),
             mean = doubles(prefix + "samples/layer_mean");
  // Every column as long as its index column, and the samples consecutive,
  // so that a damaged file is refused rather than read past its end.
  const auto same_length = [&](std::size_t n, std::size_t expected, const std::string& what) {
    if (n != expected)
      throw std::runtime_error(path + ": layer record " + what + " holds " + std::to_string(n) + " values, not " +
                               std::to_string(expected));
  };
  for (const auto* column : {&time, &plate_height, &plate_velocity, &bottom, &mean})
    same_length(column->size(), sample.size(), "samples");
  for (std::size_t i = 1; i < sample.size(); ++i)
    if (sample[i] != sample[i - 1] + 1) throw std::runtime_error(path + ": layer record samples are not consecutive");
  samples_.clear();
  for (std::size_t i = 0; i < sample.size() && sample[i] < next_sample; ++i)
    samples_.push_back({sample[i], time[i], plate_height[i], plate_velocity[i], bottom[i], mean[i], {}});
  for (const auto& field : EventCounts::fields) {
    const auto total = f.read_dataset<std::uint64_t>(std::string(prefix + "samples/total/") + field.name).values;
    same_length(total.size(), sample.size(), std::string("samples/total/") + field.name);
    for (std::size_t i = 0; i < samples_.size(); ++i) samples_[i].counts.*field.member = total[i];
  }
  if (samples_.empty() ? next_sample > 1 : samples_.back().sample != next_sample - 1)
    throw std::runtime_error(path + ": the layer record ends at sample " +
                             std::to_string(samples_.empty() ? 0 : samples_.back().sample) +
                             ", not at the checkpoint's sample " + std::to_string(next_sample - 1));

  const auto field_sample = f.read_dataset<std::int64_t>(prefix + "patterns/sample").values;
  const auto ftime = doubles(prefix + "patterns/time"), lambda = doubles(prefix + "patterns/lambda"), q2 = doubles(prefix + "patterns/q2"),
             q4 = doubles(prefix + "patterns/q4"), q6 = doubles(prefix + "patterns/q6"), contrast = doubles(prefix + "patterns/contrast");
  // Records written before the peak fraction was measured lack it: not measured (NaN).
  const auto peak_fraction = f.has(prefix + "patterns/peak_fraction")
                                 ? doubles(prefix + "patterns/peak_fraction")
                                 : std::vector<double>(field_sample.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto* column : {&ftime, &lambda, &q2, &q4, &q6, &contrast, &peak_fraction})
    same_length(column->size(), field_sample.size(), "patterns");
  fields_.clear();
  for (std::size_t i = 0; i < field_sample.size() && field_sample[i] < next_sample; ++i) {
    FieldSample r{field_sample[i], ftime[i], {}};
    r.pattern.wavelength.wavelength = lambda[i];
    r.pattern.wavelength.found = std::isfinite(lambda[i]);
    r.pattern.wavelength.wavenumber = r.pattern.wavelength.found ? 2.0 * pi / lambda[i] : 0.0;
    r.pattern.symmetry = {q2[i], q4[i], q6[i]};
    r.pattern.contrast = contrast[i];
    r.pattern.peak_fraction = peak_fraction[i];
    fields_.push_back(r);
  }

  const auto kept_sample = f.read_dataset<std::int64_t>(prefix + "fields/sample").values;
  const auto heights = f.read_dataset<float>(prefix + "fields/heights").values;
  const std::size_t cells = static_cast<std::size_t>(cells_per_side_) * static_cast<std::size_t>(cells_per_side_);
  same_length(heights.size(), kept_sample.size() * cells, "fields/heights");
  kept_.clear();
  for (std::size_t i = 0; i < kept_sample.size() && kept_sample[i] < next_sample; ++i)
    kept_.push_back({kept_sample[i], std::vector<float>(heights.begin() + static_cast<std::ptrdiff_t>(i * cells),
                                                        heights.begin() + static_cast<std::ptrdiff_t>((i + 1) * cells))});
}

}  // namespace granular
