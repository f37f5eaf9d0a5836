#pragma once
// A continuous two-piece line through (x, y) with weights 1/sigma^2: the fit
// that locates where a curve changes slope (Figure 2's kink near f* = 0.5, in
// log lambda* against log f*).
//
//   y = a + b1 (x - xb)  for x <  xb
//   y = a + b2 (x - xb)  for x >= xb
//
// For each trial break xb (a grid of `steps` values spanning the interior of
// the data, so each piece holds at least min_side points) a, b1, b2 are the
// weighted linear least squares solution, chi2(xb) its weighted residual; xb
// is the trial of least chi2. Its interval: the trials with chi2 <= chi2_min
// + scale, where scale = max(1, chi2_min / (n - 4)) (the usual Delta chi2 = 1,
// widened by the reduced chi2 when the sigmas understate the scatter). The
// slopes' standard errors are those of the linear fit at the best xb, scaled
// the same way. A pure function of its arguments.
#include <span>

namespace granular {

struct BrokenLineFit {
  double break_x = 0.0, break_low = 0.0, break_high = 0.0;  // best xb and its interval
  double intercept = 0.0;                                    // a: y at the break
  double slope_below = 0.0, slope_above = 0.0;               // b1, b2
  double slope_below_error = 0.0, slope_above_error = 0.0;
  double chi2 = 0.0;  // at the best xb
  int points = 0;
};

// Throws std::invalid_argument unless x, y, sigma have the same size, sigma > 0,
// x is increasing, and there are at least 2 min_side + 1 points (min_side >= 2).
[[nodiscard]] BrokenLineFit fit_broken_line(std::span<const double> x, std::span<const double> y,
                                            std::span<const double> sigma, int min_side = 2, int steps = 2000);

}  // namespace granular
