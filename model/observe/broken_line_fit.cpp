#include "model/observe/broken_line_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace granular {

namespace {

struct LinearFit {
  Eigen::Vector3d p;    // a, b1, b2
  Eigen::Matrix3d cov;  // (A^T W A)^-1
  double chi2;
};

LinearFit fit_at(std::span<const double> x, std::span<const double> y, std::span<const double> sigma, double xb) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d aty = Eigen::Vector3d::Zero();
  const auto row = [&](std::size_t i) {
    const double d = x[i] - xb;
    return Eigen::Vector3d(1.0, d < 0 ? d : 0.0, d < 0 ? 0.0 : d);
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d r = row(i);
    const double w = 1.0 / (sigma[i] * sigma[i]);
    ata += w * r * r.transpose();
    aty += w * y[i] * r;
  }
  LinearFit f;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  f.p = ldlt.solve(aty);
  f.cov = ldlt.solve(Eigen::Matrix3d::Identity());
  f.chi2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = (y[i] - row(i).dot(f.p)) / sigma[i];
    f.chi2 += r * r;
  }
  return f;
}

}  // namespace

BrokenLineFit fit_broken_line(std::span<const double> x, std::span<const double> y, std::span<const double> sigma,
                              int min_side, int steps) {
  const std::size_t n = x.size();
  if (y.size() != n || sigma.size() != n) throw std::invalid_argument("fit_broken_line: x, y, sigma differ in size");
  if (min_side < 2 || n < static_cast<std::size_t>(2 * min_side + 1) || steps < 2)
    throw std::invalid_argument("fit_broken_line: needs min_side >= 2 and at least 2 min_side + 1 points");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(sigma[i] > 0.0)) throw std::invalid_argument("fit_broken_line: every sigma must be > 0");
    if (i && !(x[i] > x[i - 1])) throw std::invalid_argument("fit_broken_line: x must be increasing");
  }
  // Breaks from the min_side-th point to the min_side-th from the end: each piece keeps min_side points.
  const double lo = x[static_cast<std::size_t>(min_side) - 1], hi = x[n - static_cast<std::size_t>(min_side)];
  std::vector<double> trial(static_cast<std::size_t>(steps)), chi2(trial.size());
  std::size_t best = 0;
  for (std::size_t k = 0; k < trial.size(); ++k) {
    trial[k] = lo + (hi - lo) * (static_cast<double>(k) + 0.5) / static_cast<double>(steps);
    chi2[k] = fit_at(x, y, sigma, trial[k]).chi2;
    if (chi2[k] < chi2[best]) best = k;
  }
  const LinearFit f = fit_at(x, y, sigma, trial[best]);
  const double dof = static_cast<double>(n) - 4.0;
  const double scale = std::max(1.0, dof > 0 ? f.chi2 / dof : 1.0);
  BrokenLineFit out;
  out.break_x = trial[best];
  out.break_low = out.break_high = trial[best];
  for (std::size_t k = 0; k < trial.size(); ++k)
    if (chi2[k] <= f.chi2 + scale) {
      out.break_low = std::min(out.break_low, trial[k]);
      out.break_high = std::max(out.break_high, trial[k]);
    }
  out.intercept = f.p[0];
  out.slope_below = f.p[1];
  out.slope_above = f.p[2];
  out.slope_below_error = std::sqrt(scale * f.cov(1, 1));
  out.slope_above_error = std::sqrt(scale * f.cov(2, 2));
  out.chi2 = f.chi2;
  out.points = static_cast<int>(n);
  return out;
}

}  // namespace granular
