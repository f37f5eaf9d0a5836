// one_ball: the four transition claims of Bizon et al. (1998) (configs/claims.csv:
// gamma-c, fss, gamma-c2, fss2) checked on the one-ball model of their heuristics
// (model/theory/one_ball.hpp: a completely inelastic ball on the plate; Gamma
// alone, lengths in A, times in T), in milliseconds.
//
//   one_ball [--out DIR]        (make one-ball; DIR defaults to data/one_ball)
//
// What is computed (every value from the model's own flights, by root finding):
//   gamma-c   the least Gamma with t_d <= t_g on the period-1 orbit (marginal_gamma_c;
//             the header says why this, and not the paper's full picture, which the
//             ball cannot fly); beside it the Gamma of a landing at the plate's
//             lowest point (the paper's first condition alone).
//   fss       f* = sqrt(Gamma d / A) / (2 pi) at Gamma = 3: the frequency at which d,
//             the distance the ball falls from its apogee to its landing on the
//             periodic orbit there (period 1), equals the depth H (d = H with
//             A = Gamma g / (2 pi f)^2). The paper's d is g T^2 / 8.
//   gamma-c2  the Gamma at which the apogee of the period-2 flight falls at the
//             plate's lowest point (marginal_gamma_c2); beside it the apogee's
//             height above the plate there (the paper's "about 3.4A") and the
//             paper's formula (2 pi)^2 / (2 h / A) fed with that height.
//   fss2      as fss at Gamma = 6 (period 2, one flight in two cycles); the paper's
//             d is g T^2 / 2.
// Outputs, written atomically:
//   DIR/summary.csv   one row per compared quantity: claim, quantity, unit, the
//                     paper's value, the model's, difference, relative difference,
//                     tolerance, verdict, whether the row decides the claim, wall ms,
//                     the definition, commit and machine;
//   DIR/flights.csv   the one-ball bifurcation diagram: for Gamma = 1.00 .. 8.00 in
//                     steps of 0.01, one row per flight of the periodic orbit
//                     (the last 64 flights searched when it does not repeat).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "model/io/atomic_file.hpp"
#include "model/io/provenance.hpp"
#include "model/theory/one_ball.hpp"

using namespace granular;
using namespace granular::theory;

namespace {

constexpr double pi = std::numbers::pi;

// The tolerance: theory::kHeuristicTolerance (model/theory/one_ball.hpp says
// why). The difference is printed beside every verdict.
constexpr double kRelativeTolerance = theory::kHeuristicTolerance;

struct Comparison {
  std::string claim, quantity, unit;
  double paper = 0.0;
  std::string paper_source;
  double model = 0.0;
  bool decides = false;
  double wall_ms = 0.0;
  std::string definition;
};

double wall_ms_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string number(double v, int significant = 10) {
  if (!std::isfinite(v)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", significant, v);
  return text;
}

// A CSV row built beside its column names; a cell holding a comma is quoted.
struct Cells {
  std::vector<std::string> columns, values;
  Cells& add(const std::string& column, const std::string& value) {
    columns.push_back(column);
    values.push_back(value.find(',') == std::string::npos ? value : '"' + value + '"');
    return *this;
  }
  static std::string joined(const std::vector<std::string>& cells) {
    std::string line;
    for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
    return line;
  }
};

// The one flight of the periodic orbit at this Gamma (period `cycles`, one flight).
ResponseFlight single_flight_orbit(double gamma, int cycles) {
  const OneBallResponse r = one_ball_response(gamma);
  if (r.period_cycles != cycles || r.flights.size() != 1)
    throw std::runtime_error("one_ball: at Gamma " + number(gamma) + " the orbit is not one flight every " +
                             std::to_string(cycles) + " cycles (period " + std::to_string(r.period_cycles) + ", " +
                             std::to_string(r.flights.size()) + " flights)");
  return r.flights.front();
}

std::string flights_csv() {
  std::ostringstream o;
  o << "# The one-ball model (model/theory/one_ball.hpp): a completely inelastic ball on the plate "
       "z_p = A sin(2 pi f t), from rest at t = 0; phases in drive cycles (t/T), heights in A above the plate's "
       "mid-stroke, velocities in A omega. One row per flight of the periodic orbit; period_cycles 0: no repeat "
       "within 20000 flights (the last 64 flights searched are listed). fstar_fall_equals_depth = "
       "sqrt(Gamma fall/A)/(2 pi), the f* at which the fall from apogee to landing equals H.\n";
  o << "gamma,period_cycles,flights_per_period,flight,takeoff_phase,landing_phase,flight_time_over_T,td_over_T,"
       "tg_over_T,apogee_phase,apogee_height_over_A,apogee_above_plate_over_A,fall_over_A,"
       "impact_velocity_over_A_omega,sticks,fstar_fall_equals_depth\n";
  for (int i = 100; i <= 800; ++i) {
    const double gamma = i / 100.0;
    const OneBallResponse r = one_ball_response(gamma);
    const std::size_t per_period = r.period_cycles > 0 ? r.flights.size() : 0;
    if (r.flights.empty()) {
      o << number(gamma, 4) << ',' << r.period_cycles << ",0,,,,,,,,,,,,,\n";
      continue;
    }
    for (std::size_t k = 0; k < r.flights.size(); ++k) {
      const ResponseFlight& f = r.flights[k];
      o << number(gamma, 4) << ',' << r.period_cycles << ',' << per_period << ',' << k << ','
        << number(f.flight.takeoff_phase) << ',' << number(f.flight.landing_phase) << ','
        << number(f.flight.flight_time) << ',' << number(f.t_d) << ',' << number(f.t_g) << ','
        << number(f.flight.apogee_phase) << ',' << number(f.flight.apogee_height) << ','
        << number(f.flight.apogee_above_plate) << ',' << number(f.flight.fall) << ','
        << number(f.flight.impact_velocity) << ',' << (f.flight.sticks ? 1 : 0) << ','
        << number(fstar_where_fall_equals_depth(gamma, f.flight.fall)) << '\n';
    }
  }
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"one_ball: the transition claims of Bizon et al. (1998) on the one-ball model"};
  std::string out = "data/one_ball";
  app.add_option("--out", out, "the output folder");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<Comparison> rows;
    const std::string paper = "Bizon et al., PRL 80, 57 (1998), Transitions";

    // gamma-c
    MarginalTrajectory onset, lowest;
    const double ms_c = wall_ms_of([&] {
      onset = marginal_gamma_c();
      lowest = marginal_landing_at_plate_minimum();
    });
    if (onset.orbit_cycles != 1 || std::abs(td_minus_tg(onset.root.gamma, 1)) > 1e-10)
      throw std::runtime_error("one_ball: Gamma_c is not a period-1 orbit with t_d = t_g");
    rows.push_back({"gamma-c", "Gamma_c: least Gamma with t_d <= t_g (period 1)", "1", pi * pi / 4.0,
                    paper + ": Gamma_c = (2 pi)^2/16 ~ 2.47", onset.root.gamma, true, ms_c,
                    "root of landing_minus_next_takeoff(Gamma, 1): the flight from phi_0 lasts one cycle, "
                    "t_d = t_g = T/2"});
    rows.push_back({"gamma-c", "Gamma of a landing at the plate's lowest point (period 1)", "1", pi * pi / 4.0,
                    paper + ": the collision at the plate's lowest point", lowest.root.gamma, false, ms_c,
                    "root of landing_at_plate_minimum; there t_d = " + number(lowest.t_d, 4) +
                        " T, t_g = " + number(lowest.t_g, 4) + " T"});

    // fss
    ResponseFlight at3;
    const double ms_ss = wall_ms_of([&] { at3 = single_flight_orbit(3.0, 1); });
    rows.push_back({"fss", "f*_ss: fall from apogee to landing = H, at Gamma = 3", "1", 1.0 / std::sqrt(8.0),
                    paper + ": f*_ss = 1/sqrt(8) ~ 0.35", fstar_where_fall_equals_depth(3.0, at3.flight.fall), true,
                    ms_ss,
                    "sqrt(Gamma d/A)/(2 pi), d = " + number(at3.flight.fall, 6) + " A the fall on the period-1 "
                    "orbit (t_g = " + number(at3.t_g, 6) + " T)"});

    // gamma-c2
    MarginalTrajectory c2;
    const double ms_c2 = wall_ms_of([&] { c2 = marginal_gamma_c2(); });
    if (c2.orbit_cycles != 2) throw std::runtime_error("one_ball: Gamma_c2 is not on a period-2 orbit");
    const double h = c2.flight.apogee_above_plate;
    rows.push_back({"gamma-c2", "Gamma_c2: apogee at the plate's lowest point (period 2)", "1",
                    4.0 * pi * pi / 6.8, paper + ": Gamma_c2 = (2 pi)^2/6.8 ~ 5.81", c2.root.gamma, true, ms_c2,
                    "root of apogee_at_plate_minimum; t_d = " + number(c2.t_d, 4) + " T, t_g = " +
                        number(c2.t_g, 4) + " T, fall " + number(c2.flight.fall, 4) + " A"});
    rows.push_back({"gamma-c2", "apogee height above the plate there", "A", 3.4,
                    paper + ": the bottom reaches about 3.4A", h, false, ms_c2,
                    "apogee_above_plate at Gamma_c2 (" + number(c2.flight.apogee_height, 6) +
                        " A above mid-stroke)"});
    rows.push_back({"gamma-c2", "(2 pi)^2/(2 h/A) with the model's h", "1", 4.0 * pi * pi / 6.8,
                    paper + ": 3.4A = g T^2/2", 4.0 * pi * pi / (2.0 * h), false, ms_c2,
                    "the paper's formula fed with the model's apogee height; not the model's own marginal Gamma"});

    // fss2
    ResponseFlight at6;
    const double ms_ss2 = wall_ms_of([&] { at6 = single_flight_orbit(6.0, 2); });
    rows.push_back({"fss2", "f*_ss2: fall from apogee to landing = H, at Gamma = 6", "1", 1.0 / std::sqrt(2.0),
                    paper + ": f*_ss2 = 1/sqrt(2) ~ 0.71", fstar_where_fall_equals_depth(6.0, at6.flight.fall),
                    true, ms_ss2,
                    "sqrt(Gamma d/A)/(2 pi), d = " + number(at6.flight.fall, 6) + " A the fall on the period-2 "
                    "orbit (t_g = " + number(at6.t_g, 6) + " T)"});

    // The table.
    const std::string commit = build_commit(), machine = machine_class();
    std::ostringstream csv;
    csv << "# one_ball (make one-ball): the transition claims on the one-ball model "
           "(model/theory/one_ball.hpp); Gamma and f* are dimensionless, heights in A; tolerance "
        << kRelativeTolerance << " of the paper's value (experiments/one_ball.cpp says why); the row with "
           "decides = yes gives the claim's verdict\n";
    std::printf("%-9s %-58s %9s %9s %9s %7s %8s %-9s %6s\n", "claim", "quantity", "paper", "model", "diff",
                "rel", "tol", "verdict", "ms");
    bool first = true;
    for (const Comparison& c : rows) {
      const double difference = c.model - c.paper;
      const double relative = difference / c.paper;
      const double tolerance = kRelativeTolerance * std::abs(c.paper);
      const std::string verdict = std::abs(difference) <= tolerance ? "agrees" : "differs";
      Cells row;
      row.add("claim", c.claim)
          .add("quantity", c.quantity)
          .add("unit", c.unit)
          .add("paper_value", number(c.paper))
          .add("paper_source", c.paper_source)
          .add("model_value", number(c.model))
          .add("difference", number(difference))
          .add("relative_difference", number(relative, 6))
          .add("tolerance", number(tolerance, 6))
          .add("verdict", verdict)
          .add("decides", c.decides ? "yes" : "no")
          .add("wall_ms", number(c.wall_ms, 4))
          .add("definition", c.definition)
          .add("commit", commit)
          .add("machine", machine);
      if (first) csv << Cells::joined(row.columns) << '\n';
      first = false;
      csv << Cells::joined(row.values) << '\n';
      std::printf("%-9s %-58s %9.5f %9.5f %+9.5f %+6.1f%% %8.5f %-9s %6.3f\n",
                  c.decides ? c.claim.c_str() : "", c.quantity.c_str(), c.paper, c.model, difference,
                  100.0 * relative, tolerance, c.decides ? verdict.c_str() : ("(" + verdict + ")").c_str(),
                  c.wall_ms);
    }

    std::printf("(a verdict in parentheses is a row beside the claim's; tolerance %.0f %% of the paper's value)\n",
                100.0 * kRelativeTolerance);
    std::printf("\nmarginal trajectories (phases in cycles, heights in A above mid-stroke):\n");
    const auto show = [](const char* name, const MarginalTrajectory& m) {
      std::printf("  %s: Gamma %.12f (residual %.1e), orbit of %d cycles and %zu flight(s)\n"
                  "      landing %.6f, apogee %.6f at %.4f A (%.4f A above the plate), fall %.4f A, "
                  "t_d %.6f T, t_g %.6f T\n",
                  name, m.root.gamma, m.root.residual, m.orbit_cycles, m.orbit_flights, m.flight.landing_phase,
                  m.flight.apogee_phase, m.flight.apogee_height, m.flight.apogee_above_plate, m.flight.fall, m.t_d,
                  m.t_g);
    };
    show("Gamma_c (t_d = t_g onset)", onset);
    show("landing at the plate's minimum", lowest);
    show("Gamma_c2 (apogee at plate minimum)", c2);
    std::printf("  at Gamma_c, t_d - t_g = %.1e. At Gamma_c2 the ball lands back at its take-off height as the "
                "plate stops leaving it (phase 3/2 - phi_0), grazing",
                td_minus_tg(onset.root.gamma, 1));
    if (c2.orbit_flights > 1)
      std::printf("; the orbit there adds a flight of %.1e cycles before it sticks",
                  one_ball_response(c2.root.gamma).flights.back().flight.flight_time);
    std::printf(".\n  cost of the four claims: %.3f ms of wall time\n", ms_c + ms_ss + ms_c2 + ms_ss2);

    std::filesystem::create_directories(out);
    std::string flights;
    const double ms_flights = wall_ms_of([&] { flights = flights_csv(); });
    write_text_atomically(out + "/summary.csv", csv.str());
    write_text_atomically(out + "/flights.csv", flights);
    std::printf("\n%s/summary.csv written; %s/flights.csv (Gamma 1.00 .. 8.00 by 0.01) in %.1f ms\n", out.c_str(),
                out.c_str(), ms_flights);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "one_ball: %s\n", e.what());
    return 2;
  }
}
