// pattern_calibration: the calibration table of classify_pattern_at, printed as
// it appears in the header comment of model/observe/pattern.hpp.
//
// For each box (n cells of side 1: L = n) and each lambda / L of the table, it
// draws --fields noisy ideal stripes, squares and hexagons and --disordered
// disordered rings (model/observe/pattern_calibration.hpp, synthetic fields only), and
// prints the ideal Q_m, the smallest rho_m of each noisy ideal family (its own m)
// and how many of them the rule classifies correctly, the 95th percentile of
// rho_m over the disordered fields, the fraction of them with rho_m >= the
// threshold (regardless of the rule's order and wavelength limits), and the
// fraction the rule classifies as each pattern (the false-positive rates).
// Rows with lambda < 4 cells are skipped (the smoothing takes most of such a
// pattern, and Figure 1 has none). A second table per box gives the peak power
// fraction F (spectrum.hpp) of the same fields, and of --rough rough surfaces
// (no pattern) for each correlation length of --lengths: whether a field has a
// wavelength at all; a third, how often the rule calls flat a pattern laid on a
// rough surface, by the ratio of their contrasts.
//
//   pattern_calibration [--sizes 100 40] [--fields 100] [--disordered 600] [--seed 1]
//                       [--fractions 0.05 0.1 ... 0.4] [--jitter 0.05]
//                       [--rough 200] [--lengths 0 0.5 1 1.5 2 3]
//
// Deterministic for given options (granular::Random); about 5 minutes at the
// defaults on one core.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "model/observe/pattern.hpp"
#include "model/observe/pattern_calibration.hpp"
#include "model/io/provenance.hpp"

using namespace granular;

int main(int argc, char** argv) {
  CLI::App app{"pattern_calibration: the calibration table of classify_pattern_at"};
  std::vector<int> sizes{100, 40};
  int fields = 100, disordered = 600;
  std::uint64_t seed = 1;
  std::vector<double> wavelength_fractions{0.05, 0.1, 0.14, 0.2, 0.25, 0.3, 0.32, 0.34, 0.4};
  double jitter = kCalibrationWavelengthJitter;
  int rough = 200;
  std::vector<double> lengths{0.0, 0.5, 1.0, 1.5, 2.0, 3.0};
  app.add_option("--sizes", sizes, "cells per side n of each box (cell side 1, L = n)")->check(CLI::Range(8, 1000));
  app.add_option("--fields", fields, "noisy ideal fields per pattern and row")->check(CLI::Range(1, 100000));
  app.add_option("--disordered", disordered, "disordered fields per row")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "base seed (row seed = seed * 1000 + n * 100 + row index)");
  app.add_option("--fractions", wavelength_fractions, "the rows' lambda / L")->check(CLI::Range(0.01, 0.7));
  app.add_option("--jitter", jitter, "relative wavelength spread of the fields of a row (+-)")
      ->check(CLI::Range(0.0, 0.2));
  app.add_option("--rough", rough, "rough surfaces per correlation length")->check(CLI::Range(1, 100000));
  app.add_option("--lengths", lengths, "correlation lengths of the rough surfaces, in D")->check(CLI::Range(0.0, 20.0));
  CLI11_PARSE(app, argc, argv);

  std::printf("# pattern_calibration --fields %d --disordered %d --seed %llu --jitter %.3g (commit %s)\n", fields,
              disordered, static_cast<unsigned long long>(seed), jitter, build_commit().c_str());
  std::printf("# thresholds rho2 >= %.2f, rho4 >= %.2f, rho6 >= %.2f; lambda/L <= %.2f (hexagons %.2f)\n",
              kStripesMinRho2, kSquaresMinRho4, kHexagonsMinRho6, kMaxWavelengthFraction,
              kMaxHexagonWavelengthFraction);
  for (int n : sizes) {
    std::printf("#\n# L = %d D, n = %d cells: %d noisy fields per pattern, %d disordered per row\n", n, n, fields,
                disordered);
    std::printf("# lam/L  L/lam   lam | ideal Q2   Q4   Q6 | noisy min rho  s    q    h | correct s/q/h"
                " | disord. p95 rho2 rho4 rho6 | rho>=t %%  2    4    6 | classified %% s    q    h   any\n");
    int index = 0;
    std::vector<CalibrationRow> rows;
    for (double fraction : wavelength_fractions) {
      const std::uint64_t row_seed =
          seed * 1000 + static_cast<std::uint64_t>(n) * 100 + static_cast<std::uint64_t>(index++);
      if (fraction * n < 4.0) continue;
      const CalibrationRow row = calibration_row(fraction, n, 1.0, fields, disordered, row_seed, jitter);
      const CalibrationPopulation& d = row.disordered;
      const double any = 1.0 - d.fraction_classified_as(Pattern::disordered) - d.fraction_classified_as(Pattern::flat);
      std::printf("  %5.2f %5.2f %5.1f |     %.2f %.2f %.2f |            %.2f %.2f %.2f | %3d/%3d/%3d   "
                  " |                %.2f %.2f %.2f |      %4.1f %4.1f %4.1f |         %4.1f %4.1f %4.1f %4.1f\n",
                  fraction, 1.0 / fraction, row.wavelength(), row.ideal.q2, row.ideal.q4, row.ideal.q6,
                  row.stripes.rho_min(2), row.squares.rho_min(4), row.hexagons.rho_min(6),
                  row.stripes.classified_as(Pattern::stripes), row.squares.classified_as(Pattern::squares),
                  row.hexagons.classified_as(Pattern::hexagons), d.rho_quantile(2, 0.95), d.rho_quantile(4, 0.95),
                  d.rho_quantile(6, 0.95), 100 * d.fraction_passing(2, kStripesMinRho2),
                  100 * d.fraction_passing(4, kSquaresMinRho4), 100 * d.fraction_passing(6, kHexagonsMinRho6),
                  100 * d.fraction_classified_as(Pattern::stripes), 100 * d.fraction_classified_as(Pattern::squares),
                  100 * d.fraction_classified_as(Pattern::hexagons), 100 * any);
      std::fflush(stdout);
      rows.push_back(row);
    }
    std::printf("# peak power fraction F: smallest of each noisy ideal family; "
                "disordered rings: 5th percentile, smallest\n");
    std::printf("# lam/L   lam | noisy min F  s    q    h | disord. p05  min\n");
    for (const CalibrationRow& row : rows)
      std::printf("  %5.2f %5.1f |            %.2f %.2f %.2f |         %.2f %.2f\n", row.wavelength_fraction,
                  row.wavelength(), row.stripes.peak_fraction_quantile(0.0), row.squares.peak_fraction_quantile(0.0),
                  row.hexagons.peak_fraction_quantile(0.0), row.disordered.peak_fraction_quantile(0.05),
                  row.disordered.peak_fraction_quantile(0.0));
    std::printf("# rough surfaces (%d per length): F median, 95th percentile, largest; "
                "%% with a wavelength <= %.2f L\n",
                rough, kMaxWavelengthFraction);
    std::printf("# length D | F median  p95  max | lam <= %.2f L %% | F < %.2f %%\n", kMaxWavelengthFraction,
                kMinPeakFraction);
    int length_index = 0;
    for (double length : lengths) {
      const CalibrationPopulation p = rough_surface_population(
          length, n, 1.0, rough, seed * 1000 + static_cast<std::uint64_t>(n) * 100 + 50 + length_index++);
      const auto resolved = std::count_if(p.fields.begin(), p.fields.end(), [&](const CalibratedField& f) {
        return f.observables.wavelength.found && f.observables.wavelength.wavelength <= kMaxWavelengthFraction * n;
      });
      // Their contrast is arbitrary, so the F clause alone, not the whole rule.
      const auto without_wavelength = std::count_if(p.fields.begin(), p.fields.end(), [](const CalibratedField& f) {
        return f.observables.peak_fraction < kMinPeakFraction;
      });
      std::printf("  %8.2f |     %.2f %.2f %.2f |         %5.1f |   %5.1f\n", length,
                  p.peak_fraction_quantile(0.5), p.peak_fraction_quantile(0.95), p.peak_fraction_quantile(1.0),
                  100.0 * static_cast<double>(resolved) / static_cast<double>(p.fields.size()),
                  100.0 * static_cast<double>(without_wavelength) / static_cast<double>(p.fields.size()));
      std::fflush(stdout);
    }
    // Patterns under a rough top: the weakest still found.
    constexpr double kRoughTopLength = 1.0;  // D
    const std::vector<double> ratios{0.5, 0.7, 1.0, 1.5, 2.0}, fractions{0.14, 0.27, 0.34};
    std::printf("# patterns on a rough surface (l = %.1f D), %d each of stripes, squares, hexagons per cell:"
                " %% called flat\n# contrast ratio |", kRoughTopLength, rough / 10);
    for (double fraction : fractions) std::printf(" lam/L %.2f |", fraction);
    std::printf("\n");
    for (double ratio : ratios) {
      std::printf("  %14.1f |", ratio);
      for (double fraction : fractions) {
        Random rng(seed * 1000 + static_cast<std::uint64_t>(n) * 100 + 80 +
                   static_cast<std::uint64_t>(std::lround(ratio * 10 + fraction * 1000)));
        int flat = 0, total = 0;
        for (Pattern pattern : {Pattern::stripes, Pattern::squares, Pattern::hexagons})
          for (int i = 0; i < rough / 10; ++i, ++total)
            flat += calibrate_field(pattern_on_rough_surface(pattern, fraction * n, ratio, kRoughTopLength, n, 1.0,
                                                             rng)).classified == Pattern::flat;
        std::printf("      %5.1f |", 100.0 * flat / total);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  return 0;
}
