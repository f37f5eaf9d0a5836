#pragma once
// The event loop: spheres in free flight, one pending event each, taken in time
// order from the tournament tree. Each event kind has a prediction (its own
// header) and an application (here). A pair event is stale when its partner has
// had a contact since the prediction (the counters differ); it is then simply
// predicted again. A search leaves a pair due after the partner's own pending
// event to the partner, whose search at that event finds it if it still
// stands, so fewer pair events go stale. Determinism: the next event is a
// function of the stored states alone (ties go to the lower index), so the
// same scene and seed give the same bits, and a run restored from a checkpoint
// (states + pending events) continues exactly as the uninterrupted one.
//
// The clock: every time the loop stores (the clock, the spheres' stamps, the
// pending events) is counted from clock_origin(), a multiple of clock_step
// that moves on by clock_step whenever the clock passes clock_span, so that a
// stored time never exceeds clock_span and its round-off (ulp ~ 2e-12) does not
// grow with the run: a million cycles in, with one absolute clock, ulp(t) ~ 1e-9
// and contacts overlapped by 5e-9 D. The shift subtracts a multiple of a power
// of two from each time, exactly; the plate is carried by its phase at the
// origin (PlateDrive::at_origin). Outside, times are absolute: time(),
// run_until and positions_at take and give the scene's t. No run shorter than
// clock_span (about 1500 cycles of the paper's slowest drive) ever shifts.
//
// Locality: every `reorder_interval` time units the spheres are renumbered in
// cell order, so that the candidates of a prediction lie close in memory. It
// changes indices, not states; Particle::id keeps each sphere's identity.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "model/engine/cell_grid.hpp"
#include "model/engine/event.hpp"
#include "model/engine/particles.hpp"
#include "model/engine/plate_reach.hpp"
#include "model/engine/scene.hpp"
#include "model/engine/scheduler.hpp"

namespace granular {

// Counts of processed events by kind. Physical contacts: pair, side_wall, lid,
// plate. Bookkeeping: cell_cross, recheck, stale (a pair event found out of date).
struct EventCounts {
  std::uint64_t pair = 0, side_wall = 0, lid = 0, plate = 0;
  std::uint64_t cell_cross = 0, recheck = 0, stale = 0;
  [[nodiscard]] std::uint64_t physical() const { return pair + side_wall + lid + plate; }
  [[nodiscard]] std::uint64_t bookkeeping() const { return cell_cross + recheck + stale; }
  [[nodiscard]] std::uint64_t all() const { return physical() + bookkeeping(); }
  // Contacts per sphere: a pair contact counts for both of its spheres.
  [[nodiscard]] double contacts_per_particle(std::int64_t particles) const {
    return (2.0 * static_cast<double>(pair) + static_cast<double>(side_wall + lid + plate)) /
           static_cast<double>(particles);
  }

  // Every counter with its name, in the order of every table that lists them.
  struct Field {
    const char* name;
    std::uint64_t EventCounts::*member;
  };
  static constexpr Field fields[] = {{"pair", &EventCounts::pair},           {"side_wall", &EventCounts::side_wall},
                                     {"lid", &EventCounts::lid},             {"plate", &EventCounts::plate},
                                     {"cell_cross", &EventCounts::cell_cross}, {"recheck", &EventCounts::recheck},
                                     {"stale", &EventCounts::stale}};

  [[nodiscard]] EventCounts operator-(const EventCounts& earlier) const {
    EventCounts d;
    for (const Field& f : fields) d.*f.member = this->*f.member - earlier.*f.member;
    return d;
  }
  [[nodiscard]] EventCounts operator+(const EventCounts& other) const {
    EventCounts s;
    for (const Field& f : fields) s.*f.member = this->*f.member + other.*f.member;
    return s;
  }
};

// What the regularisations did, and how deep any overlap was found at a contact.
struct Diagnostics {
  double deepest_overlap = 0.0;   // D, the largest overlap seen at any contact
  double deepest_in_window = 0.0; // D, the same since the window last closed (the runner's cycle); NaN: unknown
  double pair_virial = 0.0;       // sum over pair contacts of r_12 . J_1 (m D sqrt(gD)): pressure
  std::uint64_t floor_kicks = 0;  // contacts whose rebound the floor lifted
  // m g D: the energy the floor added, the sum over its kicks of 1/2 m12 (s^2 - s_natural^2)
  // (ContactOutcome::floor_energy). m is units.hpp's mass unit, the mass of a sphere of
  // diameter D: every sphere's, so the mean, under layer.mass_law = "equal". NaN: unknown
  // (a checkpoint written before it was counted).
  double floor_energy = 0.0;
  // m g D: the kinetic energy every contact dissipated, the sum of ContactOutcome::energy_loss
  // (net of the floor's additions). NaN: unknown (a checkpoint written before it was counted).
  double collision_loss = 0.0;
  std::uint64_t tc_elastic = 0;   // contacts made elastic by the TC rule
};

class Simulation {
 public:
  // Starts from spheres at time `start` (their stamps), predicting every event.
  Simulation(const Scene& scene, Particles particles, double start = 0.0);
  // Restores a run exactly: states, pending events, counters (checkpoint.hpp).
  // Stamps, event times, now and next_reorder on the clock that starts at clock_origin.
  Simulation(const Scene& scene, Particles particles, std::vector<Event> events, double now,
             EventCounts counts, Diagnostics diagnostics, double next_reorder, double clock_origin = 0.0);

  static constexpr double reorder_interval = 5.0;  // sqrt(D/g), about one drive cycle of the paper
  static constexpr double clock_span = 16384.0;  // sqrt(D/g), 2^14: the stored times stay below it
  static constexpr double clock_step = 8192.0;   // 2^13: the origin moves by multiples of it
  static constexpr double restore_cell_slack = 1e-9;  // D: a sphere on a cell face may sit a hair past it

  // Processes every event with time <= t, then sets the clock to t.
  void run_until(double t);
  // The same, asking `stop` after every poll_interval events (counted from the
  // call) whether to stop early. If it says so, returns false at once: the
  // state is at an event boundary, time() the last event's time, and a run
  // restored from it (checkpoint.hpp) continues exactly as this one would have.
  // Returns true when t was reached.
  static constexpr std::uint64_t poll_interval = std::uint64_t{1} << 14;
  bool run_until(double t, const std::function<bool(const Simulation&)>& stop);
  // Processes the single next event (tests step through the loop with it).
  void step();

  [[nodiscard]] double time() const { return clock_origin_ + now_; }  // absolute
  // The clock the stored times are counted on (see "The clock" above): time() = clock_origin() + local_time().
  [[nodiscard]] double local_time() const { return now_; }
  [[nodiscard]] double clock_origin() const { return clock_origin_; }
  [[nodiscard]] const Event& next_event() const { return events_[tree_.earliest()]; }  // its time: local
  [[nodiscard]] double next_event_time() const { return clock_origin_ + tree_.earliest_time(); }  // absolute
  [[nodiscard]] std::size_t next_particle() const { return tree_.earliest(); }
  [[nodiscard]] const Particles& particles() const { return particles_; }
  [[nodiscard]] const std::vector<Event>& events() const { return events_; }
  // Neighbour searches (calls of search) since construction: a cost, not a state, so not checkpointed.
  [[nodiscard]] std::uint64_t searches() const { return searches_; }
  [[nodiscard]] const EventCounts& counts() const { return counts_; }
  [[nodiscard]] const Diagnostics& diagnostics() const { return diagnostics_; }
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] const PlateDrive& drive() const { return drive_; }  // on the absolute clock
  [[nodiscard]] const CellGrid& grid() const { return grid_; }
  [[nodiscard]] double next_reorder() const { return next_reorder_; }  // on the local clock

  // Every sphere brought to (absolute) time t >= the latest stamp without changing the stored states.
  [[nodiscard]] std::vector<Vec3> positions_at(double t) const;
  [[nodiscard]] std::vector<Vec3> velocities_at(double t) const;
  // The same at the clock's present, on the local clock: exact where time() is
  // rounded (a shifted clock stopped at an event, not at a time asked for).
  [[nodiscard]] std::vector<Vec3> positions_now() const;
  // The deepest overlap now, sphere-sphere or sphere-boundary, by a scan of neighbour cells.
  [[nodiscard]] double deepest_overlap_now() const;
  // The deepest overlap at a contact since the last call (or the start), and a new window.
  double close_overlap_window() { return std::exchange(diagnostics_.deepest_in_window, 0.0); }

 private:
  void build_grid();
  void reorder_by_cell();
  // Moves the origin on so that the clock is below clock_span again (see "The clock").
  void shift_clock();
  // Sphere i's next event: gather then search.
  void predict(std::size_t i);
  // Lists the spheres of the 27 cells around sphere i and prefetches their states.
  std::size_t gather(std::size_t i, std::vector<std::int32_t>& candidates);
  // Prefetches the second links of the likely next event's chain (its partner,
  // the heads of its cells), whose first (its event, its sphere) step() asked
  // for: a head start on the misses that begin every event beyond 10^5 spheres.
  void prefetch_upcoming_links() const;
  // Sets sphere i's pending event: the earliest of its own events, its pairs
  // with the `count` spheres gathered, and the plate.
  void search(std::size_t i, const std::vector<std::int32_t>& gathered, std::size_t count);
  void apply_pair(std::size_t i, std::size_t j);
  void apply_boundary(std::size_t i, const Vec3& normal, const Vec3& boundary_velocity, double overlap);
  void apply_cell_cross(std::size_t i, CellGrid::Direction direction);
  [[nodiscard]] bool elastic_by_tc(const Particle& p) const {
    return scene_.tc_duration > 0.0 && now_ - p.last_contact < scene_.tc_duration;
  }
  void record(const ContactOutcome& outcome, bool elastic, double overlap);

  Scene scene_;
  PlateDrive drive_;                 // the scene's plate, on the absolute clock
  double clock_origin_ = 0.0;
  PlateDrive plate_;                 // the same on the local clock: drive_.at_origin(clock_origin_)
  PlateReach plate_reach_{plate_};  // after plate_, from which it is built
  Particles particles_;
  std::vector<Event> events_;
  EventTree tree_;
  CellGrid grid_;
  double now_ = 0.0;
  double next_reorder_ = 0.0;
  double largest_radius_ = 0.5;
  double gravity_ = 1.0;  // g of the container: 1, or 0 in the periodic gas
  [[nodiscard]] Vec3 separation(const Vec3& a, const Vec3& b) const;  // a - b, nearest image if periodic
  EventCounts counts_;
  Diagnostics diagnostics_;
  std::uint64_t searches_ = 0;
  // Scratch of predict(): the neighbours gathered (of the two spheres of a pair
  // contact), and those found approaching.
  struct Approach {
    std::int32_t partner;
    double b, c;  // dr.dv and |dr|^2 - sigma^2
    Vec3 dv;
  };
  std::vector<std::int32_t> candidates_, partner_candidates_;
  std::size_t upcoming_ = 0;  // the tree's runner-up when this step began: most often the next event
  std::vector<Approach> approaching_;
};

}  // namespace granular
