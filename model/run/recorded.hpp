#pragma once
// The recorded wavelengths of a sweep that steps one parameter (the epsilon
// fit, the friction sensitivity): which rows of its summary count, and the
// relative change of the wavelength between two of them.
#include <functional>
#include <map>
#include <string>

#include "model/io/csv_table.hpp"
#include "model/run/sweep.hpp"

namespace granular {

// A row of a sweep's summary.csv is recorded when it says it settled or it
// ran its cap (sweep.hpp's point_recorded, read from the summary).
[[nodiscard]] bool row_recorded(const CsvTable& summary, std::size_t row);

// The depth N = H/D of a row: a sweep's depth column, or, for a Figure 1 panel
// (which has none), from its P in its box.
[[nodiscard]] double row_depth(const CsvTable& summary, std::size_t row);

struct RecordedWavelength {
  std::string pattern;                  // "flat": no wavelength
  double lambda = 0.0, spread = 0.0;    // D; spread: over the last settle window
};

// The rows of a sweep's summary.csv that are recorded (settled, or at their
// cap) with at least min_cycles cycles, keyed by `parameter` of their point's
// scene; only the rows whose scene `include` accepts (all, if it is empty).
// Prints one line per row included, recorded or not, as the claims report them.
std::map<double, RecordedWavelength> recorded_wavelengths(const Sweep& sweep, const CsvTable& summary,
                                                          double min_cycles,
                                                          const std::function<double(const Scene&)>& parameter,
                                                          const std::function<bool(const Scene&)>& include = {});

struct RelativeChange {
  double value = 0.0, error = 0.0;  // 1 - to/from, and its standard error from the two spreads
};
[[nodiscard]] RelativeChange relative_drop(const RecordedWavelength& from, const RecordedWavelength& to);

}  // namespace granular
