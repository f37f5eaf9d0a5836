#include "model/theory/one_ball.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace granular::theory {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// Brackets narrower than this (in phase, cycles) end the landing search.
constexpr double landing_phase_resolution = 1e-14;
// And in Gamma, the marginal roots.
constexpr double gamma_resolution = 1e-13;
// A computed take-off phase phi_0 + k may lie this far outside the leave window.
constexpr double takeoff_rounding = 1e-12;

void require_finite_gamma(double gamma, const char* who) {
  if (!std::isfinite(gamma)) throw std::invalid_argument(std::string(who) + ": Gamma is not finite");
}

double fractional_part(double phase) { return phase - std::floor(phase); }

// 1 - cos d and d - sin d without cancellation (series below |d| = 0.5,
// truncation error below 1e-19 relative).
double one_minus_cos(double d) {
  const double h = std::sin(0.5 * d);
  return 2.0 * h * h;
}

double identity_minus_sin(double d) {
  if (std::abs(d) >= 0.5) return d - std::sin(d);
  const double d2 = d * d;
  double term = d * d2 / 6.0;  // d^3 / 3!
  double sum = term;
  for (int k = 5; k <= 19; k += 2) {
    term *= -d2 / static_cast<double>((k - 1) * k);
    sum += term;
  }
  return sum;
}

// The gap of one flight as a function of the drive phase delta (radians) since take-off.
struct FlightGap {
  double sin_start, cos_start, inverse_gamma;

  [[nodiscard]] double gap(double d) const {
    return sin_start * one_minus_cos(d) + cos_start * identity_minus_sin(d) - 0.5 * inverse_gamma * d * d;
  }
  [[nodiscard]] double gap_rate(double d) const {
    return sin_start * std::sin(d) + cos_start * one_minus_cos(d) - inverse_gamma * d;
  }
};

struct SolverDeleter {
  void operator()(gsl_root_fsolver* s) const { gsl_root_fsolver_free(s); }
};

double call_function(double x, void* f) { return (*static_cast<const std::function<double(double)>*>(f))(x); }

// Brent's method on [lo, hi] with f(lo), f(hi) of strictly opposite signs, until the
// bracket is narrower than `resolution`. The caller guarantees the signs, so that
// GSL's error handler (abort by default) is never reached.
double brent(const std::function<double(double)>& f, double lo, double hi, double resolution) {
  std::unique_ptr<gsl_root_fsolver, SolverDeleter> solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent));
  if (!solver) throw std::runtime_error("one_ball: gsl_root_fsolver_alloc failed");
  gsl_function function{&call_function, const_cast<std::function<double(double)>*>(&f)};
  if (gsl_root_fsolver_set(solver.get(), &function, lo, hi) != GSL_SUCCESS)
    throw std::runtime_error("one_ball: Brent's bracket rejected");
  for (int iteration = 0; iteration < 300; ++iteration) {
    if (gsl_root_fsolver_iterate(solver.get()) != GSL_SUCCESS)
      throw std::runtime_error("one_ball: Brent iteration failed");
    const double x_lo = gsl_root_fsolver_x_lower(solver.get());
    const double x_hi = gsl_root_fsolver_x_upper(solver.get());
    if (x_hi - x_lo < resolution) return gsl_root_fsolver_root(solver.get());
  }
  // Below the resolution of the doubles near the root the bracket stops shrinking.
  return gsl_root_fsolver_root(solver.get());
}

// The first root of the gap on [a, b] (radians since take-off), given G(a) > 0;
// nullopt if G stays positive there. `convex`: G'' >= 0 on [a, b], else G'' <= 0.
std::optional<double> first_root_on(const FlightGap& g, double a, double b, bool convex) {
  const double resolution = two_pi * landing_phase_resolution;
  const std::function<double(double)> gap = [&g](double d) { return g.gap(d); };
  double end = b;
  if (convex) {
    // G' increases on [a, b]: G falls only until the root of G', then rises.
    const double rate_a = g.gap_rate(a);
    if (rate_a >= 0.0) return std::nullopt;
    const double rate_b = g.gap_rate(b);
    if (rate_b > 0.0) {
      const std::function<double(double)> rate = [&g](double d) { return g.gap_rate(d); };
      end = brent(rate, a, b, resolution);  // the minimum of G
    }
  }
  const double gap_end = g.gap(end);
  if (gap_end > 0.0) return std::nullopt;  // concave: {G >= 0} holds [a, b]; convex: G(min) > 0
  if (gap_end == 0.0) return end;          // a landing exactly at the end (or a tangent touch at the minimum)
  return brent(gap, a, end, resolution);
}

// Radians since take-off to the landing, for a take-off at theta_s (radians in [0, 2 pi)).
double landing_delta(double gamma, double theta_s) {
  const double theta_0 = std::asin(1.0 / gamma);
  const FlightGap g{std::sin(theta_s), std::cos(theta_s), 1.0 / gamma};
  // G <= 1 + y_s + u_s d - d^2 / (2 Gamma): negative beyond this.
  const double bound =
      gamma * (g.cos_start + std::sqrt(g.cos_start * g.cos_start + 2.0 * (1.0 + g.sin_start) / gamma));
  // From take-off to the end of its leave window, G is convex with G(0) = G'(0) = 0: no root.
  // (theta_s < pi - theta_0 is checked by the caller; max() only guards its rounding.)
  double a = std::max(0.0, std::numbers::pi - theta_0 - theta_s);
  if (!(g.gap(a) > 0.0)) return a;  // a take-off at the window's very end: lands at once, to rounding
  while (a <= bound + two_pi) {
    const double concave_end = a + 2.0 * theta_0 + std::numbers::pi;  // pi - theta_0 -> 2 pi + theta_0
    if (const auto root = first_root_on(g, a, concave_end, false)) return *root;
    const double convex_end = concave_end + std::numbers::pi - 2.0 * theta_0;  // -> 3 pi - theta_0
    if (const auto root = first_root_on(g, concave_end, convex_end, true)) return *root;
    a = convex_end;
  }
  throw std::runtime_error("one_ball: no landing within the flight bound (Gamma " + std::to_string(gamma) + ")");
}

}  // namespace

std::optional<double> takeoff_phase(double gamma) {
  require_finite_gamma(gamma, "takeoff_phase");
  if (gamma <= 1.0) return std::nullopt;
  return std::asin(1.0 / gamma) / two_pi;
}

bool plate_leaves_ball(double gamma, double phase) {
  const auto phi_0 = takeoff_phase(gamma);
  if (!phi_0 || !std::isfinite(phase)) return false;
  const double p = fractional_part(phase);
  return p >= *phi_0 && p < 0.5 - *phi_0;
}

std::optional<double> next_takeoff_phase(double gamma, double phase) {
  if (!std::isfinite(phase)) throw std::invalid_argument("next_takeoff_phase: phase is not finite");
  const auto phi_0 = takeoff_phase(gamma);
  if (!phi_0) return std::nullopt;
  if (plate_leaves_ball(gamma, phase)) return phase;
  return std::ceil(phase - *phi_0) + *phi_0;
}

BallFlight ball_flight(double gamma, double takeoff_phase_cycles) {
  require_finite_gamma(gamma, "ball_flight");
  const auto phi_0 = takeoff_phase(gamma);
  if (!phi_0) throw std::invalid_argument("ball_flight: Gamma <= 1, the ball never leaves the plate");
  if (!std::isfinite(takeoff_phase_cycles)) throw std::invalid_argument("ball_flight: take-off phase not finite");
  double cycle = std::floor(takeoff_phase_cycles);
  double p = takeoff_phase_cycles - cycle;
  if (!plate_leaves_ball(gamma, takeoff_phase_cycles)) {
    // A computed phi_0 + k may round to just below phi_0 (or, from below, to 1 - tiny).
    const double below = *phi_0 - p, wrapped = *phi_0 + 1.0 - p;
    if (below >= 0.0 && below <= takeoff_rounding) {
      p = *phi_0;
    } else if (wrapped >= 0.0 && wrapped <= takeoff_rounding) {
      p = *phi_0;
      cycle += 1.0;
    } else {
      throw std::invalid_argument("ball_flight: the plate does not leave the ball at phase " +
                                  std::to_string(takeoff_phase_cycles));
    }
  }
  const double start = cycle + p;
  const double theta_s = two_pi * p;
  const double delta_l = landing_delta(gamma, theta_s);
  const FlightGap g{std::sin(theta_s), std::cos(theta_s), 1.0 / gamma};

  BallFlight f;
  f.gamma = gamma;
  f.takeoff_phase = start;
  f.takeoff_height = g.sin_start;
  f.takeoff_velocity = g.cos_start;
  f.flight_time = delta_l / two_pi;
  f.landing_phase = start + f.flight_time;
  // The highest point in flight: the parabola's vertex if it lies in the flight.
  const double vertex = gamma * g.cos_start;
  const double delta_a = g.cos_start <= 0.0 ? 0.0 : std::min(vertex, delta_l);
  f.apogee_phase = start + delta_a / two_pi;
  f.apogee_height = g.sin_start + g.cos_start * delta_a - 0.5 * delta_a * delta_a / gamma;
  f.apogee_above_plate = f.apogee_height - std::sin(theta_s + delta_a);
  f.landing_height = std::sin(theta_s + delta_l);
  f.fall = f.apogee_height - f.landing_height;
  f.impact_velocity = g.gap_rate(delta_l);
  f.sticks = !plate_leaves_ball(gamma, f.landing_phase);
  return f;
}

double landing_phase(double gamma, double takeoff) { return ball_flight(gamma, takeoff).landing_phase; }

double flight_time(double gamma, double takeoff) { return ball_flight(gamma, takeoff).flight_time; }

namespace {

// The nearest integer n to x, and whether x lies within tolerance of it.
bool near_integer(double x, double tolerance, long& n) {
  const double r = std::round(x);
  n = static_cast<long>(r);
  return std::abs(x - r) <= tolerance;
}

ResponseFlight with_times(const BallFlight& f, double previous_landing) {
  return {f, f.apogee_phase - previous_landing, f.landing_phase - f.apogee_phase};
}

BallFlight shifted(BallFlight f, double cycles) {
  f.takeoff_phase -= cycles;
  f.landing_phase -= cycles;
  f.apogee_phase -= cycles;
  return f;
}

}  // namespace

OneBallResponse one_ball_response(double gamma, const ResponseOptions& options) {
  require_finite_gamma(gamma, "one_ball_response");
  if (!std::isfinite(options.start_phase)) throw std::invalid_argument("one_ball_response: start phase not finite");
  if (options.max_flights < 1 || options.max_period_flights < 1)
    throw std::invalid_argument("one_ball_response: max_flights and max_period_flights must be >= 1");
  if (!(options.converged_tolerance > 0.0 && options.converged_tolerance <= options.same_state_tolerance &&
        options.same_state_tolerance < 0.5))
    throw std::invalid_argument("one_ball_response: need 0 < converged_tolerance <= same_state_tolerance < 0.5");

  OneBallResponse r;
  r.gamma = gamma;
  const auto first = next_takeoff_phase(gamma, options.start_phase);
  if (!first) {
    r.period_cycles = 1;
    return r;
  }
  r.leaves_plate = true;

  std::vector<BallFlight> flights;
  std::vector<double> takeoffs{*first};  // s_0 .. s_k, and s_{k+1} once flight k has landed
  std::vector<bool> from_rest{!plate_leaves_ball(gamma, options.start_phase)};  // flight k left at phi_0 + j
  // Whether take-offs begin .. begin + span repeat every `shift` flights, `cycles` cycles on.
  const auto repeats = [&](std::size_t begin, std::size_t span, std::size_t shift, long cycles, double tolerance) {
    for (std::size_t i = begin; i + shift <= begin + span; ++i) {
      long n = 0;
      if (!near_integer(takeoffs[i + shift] - takeoffs[i], tolerance, n) || n != cycles) return false;
    }
    return true;
  };
  while (flights.size() < options.max_flights) {
    flights.push_back(ball_flight(gamma, takeoffs.back()));
    const BallFlight& f = flights.back();
    takeoffs.push_back(f.sticks ? *next_takeoff_phase(gamma, f.landing_phase) : f.landing_phase);
    from_rest.push_back(f.sticks);

    // The least m whose last m + 1 take-offs each repeat the one m earlier, n cycles on.
    const std::size_t last = takeoffs.size() - 1;
    for (std::size_t m = 1; m <= options.max_period_flights && 2 * m <= last; ++m) {
      long n = 0;
      if (!near_integer(takeoffs[last] - takeoffs[last - m], options.converged_tolerance, n) || n < 1) continue;
      if (!repeats(last - 2 * m, 2 * m, m, n, options.converged_tolerance)) continue;
      // The period: flights begin .. begin + m - 1, reduced to the least divisor that repeats them.
      std::size_t begin = last - m;
      for (std::size_t d = 1; d < m; ++d) {
        if (m % d != 0 || (n * static_cast<long>(d)) % static_cast<long>(m) != 0) continue;
        const long n_d = n * static_cast<long>(d) / static_cast<long>(m);
        if (n_d >= 1 && repeats(begin, m, d, n_d, options.same_state_tolerance)) {
          begin = last - d;
          n = n_d;
          m = d;
          break;
        }
      }
      // Start the period at a flight that leaves at phi_0, if any.
      std::size_t lead = 0;
      for (std::size_t i = 0; i < m; ++i)
        if (from_rest[begin + i]) {
          lead = i;
          break;
        }
      r.period_cycles = static_cast<int>(n);
      r.flights_searched = flights.size();
      r.transient_flights = begin;
      const double origin = std::floor(flights[begin + lead].takeoff_phase);
      std::vector<BallFlight> period;
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t j = begin + (lead + i) % m;
        const double wrap = lead + i >= m ? static_cast<double>(n) : 0.0;  // the next period's copy
        period.push_back(shifted(flights[j], origin - wrap));
      }
      for (std::size_t i = 0; i < m; ++i) {
        const double previous_landing =
            i > 0 ? period[i - 1].landing_phase : period[m - 1].landing_phase - static_cast<double>(n);
        r.flights.push_back(with_times(period[i], previous_landing));
      }
      return r;
    }
  }
  // No repeat: keep the last flights, each with the landing before it.
  r.period_cycles = 0;
  r.flights_searched = flights.size();
  r.transient_flights = flights.size();
  const std::size_t keep = std::min(options.chaotic_flights_kept, flights.size() - 1);
  for (std::size_t j = flights.size() - keep; j < flights.size(); ++j)
    r.flights.push_back(with_times(flights[j], flights[j - 1].landing_phase));
  return r;
}

std::optional<GammaRoot> find_gamma_root(const std::function<double(double)>& residual, double lo, double hi,
                                         double scan_step) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi && scan_step > 0.0))
    throw std::invalid_argument("find_gamma_root: need finite lo < hi and scan_step > 0");
  std::size_t evaluations = 0;
  const std::function<double(double)> counted = [&](double gamma) {
    ++evaluations;
    return residual(gamma);
  };
  double a = lo, fa = counted(a);
  if (fa == 0.0) return GammaRoot{a, fa, evaluations};
  const auto steps = static_cast<long>(std::ceil((hi - lo) / scan_step));
  for (long i = 1; i <= steps; ++i) {
    const double b = i == steps ? hi : lo + static_cast<double>(i) * scan_step;
    const double fb = counted(b);
    if ((fa < 0.0) != (fb < 0.0) || fb == 0.0) {
      const double root = fb == 0.0 ? b : brent(counted, a, b, gamma_resolution);
      return GammaRoot{root, residual(root), evaluations};
    }
    a = b;
    fa = fb;
  }
  return std::nullopt;
}

BallFlight flight_from_rest(double gamma) {
  const auto phi_0 = takeoff_phase(gamma);
  if (!phi_0) throw std::invalid_argument("flight_from_rest: Gamma <= 1, the ball never leaves the plate");
  return ball_flight(gamma, *phi_0);
}

namespace {
// x - (k + offset) for the nearest such k.
double from_nearest(double x, double offset) { return (x - offset) - std::round(x - offset); }
}  // namespace

double landing_at_plate_minimum(double gamma) { return from_nearest(flight_from_rest(gamma).landing_phase, 0.75); }

double td_minus_tg(double gamma, int cycles_between_landings) {
  if (cycles_between_landings < 1) throw std::invalid_argument("td_minus_tg: cycles between landings < 1");
  const BallFlight f = flight_from_rest(gamma);
  return 2.0 * f.apogee_phase - 2.0 * f.landing_phase + static_cast<double>(cycles_between_landings);
}

double landing_minus_next_takeoff(double gamma, int cycles) {
  if (cycles < 1) throw std::invalid_argument("landing_minus_next_takeoff: cycles < 1");
  const BallFlight f = flight_from_rest(gamma);
  return f.landing_phase - (f.takeoff_phase + static_cast<double>(cycles));
}

double apogee_at_plate_minimum(double gamma) { return from_nearest(flight_from_rest(gamma).apogee_phase, 0.75); }

std::optional<MarginalTrajectory> marginal_trajectory(const std::function<double(double)>& residual, double lo,
                                                      double hi, double scan_step) {
  const auto root = find_gamma_root(residual, lo, hi, scan_step);
  if (!root) return std::nullopt;
  MarginalTrajectory m;
  m.root = *root;
  m.flight = flight_from_rest(root->gamma);
  const OneBallResponse orbit = one_ball_response(root->gamma);
  m.orbit_cycles = orbit.period_cycles;
  m.orbit_flights = orbit.flights.size();
  const double previous_landing = m.flight.landing_phase - static_cast<double>(m.orbit_cycles);
  m.t_d = m.orbit_cycles > 0 ? m.flight.apogee_phase - previous_landing : std::nan("");
  m.t_g = m.orbit_cycles > 0 ? m.flight.landing_phase - m.flight.apogee_phase : std::nan("");
  return m;
}

namespace {
MarginalTrajectory required(std::optional<MarginalTrajectory> m, const char* what) {
  if (!m) throw std::runtime_error(std::string("one_ball: no root for ") + what);
  return *m;
}
}  // namespace

MarginalTrajectory marginal_gamma_c() {
  return required(marginal_trajectory([](double g) { return landing_minus_next_takeoff(g, 1); }, 1.01, 3.7, 0.01),
                  "Gamma_c (a flight of one cycle)");
}

MarginalTrajectory marginal_landing_at_plate_minimum() {
  return required(marginal_trajectory(landing_at_plate_minimum, 1.01, 3.7, 0.01), "the landing at the plate's minimum");
}

MarginalTrajectory marginal_gamma_c2() {
  return required(marginal_trajectory(apogee_at_plate_minimum, 1.01, 7.5, 0.01), "Gamma_c2 (the apogee at the plate's minimum)");
}

double fstar_where_fall_equals_depth(double gamma, double fall) {
  if (!(gamma > 0.0 && std::isfinite(gamma)) || !(fall >= 0.0 && std::isfinite(fall)))
    throw std::invalid_argument("fstar_where_fall_equals_depth: need Gamma > 0 and fall >= 0");
  return std::sqrt(gamma * fall) / two_pi;
}

}  // namespace granular::theory
