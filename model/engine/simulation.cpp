#include "model/engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/engine/contact.hpp"
#include "model/engine/pair_prediction.hpp"
#include "model/engine/plate_prediction.hpp"
#include "model/engine/wall_prediction.hpp"

namespace granular {

namespace {

ContactBody body_of(const Particle& p) {
  return {p.velocity, p.spin, p.radius, p.inv_mass, p.inv_inertia};
}

void store(Particle& p, const ContactBody& b) {
  p.velocity = b.velocity;
  p.spin = b.spin;
}

}  // namespace

Simulation::Simulation(const Scene& scene, Particles particles, double start)
    : scene_(scene),
      drive_(scene.drive()),
      plate_(drive_),
      particles_(std::move(particles)),
      now_(start),
      next_reorder_(start + reorder_interval),
      gravity_(scene.gravity_acceleration()) {
  scene_.validate();
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_[i].id < 0) particles_[i].id = static_cast<std::int32_t>(i);
  build_grid();
  for (std::size_t i = 0; i < particles_.size(); ++i) particles_[i].cell = grid_.cell_of(particles_[i].position);
  for (std::size_t i = 0; i < particles_.size(); ++i) grid_.insert(static_cast<std::int32_t>(i), particles_[i].cell);
  events_.assign(particles_.size(), Event{});
  tree_.resize(particles_.size());
  if (now_ >= clock_span) shift_clock();  // a start late on the scene's clock
  for (std::size_t i = 0; i < particles_.size(); ++i) predict(i);
}

Simulation::Simulation(const Scene& scene, Particles particles, std::vector<Event> events, double now,
                       EventCounts counts, Diagnostics diagnostics, double next_reorder, double clock_origin)
    : scene_(scene),
      drive_(scene.drive()),
      clock_origin_(clock_origin),
      plate_(drive_.at_origin(clock_origin)),
      particles_(std::move(particles)),
      events_(std::move(events)),
      now_(now),
      next_reorder_(next_reorder),
      gravity_(scene.gravity_acceleration()),
      counts_(counts),
      diagnostics_(diagnostics) {
  scene_.validate();
  if (events_.size() != particles_.size()) throw std::runtime_error("restore: one pending event per sphere expected");
  if (!(std::isfinite(clock_origin_) && std::fmod(clock_origin_, clock_step) == 0.0 && clock_origin_ >= 0.0))
    throw std::runtime_error("restore: the clock's origin is not a multiple of " + std::to_string(clock_step) +
                             " >= 0");
  build_grid();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_[i].cell < 0 || static_cast<std::size_t>(particles_[i].cell) >= grid_.cells())
      throw std::runtime_error("restore: a sphere's cell is outside the scene's grid");
    if (!particles_[i].position.allFinite() || !particles_[i].velocity.allFinite())
      throw std::runtime_error("restore: sphere " + std::to_string(i) + " has a non-finite state");
    // A stored cell is where the sphere was at its stamp (it is brought there
    // whenever it changes cell). Anything else is a checkpoint of another grid layout.
    if (!grid_.holds(particles_[i].cell, particles_[i].position, restore_cell_slack))
      throw std::runtime_error("restore: sphere " + std::to_string(i) + " is not in its stored cell " +
                               std::to_string(particles_[i].cell) + " (a checkpoint of another grid layout?)");
    grid_.insert(static_cast<std::int32_t>(i), particles_[i].cell);
  }
  tree_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) tree_.set(i, events_[i].time);
}

void Simulation::build_grid() {
  largest_radius_ = 0.5 * scene_.largest_diameter();
  for (const Particle& p : particles_)
    if (!(p.radius <= largest_radius_ * (1.0 + 1e-12) && p.radius > 0.0))
      throw std::invalid_argument("simulation: a sphere's diameter exceeds 1 + layer.diameter_spread");
  const double cell_side = std::max(2.0 * largest_radius_, scene_.min_cell_side);
  grid_ = scene_.container == Container::periodic_gas
              ? CellGrid::periodic_cube(scene_.box, cell_side, particles_.size())
              : CellGrid(scene_.box, cell_side, scene_.grid_floor(), scene_.grid_ceiling(), particles_.size());
}

Vec3 Simulation::separation(const Vec3& a, const Vec3& b) const {
  Vec3 d = a - b;
  if (grid_.periodic()) {
    // The nearest image. Every sphere is in its cell at the present time (a
    // crossing moves it by L when it leaves the cube), so |d| < L and one shift
    // of L at most does it: d - L round(d / L) without the divisions and the
    // library's round, which were 81 of the 210 instructions a candidate of a
    // search cost in the gas (bench/PERFORMANCE.md). The same result but at
    // |d| = L/2, which no two neighbours reach.
    const double L = scene_.box, half = 0.5 * L;
    for (int k = 0; k < 3; ++k) d[k] -= d[k] >= half ? L : (d[k] <= -half ? -L : 0.0);
  }
  return d;
}

std::size_t Simulation::gather(std::size_t i, std::vector<std::int32_t>& candidates) {
  const std::size_t count = grid_.gather_neighbours(particles_[i].cell, candidates);
  for (std::size_t k = 0; k < count; ++k) __builtin_prefetch(&particles_[candidates[k]]);
  return count;
}

void Simulation::prefetch_upcoming_links() const {
  if (upcoming_ >= particles_.size()) return;
  const Event& e = events_[upcoming_];
  if (e.kind == EventKind::pair) __builtin_prefetch(&particles_[e.partner]);
  grid_.prefetch_heads(particles_[upcoming_].cell);
}

void Simulation::predict(std::size_t i) {
  const std::size_t count = gather(i, candidates_);
  prefetch_upcoming_links();
  search(i, candidates_, count);
}

void Simulation::search(std::size_t i, const std::vector<std::int32_t>& gathered, std::size_t count) {
  Particle& p = particles_[i];
  p.advance_to(now_, gravity_);
  ++searches_;
  const double r = p.radius;
  const Vec3& x = p.position;
  const Vec3& v = p.velocity;

  const CellGrid::Crossing crossing = grid_.next_crossing(p.cell, x, v, gravity_);
  Event best{now_ + crossing.time, EventKind::cell_cross, crossing.direction, 0};
  const auto consider = [&](double tau, EventKind kind, std::int32_t partner) {
    if (now_ + tau < best.time) best = {now_ + tau, kind, partner, 0};
  };

  if (grid_.on_wall_x(p.cell)) {
    consider(predict_side_wall(x.x() - r, -v.x()), EventKind::side_wall, wall_x_low);
    consider(predict_side_wall(scene_.box - x.x() - r, v.x()), EventKind::side_wall, wall_x_high);
  }
  if (grid_.on_wall_y(p.cell)) {
    consider(predict_side_wall(x.y() - r, -v.y()), EventKind::side_wall, wall_y_low);
    consider(predict_side_wall(scene_.box - x.y() - r, v.y()), EventKind::side_wall, wall_y_high);
  }
  const std::int32_t layer = grid_.coords(p.cell)[2];
  if (scene_.lid_height && grid_.layer_top(layer) + largest_radius_ >= *scene_.lid_height)
    consider(predict_lid(*scene_.lid_height, x.z(), v.z(), r, gravity_), EventKind::lid, 0);

  // Pairs: the neighbours were gathered and their states prefetched (gather),
  // so that their cache misses overlap. Then two passes. The first computes,
  // for every candidate, b = dr.dv and c = |dr|^2 - sigma^2 and keeps, without a branch,
  // those approaching (b < 0) within reach of the best event so far: the contact
  // time is at least the root c / (-2b) of the quadratic's linear part. About
  // half the candidates recede, at random, and a branch on it was the engine's
  // most mispredicted. The sphere itself is among the candidates and drops out
  // there (dr = dv = 0, so b = 0). The second pass solves the quadratic for the
  // few kept, in the same order and with the same running bound as one pass
  // would: the bits are those of the single pass.
  const std::int32_t* candidates = gathered.data();
  if (approaching_.size() < count) approaching_.resize(count);
  Approach* kept = approaching_.data();
  const double reach = best.time - now_;
  std::size_t n = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::int32_t j = candidates[k];
    const Particle& q = particles_[j];
    const double dt = now_ - q.time;
    const Vec3 dr = separation(x, flight_position(q.position, q.velocity, dt, gravity_));
    const Vec3 dv = v - flight_velocity(q.velocity, dt, gravity_);
    const double b = dr.dot(dv);
    const double sigma = r + q.radius;
    const double c = dr.squaredNorm() - sigma * sigma;
    kept[n] = {j, b, c, dv};
    n += static_cast<std::size_t>((b < 0.0) & (c <= -2.0 * b * reach));
  }
  for (std::size_t k = 0; k < n; ++k) {
    const auto& [j, b, c, dv] = kept[k];
    if (c > -2.0 * b * (best.time - now_)) continue;
    const double t = now_ + predict_pair(b, c, dv);
    if (t < best.time || (t == best.time && best.kind == EventKind::pair && j < best.partner)) {
      // A pair after its partner's own pending event is left to the partner:
      // that event, whatever it is, ends in a search of j, which finds the pair
      // again if it still stands. Kept here, it would mostly go stale.
      if (t > tree_.time(j)) continue;
      best = {t, EventKind::pair, j, particles_[j].contacts};
    }
  }

  // The plate last: its search stops at the best event found so far.
  if (!grid_.periodic() && grid_.layer_bottom(layer) - r <= drive_.amplitude + plate_contact_tolerance) {
    const double horizon = best.time - now_;
    const PlatePrediction plate =
        predict_plate(now_, x.z(), v.z(), r, plate_, horizon, plate_reach_.highest(now_, horizon));
    if (plate.contact) consider(plate.time, EventKind::plate, 0);
    else if (std::isfinite(plate.time)) consider(plate.time, EventKind::recheck, 0);
  }

  events_[i] = best;
  tree_.set(i, best.time);
}

void Simulation::record(const ContactOutcome& outcome, bool elastic, double overlap) {
  if (!outcome.impulse.allFinite()) {  // coincident centres, or a state already broken
    std::ostringstream msg;
    msg.precision(17);
    msg << "event loop: a contact at t = " << time() << " gave a non-finite impulse (overlap " << overlap << ")";
    throw std::runtime_error(msg.str());
  }
  if (outcome.floored) {
    ++diagnostics_.floor_kicks;
    diagnostics_.floor_energy += outcome.floor_energy;
  }
  diagnostics_.collision_loss += outcome.energy_loss;
  if (elastic) ++diagnostics_.tc_elastic;
  diagnostics_.deepest_overlap = std::max(diagnostics_.deepest_overlap, overlap);
  diagnostics_.deepest_in_window = std::max(diagnostics_.deepest_in_window, overlap);
}

void Simulation::apply_pair(std::size_t i, std::size_t j) {
  Particle& a = particles_[i];
  Particle& b = particles_[j];
  a.advance_to(now_, gravity_);
  b.advance_to(now_, gravity_);
  const Vec3 dr = separation(a.position, b.position);
  const double distance = dr.norm();
  const Vec3 n = dr / distance;
  ContactBody ba = body_of(a), bb = body_of(b);
  const bool elastic = elastic_by_tc(a) || elastic_by_tc(b);
  const ContactOutcome out = resolve_contact(ba, bb, n, scene_.contact, elastic);
  store(a, ba);
  store(b, bb);
  record(out, elastic, a.radius + b.radius - distance);
  diagnostics_.pair_virial += dr.dot(out.impulse);
  ++a.contacts;
  ++b.contacts;
  a.last_contact = b.last_contact = now_;
  ++counts_.pair;
  // Both spheres gather their neighbours before either searches, so that j's
  // prefetched candidates arrive while i's are worked through (5 to 8% less wall).
  const std::size_t count_i = gather(i, candidates_);
  const std::size_t count_j = gather(j, partner_candidates_);
  prefetch_upcoming_links();
  search(i, candidates_, count_i);
  search(j, partner_candidates_, count_j);
}

void Simulation::apply_boundary(std::size_t i, const Vec3& normal, const Vec3& boundary_velocity,
                                double overlap) {
  Particle& a = particles_[i];
  ContactBody ba = body_of(a);
  ContactBody wall;
  wall.velocity = boundary_velocity;
  const bool elastic = elastic_by_tc(a);
  const ContactOutcome out = resolve_contact(ba, wall, normal, scene_.contact, elastic);
  store(a, ba);
  record(out, elastic, overlap);
  ++a.contacts;
  a.last_contact = now_;
  predict(i);
}

void Simulation::apply_cell_cross(std::size_t i, CellGrid::Direction direction) {
  Particle& p = particles_[i];
  if (grid_.wraps(p.cell, direction)) {
    p.advance_to(now_, gravity_);
    const int axis = direction / 2;
    p.position[axis] += direction % 2 == 0 ? scene_.box : -scene_.box;
  }
  grid_.remove(static_cast<std::int32_t>(i), p.cell);
  p.cell = grid_.neighbour(p.cell, direction);
  grid_.insert(static_cast<std::int32_t>(i), p.cell);
  ++counts_.cell_cross;
  predict(i);
}

void Simulation::reorder_by_cell() {
  const std::size_t n = particles_.size();
  std::vector<std::int32_t> order(n);  // new index -> old index
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::int32_t>(i);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return particles_[a].cell != particles_[b].cell ? particles_[a].cell < particles_[b].cell : a < b;
  });
  std::vector<std::int32_t> renamed(n);  // old index -> new index
  for (std::size_t k = 0; k < n; ++k) renamed[order[k]] = static_cast<std::int32_t>(k);
  Particles particles(n);
  std::vector<Event> events(n);
  for (std::size_t k = 0; k < n; ++k) {
    particles[k] = particles_[order[k]];
    events[k] = events_[order[k]];
    if (events[k].kind == EventKind::pair) events[k].partner = renamed[events[k].partner];
  }
  particles_ = std::move(particles);
  events_ = std::move(events);
  grid_.clear();
  for (std::size_t k = n; k-- > 0;) grid_.insert(static_cast<std::int32_t>(k), particles_[k].cell);
  for (std::size_t k = 0; k < n; ++k) tree_.set(k, events_[k].time);
}

void Simulation::shift_clock() {
  // A multiple of clock_step that leaves the clock in [clock_step, clock_span):
  // every stored time is a multiple of its own ulp, and so of ulp(clock_span)
  // or finer, and stays below 2^53 of those, so each subtraction is exact.
  const double shift = (std::floor(now_ / clock_step) - 1.0) * clock_step;
  now_ -= shift;
  next_reorder_ -= shift;
  for (Particle& p : particles_) {
    p.time -= shift;
    p.last_contact -= shift;
  }
  for (std::size_t i = 0; i < events_.size(); ++i) {
    events_[i].time -= shift;
    tree_.set(i, events_[i].time);
  }
  clock_origin_ += shift;
  plate_ = drive_.at_origin(clock_origin_);
  plate_reach_ = PlateReach(plate_);
}

void Simulation::step() {
  if (now_ >= clock_span) shift_clock();
  if (tree_.earliest_time() > next_reorder_) {
    reorder_by_cell();
    next_reorder_ += reorder_interval;
  }
  const std::size_t i = tree_.earliest();
  // The runner-up is the next event unless this one's outcome comes first. Its
  // data arrive while this event is applied (0.93 of the wall at 10^6 spheres,
  // bench/PERFORMANCE.md); the bits are the same.
  upcoming_ = tree_.runner_up();
  if (upcoming_ < particles_.size()) {
    __builtin_prefetch(&events_[upcoming_]);
    __builtin_prefetch(&particles_[upcoming_]);
  }
  const Event event = events_[i];
  if (!(event.time >= now_)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "event loop: sphere " << i << " has a " << to_string(event.kind) << " event at t = "
        << clock_origin_ + event.time << " before the clock t = " << time();
    throw std::logic_error(msg.str());
  }
  now_ = event.time;
  Particle& p = particles_[i];
  switch (event.kind) {
    case EventKind::pair: {
      const auto j = static_cast<std::size_t>(event.partner);
      if (particles_[j].contacts != event.partner_contacts) {
        ++counts_.stale;
        predict(i);
      } else {
        apply_pair(i, j);
      }
      break;
    }
    case EventKind::side_wall: {
      p.advance_to(now_, gravity_);
      const int axis = event.partner / 2;
      const bool low = event.partner % 2 == 0;
      Vec3 n = Vec3::Zero();
      n[axis] = low ? 1.0 : -1.0;
      const double gap = low ? p.position[axis] - p.radius : scene_.box - p.position[axis] - p.radius;
      ++counts_.side_wall;
      apply_boundary(i, n, Vec3::Zero(), -gap);
      break;
    }
    case EventKind::lid: {
      p.advance_to(now_, gravity_);
      ++counts_.lid;
      apply_boundary(i, Vec3(0, 0, -1), Vec3::Zero(), p.position.z() + p.radius - *scene_.lid_height);
      break;
    }
    case EventKind::plate: {
      p.advance_to(now_, gravity_);
      ++counts_.plate;
      const double gap = p.position.z() - p.radius - plate_.height(now_);
      apply_boundary(i, Vec3(0, 0, 1), Vec3(0, 0, plate_.velocity(now_)), -gap);
      break;
    }
    case EventKind::cell_cross:
      apply_cell_cross(i, static_cast<CellGrid::Direction>(event.partner));
      break;
    case EventKind::recheck:
      ++counts_.recheck;
      predict(i);
      break;
    default:
      throw std::logic_error("event loop: sphere " + std::to_string(i) + " has no valid pending event (" +
                             std::string(to_string(event.kind)) + ")");
  }
}

// t is absolute; the origin may move on inside step(), so t is taken to the
// local clock afresh at each comparison (exactly: see shift_clock).
void Simulation::run_until(double t) {
  while (tree_.earliest_time() <= t - clock_origin_) step();
  now_ = std::max(now_, t - clock_origin_);
}

bool Simulation::run_until(double t, const std::function<bool(const Simulation&)>& stop) {
  std::uint64_t since_poll = 0;
  while (tree_.earliest_time() <= t - clock_origin_) {
    step();
    if (++since_poll == poll_interval) {
      since_poll = 0;
      if (stop && stop(*this)) return false;
    }
  }
  now_ = std::max(now_, t - clock_origin_);
  return true;
}

std::vector<Vec3> Simulation::positions_at(double t) const {
  std::vector<Vec3> out;
  out.reserve(particles_.size());
  for (const Particle& p : particles_) out.push_back(p.position_at(t - clock_origin_, gravity_));
  return out;
}

std::vector<Vec3> Simulation::velocities_at(double t) const {
  std::vector<Vec3> out;
  out.reserve(particles_.size());
  for (const Particle& p : particles_) out.push_back(p.velocity_at(t - clock_origin_, gravity_));
  return out;
}

std::vector<Vec3> Simulation::positions_now() const {
  std::vector<Vec3> out;
  out.reserve(particles_.size());
  for (const Particle& p : particles_) out.push_back(p.position_at(now_, gravity_));
  return out;
}

double Simulation::deepest_overlap_now() const {
  const std::vector<Vec3> r = positions_now();
  const double plate = plate_.height(now_);
  double deepest = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Particle& p = particles_[i];
    const double R = p.radius;
    if (!grid_.periodic())
      deepest = std::max({deepest, R - r[i].x(), r[i].x() + R - scene_.box, R - r[i].y(),
                          r[i].y() + R - scene_.box, plate + R - r[i].z()});
    if (scene_.lid_height) deepest = std::max(deepest, r[i].z() + R - *scene_.lid_height);
    grid_.for_each_neighbour(p.cell, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) <= i) return;
      deepest = std::max(deepest, R + particles_[j].radius - separation(r[i], r[j]).norm());
    });
  }
  return deepest;
}

}  // namespace granular
