#pragma once
// The one-ball model of the heuristics of Bizon et al., PRL 80, 57 (1998),
// "Transitions": the layer as one completely inelastic ball on the plate
// z_p(t) = A sin(2 pi f t) (model/engine/drive.hpp). Pure functions of their
// arguments; no state, no I/O.
//
// Units. The model has one parameter, Gamma = 4 pi^2 f^2 A / g. Written in the
// drive's own units it is free of D, g and f: phases phi = t / T in drive
// cycles (theta = 2 pi phi in radians), heights in A above the plate's
// mid-stroke, velocities in A omega (omega = 2 pi f). Then
//   plate       y_p(theta) = sin theta,   its acceleration -sin theta (in A omega^2),
//   gravity     -1/Gamma                   (g = A omega^2 / Gamma).
// To convert: t = phi T, z = y A with A = Gamma g / omega^2, v = u A omega.
//
// The ball.
//   Resting on the plate it leaves when the plate's acceleration falls below
//   -g, i.e. sin theta > 1/Gamma: the leave window [theta_0, pi - theta_0)
//   mod 2 pi with theta_0 = asin(1/Gamma), entered at the take-off phase
//     phi_0 = asin(1/Gamma) / (2 pi)            (Gamma > 1; none for Gamma <= 1).
//   It leaves with the plate's height and velocity, y_s = sin theta_s,
//   u_s = cos theta_s, and flies ballistically:
//     y(theta) = y_s + u_s delta - delta^2 / (2 Gamma),   delta = theta - theta_s.
//   It lands at the first root delta_L > 0 of the gap
//     G(delta) = y(theta) - sin theta
//              = sin theta_s (1 - cos delta) + cos theta_s (delta - sin delta) - delta^2 / (2 Gamma)
//   (written in these forms so that no digits cancel near take-off), and sticks
//   (completely inelastic: it takes the plate's velocity). If it lands inside the
//   leave window it leaves again at once; otherwise it rides the plate to the
//   next phi_0 + k.
//
// Finding the landing (first root, never missed). G(0) = G'(0) = 0 and
//   G''(delta) = sin(theta_s + delta) - 1/Gamma,
// whose sign is known in closed form: G is convex on the leave windows and
// concave between them. This bound on G'' brackets the first root:
//   - from take-off to the end of the current leave window G is convex with
//     G(0) = G'(0) = 0, so G > 0 there: no landing;
//   - on a concave interval [a, b] with G(a) > 0, the set {G >= 0} is an
//     interval, so there is a root iff G(b) <= 0, and then exactly one, in [a, b];
//   - on a convex interval [a, b] with G(a) > 0, G' increases: no root if
//     G'(a) >= 0; otherwise G falls to its minimum at the root m of G' (or at b),
//     and there is a root iff G(m) <= 0, exactly one, in [a, m].
// The intervals are visited in order; the flight is bounded, since
//   G(delta) <= 1 + sin theta_s + cos theta_s delta - delta^2 / (2 Gamma) < 0
// beyond the positive root of the right-hand side. Roots of G (and of G') are
// refined by GSL's Brent solver until the bracket is narrower than 1e-14 in
// phase. Contract: landing_phase is the first root of the computed gap to
// 1e-13 in phase; the computed gap's own rounding (about 1e-15 (1 + delta^2 /
// Gamma)) moves it by that over the relative impact speed |G'| (in A omega),
// so a grazing landing is known less well (and is reported as a landing).
//
// Apogee: the ball's highest point in flight, the vertex delta_a = Gamma u_s of
// its parabola when that lies in the flight, else the take-off point (u_s <= 0:
// a ball left behind by a plate already moving down) or the landing point
// (a vertex after the landing). At the vertex the height is
//   y_a = y_s + Gamma u_s^2 / 2    (v_s^2 / 2g above the take-off point),
// above the plate at the apogee y_a - sin theta_a, and the fall from apogee to
// landing y_a - y_L = delta_g^2 / (2 Gamma) (free fall from rest for the time
// delta_g from apogee to landing: d = g t_g^2 / 2).
//
// t_d and t_g (the paper's decay and growth times): for a flight that starts
// after the landing at phi_L' and itself lands at phi_L,
//   t_d = phi_a - phi_L'   (landing to apogee),   t_g = phi_L - phi_a   (apogee to landing),
// in units of T; t_d + t_g is the time between the two landings. These are the
// definitions model/observe/layer_flight.hpp applies to the simulated layer's
// bottom (where a landing is read at a contact gap, here it is exact).
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace granular::theory {

// The tolerance of the paper's heuristic numbers (Gamma_c, f*_ss, Gamma_c2,
// f*_ss2 and the 3.4 A they rest on), relative, fixed before the first run.
// The paper gives them as estimates ("~", "about 3.4A", "in accord with
// experiment (Fig. 3)") with no error bar: its one measured input, 3.4A, is
// given to two figures (+-1.5 %), and the onsets it compares with are read off
// an experimental diagram whose onsets are hysteretic. A value within 5 % of
// the paper's is read as the same heuristic number; outside it, as a different
// one. The one-ball claims (experiments/one_ball.cpp) and the simulated f/4
// marginal trajectory (experiments/gamma_c2.cpp) are judged with it.
inline constexpr double kHeuristicTolerance = 0.05;

// phi_0 = asin(1/Gamma) / (2 pi), in [0, 1/4), for Gamma > 1; nullopt for Gamma <= 1
// (the plate never pulls away from under the ball). Throws std::invalid_argument
// for a Gamma that is not finite.
[[nodiscard]] std::optional<double> takeoff_phase(double gamma);

// Whether a ball on the plate at this phase is left behind by it: the plate's
// acceleration is below -g, sin(2 pi phase) > 1/Gamma, and the phase lies in the
// upward-closed leave window [phi_0, 1/2 - phi_0) mod 1 (at phi_0 exactly the
// ball leaves: the plate's acceleration is falling through -g there).
[[nodiscard]] bool plate_leaves_ball(double gamma, double phase);

// The first phase >= `phase` at which a ball resting on the plate there leaves:
// `phase` itself inside the leave window, else the next phi_0 + k (k integer).
// nullopt for Gamma <= 1.
[[nodiscard]] std::optional<double> next_takeoff_phase(double gamma, double phase);

// One flight, from a take-off on the plate to the landing.
struct BallFlight {
  double gamma = 0.0;
  double takeoff_phase = 0.0;     // phi_s, cycles (absolute: t / T, t = 0 at mid-stroke moving up)
  double takeoff_height = 0.0;    // y_s = sin theta_s, A
  double takeoff_velocity = 0.0;  // u_s = cos theta_s, A omega
  double landing_phase = 0.0;     // phi_L, cycles
  double flight_time = 0.0;       // phi_L - phi_s, T
  double apogee_phase = 0.0;      // phi_a, cycles
  double apogee_height = 0.0;     // y_a, A above the plate's mid-stroke
  double apogee_above_plate = 0.0;  // y_a - sin theta_a, A
  double landing_height = 0.0;    // the plate at landing, sin theta_L, A
  double fall = 0.0;              // y_a - y_L, A: the distance from apogee to landing
  double impact_velocity = 0.0;   // G'(delta_L): ball minus plate at landing, A omega (<= 0)
  bool sticks = false;            // lands outside the leave window: rides the plate to phi_0 + k
};

// The flight of a ball that leaves the plate at takeoff_phase (which must lie in the
// leave window: plate_leaves_ball, or within 1e-12 of phi_0 + k, for the rounding
// of a computed take-off phase). Throws std::invalid_argument otherwise, or for
// Gamma <= 1; std::runtime_error if no landing is found within the flight bound
// (not expected).
[[nodiscard]] BallFlight ball_flight(double gamma, double takeoff_phase);

// The parts of ball_flight, for the flight that leaves at takeoff_phase.
[[nodiscard]] double landing_phase(double gamma, double takeoff_phase);
[[nodiscard]] double flight_time(double gamma, double takeoff_phase);

// A flight of the periodic (or last searched) sequence, with its t_d and t_g.
struct ResponseFlight {
  BallFlight flight;
  double t_d = 0.0;  // phi_a - previous landing, T
  double t_g = 0.0;  // phi_L - phi_a, T
};

// The sequence of flights of a ball that rests on the plate at start_phase,
// followed until it repeats.
struct ResponseOptions {
  double start_phase = 0.0;            // cycles; 0: the plate at mid-stroke moving up, as the simulations start
  std::size_t max_flights = 20000;     // the cap: no repeat within it is "none"
  std::size_t max_period_flights = 64; // the longest period looked for, in flights
  double converged_tolerance = 1e-12;  // cycles: how closely a period must repeat to be accepted
  double same_state_tolerance = 1e-9;  // cycles: take-offs this close are one state (the least period)
  std::size_t chaotic_flights_kept = 64;  // without a repeat, the last flights kept
};

struct OneBallResponse {
  double gamma = 0.0;
  bool leaves_plate = false;  // Gamma > 1
  // Drive cycles after which the sequence of flights repeats: 1, 2, 4, ...;
  // 0 if it does not repeat within max_flights (chaotic, or a cycle longer than
  // the cap). 1 without flights (Gamma <= 1: the ball rides the plate).
  int period_cycles = 0;
  // Flights of one period, starting with the one that leaves at phi_0 (if any,
  // else the first of the period), phases shifted by whole cycles so that the
  // first take-off lies in [0, 1). Without a repeat, the last
  // chaotic_flights_kept flights searched, unshifted.
  std::vector<ResponseFlight> flights;
  std::size_t flights_searched = 0;  // flights computed in all, transient included
  std::size_t transient_flights = 0; // flights before the periodic sequence began
};

// Repeat rule: the take-offs s_0, s_1, ... (each one the landing itself, or the
// next phi_0 + k after it) repeat with m flights and n cycles when the last m + 1
// take-offs all lie n cycles (an integer >= 1) after the take-off m flights
// earlier, within converged_tolerance: one whole period and the next take-off seen
// twice. The least such m (<= max_period_flights) is taken, then reduced to its
// least divisor d whose shifts repeat that period's take-offs within
// same_state_tolerance (n d / m cycles on): an orbit still converging onto a
// period-1 orbit whose multiplier is near -1 repeats every two flights more
// closely than every one. Because a sticking landing maps every ball to the same
// take-off phi_0, an orbit that sticks once per period repeats exactly; one that
// never sticks converges geometrically, or not at all (chaos).
// Throws std::invalid_argument for a non-finite Gamma or start, max_flights or
// max_period_flights < 1, or tolerances not 0 < converged <= same_state < 0.5.
[[nodiscard]] OneBallResponse one_ball_response(double gamma, const ResponseOptions& options = {});

// ---- Marginal trajectories: roots in Gamma of a quantity of the model's flights ----

// The root Gamma* of residual(Gamma) = 0: the first sign change on a scan of
// [lo, hi] in steps of `scan_step`, refined by GSL's Brent solver until the bracket
// is narrower than 1e-13 in Gamma (a root where residual only touches zero is not
// found). nullopt if the scan sees no sign change. evaluations counts the calls.
struct GammaRoot {
  double gamma = 0.0;
  double residual = 0.0;  // residual(gamma)
  std::size_t evaluations = 0;
};
[[nodiscard]] std::optional<GammaRoot> find_gamma_root(const std::function<double(double)>& residual, double lo,
                                                       double hi, double scan_step);

// The flight that leaves at phi_0: the only flight of every orbit that sticks
// once per period (period 1 for 1 < Gamma < sqrt(1 + pi^2); period 2, one flight
// in two cycles, for 4.60 < Gamma < sqrt(1 + 4 pi^2)), so the marginal
// quantities below are read from it. Throws std::invalid_argument for Gamma <= 1.
[[nodiscard]] BallFlight flight_from_rest(double gamma);

// Residuals of flight_from_rest whose roots are the marginal trajectories (below).
// Phases in cycles; "nearest k" makes each continuous in Gamma wherever the
// phase it reads stays half a cycle away from the discontinuity.
//   landing_at_plate_minimum(G)        phi_L - (k + 3/4), k nearest: the collision at the plate's lowest point;
//   td_minus_tg(G, n)                  t_d - t_g = 2 phi_a - 2 phi_L + n, the previous landing n cycles
//                                      before this one (an orbit of one flight every n cycles);
//   landing_minus_next_takeoff(G, n)   phi_L - (phi_0 + n): the flight lasts exactly n cycles;
//   apogee_at_plate_minimum(G)         phi_a - (k + 3/4), k nearest: the apogee at the plate's lowest point.
// Throws std::invalid_argument for Gamma <= 1 or n < 1.
[[nodiscard]] double landing_at_plate_minimum(double gamma);
[[nodiscard]] double td_minus_tg(double gamma, int cycles_between_landings);
[[nodiscard]] double landing_minus_next_takeoff(double gamma, int cycles);
[[nodiscard]] double apogee_at_plate_minimum(double gamma);

// ---- The paper's marginal trajectories in this model ----
//
// f/2 onset, Gamma_c. The paper conjectures that patterns need t_d <= t_g, and
// argues that the marginal trajectory lands at the plate's lowest point with its
// apogee at the plate's highest, half a period later, i.e. a free fall of 2A in
// T/2: Gamma_c = (2 pi)^2 / 16 = pi^2 / 4. The one ball cannot fly that
// trajectory: leaving at phi_0 with the plate's velocity, its apogee phase is
//   phi_a = (asin(1/Gamma) + sqrt(Gamma^2 - 1)) / (2 pi),
// 1/4 at Gamma = 1 and increasing (d phi_a / d Gamma = sqrt(Gamma^2 - 1) / (2 pi Gamma)),
// so for every Gamma > 1 the apogee comes after the plate's top. (Equivalently,
// by the parabola's symmetry, an apogee at the top would need a landing at the
// take-off height at phase 1/2 - phi_0: Gamma = 1.) So the two halves of the
// paper's picture fall apart, and the model's Gamma_c is taken by the criterion
// that defines the picture, t_d = t_g:
//   marginal_gamma_c: the least Gamma with t_d <= t_g on the period-1 orbit.
// Below it t_d > t_g (the apogee comes late); at it the flight from phi_0 lasts
// exactly one cycle, so it lands at the height it left and, by symmetry, its
// apogee is halfway: t_d = t_g = T/2 (and the fall is g (T/2)^2 / 2, the paper's
// free fall, over a distance pi^2 / (2 Gamma) A, not 2A); above it, up to the
// period doubling near 3.72, the orbit never sticks, each flight lasts one cycle
// and t_d = t_g = T/2 exactly. The root solves landing_minus_next_takeoff(G, 1) = 0
// (a simple root; t_d - t_g itself vanishes there to third order, so as a residual
// it fixes Gamma only to about 1e-5), and t_d - t_g is checked to vanish at it.
// (In closed form, not used: Gamma^2 = 1 + pi^2.)
//   marginal_landing_at_plate_minimum: the paper's first condition alone, the
// collision at the plate's lowest point; there t_d > t_g still.
//
// f/4 onset, Gamma_c2. The paper's marginal trajectory has its apogee when the
// plate is at its lowest point ("an earlier apogee will not allow the collisions
// to occur on only every other plate oscillation"), and from the bottom's height
// there, about 3.4A, sets 3.4A = g T^2 / 2: Gamma_c2 = (2 pi)^2 / 6.8.
//   marginal_gamma_c2: the Gamma at which the apogee of flight_from_rest falls at
// the plate's lowest point (apogee_at_plate_minimum = 0), on a period-2 orbit.
// In this model the paper's reason holds exactly: by symmetry the apogee is at
// phase 3/4 exactly when the ball lands back at its take-off height at phase
// 3/2 - phi_0, the end of the leave window, i.e. where it starts to stick and
// land every other cycle; an earlier apogee lands inside the window and leaves again.
// That landing is a graze (by symmetry the ball returns with the plate's velocity,
// and the gap's curvature vanishes at the window's end: a triple root), so at the
// root its phase is known to about 1e-6 only, and the orbit found there may add a
// flight of ~1e-12 cycles before it sticks; the apogee, which fixes Gamma_c2, is a
// simple root.
//
// Each marginal trajectory comes with its flight and the orbit one_ball_response
// finds at the root (the period is checked by the caller).
struct MarginalTrajectory {
  GammaRoot root;          // Gamma and the residual that defined it
  BallFlight flight;       // flight_from_rest at the root
  double t_d = 0.0;        // T, with the previous landing phi_L - orbit_cycles
  double t_g = 0.0;        // T
  int orbit_cycles = 0;    // one_ball_response(root).period_cycles
  std::size_t orbit_flights = 0;
};
// The root of residual on [lo, hi] (find_gamma_root), with the orbit's period and
// t_d, t_g computed as above for a previous landing orbit_cycles before (0 cycles:
// t_d and t_g NaN). nullopt without a root.
[[nodiscard]] std::optional<MarginalTrajectory> marginal_trajectory(const std::function<double(double)>& residual,
                                                                    double lo, double hi, double scan_step);
// Brackets, scanned in steps of 0.01: [1.01, 3.7] (the period-1 window) for the f/2
// trajectories, [1.01, 7.5] for Gamma_c2 (the apogee phase passes 3/4 once there,
// and reaches the next 1/4 only near 7.8). Throw std::runtime_error if no root.
[[nodiscard]] MarginalTrajectory marginal_gamma_c();
[[nodiscard]] MarginalTrajectory marginal_landing_at_plate_minimum();
[[nodiscard]] MarginalTrajectory marginal_gamma_c2();

// The f* = f sqrt(H/g) at which a distance `fall` (in A, at this Gamma) equals
// the layer depth H: fall A = H with A = Gamma g / (2 pi f)^2, so
//   f* = sqrt(Gamma fall) / (2 pi).
// For the paper's fall g T^2 / 8 (fall = pi^2 / (2 Gamma)) it is 1/sqrt(8); for
// g T^2 / 2, 1/sqrt(2). Throws std::invalid_argument unless Gamma > 0, fall >= 0.
[[nodiscard]] double fstar_where_fall_equals_depth(double gamma, double fall);

}  // namespace granular::theory
