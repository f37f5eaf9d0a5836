#include "model/run/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "model/engine/initial_condition.hpp"
#include "model/engine/units.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/hdf5_file.hpp"
#include "model/io/provenance.hpp"
#include "model/run/scene_file.hpp"

namespace granular {

namespace {

// 2: the digest attribute, the unit of every dataset, floor_energy (and, added
// later without a new version since readers treat it as optional, collision_loss).
constexpr std::int64_t format_version = 2;
const std::string digest_attribute = "digest";

// What must match for a resume: the whole scene but how long to run and how
// often to checkpoint, so that a finished run can be extended.
std::string resume_key(Scene scene) {
  scene.cycles = 1;
  scene.checkpoint_every = 0;
  scene.checkpoint_minutes = 0.0;
  return to_toml(scene);
}

void require(bool ok, const std::string& path, const std::string& what) {
  if (!ok) throw std::runtime_error("checkpoint '" + path + "': " + what);
}

// The keys of a canonical scene text (to_toml) in order, as "table.key", with their values.
std::vector<std::pair<std::string, std::string>> scene_lines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line, table;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') {
      table = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    out.emplace_back(table + "." + line.substr(0, eq), line.substr(eq + 3));
  }
  return out;
}

// The first key whose value differs between the checkpoint's scene and the
// one given: "drive.gamma = 3 in the checkpoint, 3.5 in the scene".
std::string first_difference(const std::string& stored, const std::string& given) {
  const auto a = scene_lines(stored), b = scene_lines(given);
  const auto value_in = [](const auto& lines, const std::string& key) -> std::optional<std::string> {
    for (const auto& [k, v] : lines)
      if (k == key) return v;
    return std::nullopt;
  };
  const auto describe = [](const std::string& key, const std::optional<std::string>& x,
                           const std::optional<std::string>& y) {
    return key + " = " + (x ? *x : "(absent)") + " in the checkpoint, " + (y ? *y : "(absent)") + " in the scene";
  };
  for (const auto& [key, value] : a)
    if (const auto other = value_in(b, key); other != value) return describe(key, value, other);
  for (const auto& [key, value] : b)
    if (!value_in(a, key)) return describe(key, std::nullopt, value);
  return "no key differs";
}

// The deepest overlap a restored state may hold (D): far above what a contact
// leaves (the hard-case tests ask for 1e-9), far below what a damaged position gives.
constexpr double restore_overlap_limit = 1e-6;
// All pairs are scanned besides the grid's neighbours up to this many spheres.
constexpr std::size_t all_pairs_up_to = 10000;

std::string number(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

// What every sphere of a restored state must satisfy before the simulation is
// built from it (docs/scenes.md, "The runner"): finite values, a radius in the
// scene's spread and the mass law's inverse mass and inertia, a place inside
// the container, a plausible speed, a stamp not after the checkpoint's time,
// pending events not before it and naming spheres that exist, ids a permutation.
void validate_spheres(const std::string& path, const Scene& scene, const Particles& ps,
                      const std::vector<Event>& events, double now) {
  const auto fail = [&](std::size_t i, const std::string& what) {
    require(false, path, "sphere " + std::to_string(i) + " (id " + std::to_string(ps[i].id) + ") " + what +
                             "; refusing to resume from a damaged state");
  };
  const bool box = scene.container == Container::vibrated_box;
  const double r_min = 0.5 * (1.0 - scene.diameter_spread), r_max = 0.5 * (1.0 + scene.diameter_spread);
  const double slack = restore_overlap_limit;
  const PlateDrive drive = scene.drive();
  // No contact sequence of the model comes near it: the plate's top speed is
  // A omega, and a rebound is at most that plus the speed of the approach, which
  // a fall through the whole grid bounds.
  const double speed_limit = 1e3 * (1.0 + drive.amplitude * drive.omega + scene.initial_speed +
                                    std::sqrt(2.0 * gravity * (scene.grid_ceiling() - scene.grid_floor())));
  std::vector<bool> seen(ps.size(), false);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Particle& p = ps[i];
    if (!(p.position.allFinite() && p.velocity.allFinite() && p.spin.allFinite() && std::isfinite(p.time) &&
          std::isfinite(p.radius) && std::isfinite(p.inv_mass) && std::isfinite(p.inv_inertia) &&
          std::isfinite(p.last_contact)))
      fail(i, "has a value that is not finite");
    if (p.id < 0 || static_cast<std::size_t>(p.id) >= ps.size() || seen[static_cast<std::size_t>(p.id)])
      fail(i, "has an id that is not one of 0.." + std::to_string(ps.size() - 1) + " or is another sphere's");
    seen[static_cast<std::size_t>(p.id)] = true;
    if (!(p.radius >= r_min * (1.0 - 1e-12) && p.radius <= r_max * (1.0 + 1e-12)))
      fail(i, "has radius " + number(p.radius) + " D outside the scene's [" + number(r_min) + ", " + number(r_max) +
                  "] (layer.diameter_spread)");
    Particle expected;
    set_mass(expected, 2.0 * p.radius, scene.mass_law);
    if (p.inv_mass != expected.inv_mass || p.inv_inertia != expected.inv_inertia)
      fail(i, "has inverse mass " + number(p.inv_mass) + " and inverse inertia " + number(p.inv_inertia) +
                  ", not the mass law's " + number(expected.inv_mass) + " and " + number(expected.inv_inertia) +
                  " for its diameter (layer.mass_law)");
    if (box) {
      const Vec3& r = p.position;
      for (int k = 0; k < 2; ++k)
        if (!(r[k] >= p.radius - slack && r[k] <= scene.box - p.radius + slack))
          fail(i, "is outside the side walls (" + std::string(k == 0 ? "x" : "y") + " = " + number(r[k]) + " D)");
      if (!(r.z() - p.radius >= -drive.amplitude - slack))
        fail(i, "is below the plate's lowest point (z = " + number(r.z()) + " D)");
      if (scene.lid_height && !(r.z() + p.radius <= *scene.lid_height + slack))
        fail(i, "is above the lid (z = " + number(r.z()) + " D)");
      if (!(p.velocity.norm() <= speed_limit && p.radius * p.spin.norm() <= speed_limit))
        fail(i, "moves or spins faster than " + number(speed_limit) + " sqrt(gD), which no contact of this scene gives");
    }
    if (!(p.time <= now)) fail(i, "has its time stamp " + number(p.time) + " after the checkpoint's " + number(now));
    if (!(p.last_contact <= now)) fail(i, "has its latest contact after the checkpoint's time");
    const Event& e = events[i];
    if (!(e.time >= now)) fail(i, "has its pending event at " + number(e.time) + ", before the checkpoint's time");
    if (e.kind == EventKind::pair) {
      const auto j = static_cast<std::size_t>(e.partner);
      if (j == i) fail(i, "has a pair event with itself");
      if (e.partner_contacts > ps[j].contacts) fail(i, "has a pair event newer than its partner's contacts");
    }
  }
}

// The cycle log: cycles 1, 2, ... in order, as many as the samples done
// finish, at their sample times, wall time and cumulative counts never
// decreasing and never above the state's. A bare state (no cycle and
// next_sample 1, as a benchmark's cache) has no log to check.
void validate_record(const std::string& path, const Scene& scene, const RunRecord& record, const EventCounts& counts,
                     double now) {
  const auto fail = [&](const std::string& what) {
    require(false, path, "its cycle log " + what + "; refusing to resume from a damaged state");
  };
  const std::int64_t per_cycle = scene.samples_per_cycle;
  if (record.next_sample < 1) fail("continues at sample " + std::to_string(record.next_sample) + " (allowed >= 1)");
  if (!(std::isfinite(record.wall_seconds) && record.wall_seconds >= 0.0)) fail("has a wall time that is not >= 0");
  if (!(std::isnan(record.cpu_seconds) || record.cpu_seconds >= 0.0)) fail("has a CPU time that is not >= 0");
  if (record.next_sample == 1 && record.cycles.empty()) return;
  const std::int64_t done = record.next_sample - 1;
  if (static_cast<std::int64_t>(record.cycles.size()) != done / per_cycle)
    fail("holds " + std::to_string(record.cycles.size()) + " cycles where sample " + std::to_string(done) +
         " has finished " + std::to_string(done / per_cycle));
  const double t_done = scene.sample_time(done), t_next = scene.sample_time(record.next_sample);
  if (!(now >= t_done && now <= t_next))
    fail("continues at sample " + std::to_string(record.next_sample) + " but the state's time " + number(now) +
         " is not between samples " + std::to_string(done) + " and " + std::to_string(record.next_sample));
  EventCounts before;
  double wall_before = 0.0, time_before = 0.0;
  for (std::size_t r = 0; r < record.cycles.size(); ++r) {
    const CycleRecord& row = record.cycles[r];
    const std::string name = "row " + std::to_string(r);
    if (row.cycle != static_cast<std::int64_t>(r) + 1)
      fail(name + " is cycle " + std::to_string(row.cycle) + ", not " + std::to_string(r + 1));
    const double t = scene.sample_time(row.cycle * per_cycle);
    if (!(std::abs(row.time - t) <= 1e-9 * (1.0 + t)) || !(row.time > time_before || r == 0))
      fail(name + " ends at t = " + number(row.time) + ", not at its cycle's end " + number(t));
    if (!(row.wall_seconds >= wall_before && row.wall_seconds <= record.wall_seconds))
      fail(name + " has a wall time out of order");
    for (const auto& field : EventCounts::fields)
      if (row.counts.*field.member < before.*field.member || row.counts.*field.member > counts.*field.member)
        fail(name + " has a cumulative " + field.name + " count out of order");
    if (!(std::isnan(row.deepest_overlap) || row.deepest_overlap >= 0.0))
      fail(name + " has a negative deepest overlap");
    before = row.counts;
    wall_before = row.wall_seconds;
    time_before = row.time;
  }
}

// After the simulation is built (which checks that every sphere lies in its
// stored cell): no overlap deeper than restore_overlap_limit, sphere-sphere or
// sphere-boundary, by the grid's neighbours and, for small runs, all pairs.
void validate_overlaps(const std::string& path, const Simulation& sim) {
  const auto fail = [&](double depth, const std::string& where) {
    require(false, path, "its spheres overlap " + where + " by " + number(depth) + " D (allowed at most " +
                             number(restore_overlap_limit) + " D); refusing to resume from a damaged state");
  };
  if (const double deepest = sim.deepest_overlap_now(); !(deepest <= restore_overlap_limit))
    fail(deepest, "(each other or a boundary)");
  const Particles& ps = sim.particles();
  if (ps.size() > all_pairs_up_to) return;
  const std::vector<Vec3> r = sim.positions_now();
  const bool periodic = sim.scene().container == Container::periodic_gas;
  const double L = sim.scene().box;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      Vec3 d = r[i] - r[j];
      if (periodic)
        for (int k = 0; k < 3; ++k) d[k] -= L * std::round(d[k] / L);
      const double depth = ps[i].radius + ps[j].radius - d.norm();
      if (!(depth <= restore_overlap_limit))
        fail(depth, "(spheres " + std::to_string(i) + " and " + std::to_string(j) + ", by the all-pairs scan)");
    }
}

std::vector<double> flatten(const Particles& ps, Vec3 Particle::*field) {
  std::vector<double> out;
  out.reserve(3 * ps.size());
  for (const Particle& p : ps)
    for (int k = 0; k < 3; ++k) out.push_back((p.*field)[k]);
  return out;
}

template <class T, class F>
std::vector<T> column(const std::vector<CycleRecord>& rows, F f) {
  std::vector<T> out;
  out.reserve(rows.size());
  for (const CycleRecord& r : rows) out.push_back(f(r));
  return out;
}

}  // namespace

void save_checkpoint(const std::string& path, const Simulation& sim, const RunRecord& record,
                     const std::function<void(H5File&)>& extra) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    H5File f = H5File::create(tmp.string());
    const Particles& ps = sim.particles();
    const std::size_t n = ps.size();
    f.set_attribute("/", "format_version", format_version);
    f.set_attribute("/", "scene", to_toml(sim.scene()));
    // The stored times are on the simulation's local clock (simulation.hpp, "The
    // clock"): "time" is its reading, "clock_origin" where it starts (0 until a
    // run passes Simulation::clock_span; absent from older checkpoints: 0).
    f.set_attribute("/", "time", sim.local_time());
    f.set_attribute("/", "clock_origin", sim.clock_origin());
    f.set_attribute("/", "next_reorder", sim.next_reorder());
    f.set_attribute("/", "commit", build_commit());  // provenance of the latest session
    f.set_attribute("/", "machine", machine_class());
    f.set_attribute("/", "wall_seconds", record.wall_seconds);
    f.set_attribute("/", "cpu_seconds", record.cpu_seconds);
    f.set_attribute("/", "next_sample", record.next_sample);

    f.write_dataset<double>("/particles/position", flatten(ps, &Particle::position), {n, 3}, {.unit = unit::length});
    f.write_dataset<double>("/particles/velocity", flatten(ps, &Particle::velocity), {n, 3}, {.unit = unit::velocity});
    f.write_dataset<double>("/particles/spin", flatten(ps, &Particle::spin), {n, 3}, {.unit = unit::spin});
    const auto scalar = [&](const char* name, const char* unit, auto get) {
      using T = decltype(get(ps[0]));
      std::vector<T> v;
      v.reserve(n);
      for (const Particle& p : ps) v.push_back(get(p));
      f.write_dataset<T>(std::string("/particles/") + name, v, {n}, {.unit = unit});
    };
    scalar("time", unit::time, [](const Particle& p) { return p.time; });
    scalar("radius", unit::length, [](const Particle& p) { return p.radius; });
    scalar("inv_mass", unit::inverse_mass, [](const Particle& p) { return p.inv_mass; });
    scalar("inv_inertia", unit::inverse_inertia, [](const Particle& p) { return p.inv_inertia; });
    scalar("last_contact", unit::time, [](const Particle& p) { return p.last_contact; });
    scalar("contacts", unit::one, [](const Particle& p) { return p.contacts; });
    scalar("cell", unit::one, [](const Particle& p) { return p.cell; });
    scalar("id", unit::one, [](const Particle& p) { return p.id; });

    const auto& evs = sim.events();
    std::vector<double> et;
    std::vector<std::uint8_t> ek;
    std::vector<std::int32_t> ep;
    std::vector<std::uint64_t> ec;
    for (const Event& e : evs) {
      et.push_back(e.time);
      ek.push_back(static_cast<std::uint8_t>(e.kind));
      ep.push_back(e.partner);
      ec.push_back(e.partner_contacts);
    }
    f.write_dataset<double>("/events/time", et, {n}, {.unit = unit::time});
    f.write_dataset<std::uint8_t>("/events/kind", ek, {n}, {.unit = unit::one});
    f.write_dataset<std::int32_t>("/events/partner", ep, {n}, {.unit = unit::one});
    f.write_dataset<std::uint64_t>("/events/partner_contacts", ec, {n}, {.unit = unit::one});

    for (const auto& field : EventCounts::fields)
      f.set_attribute("/", std::string("count_") + field.name, sim.counts().*field.member);
    f.set_attribute("/", "deepest_overlap", sim.diagnostics().deepest_overlap);
    f.set_attribute("/", "deepest_in_window", sim.diagnostics().deepest_in_window);
    f.set_attribute("/", "pair_virial", sim.diagnostics().pair_virial);
    f.set_attribute("/", "floor_kicks", sim.diagnostics().floor_kicks);
    f.set_attribute("/", "floor_energy", sim.diagnostics().floor_energy);
    f.set_attribute("/", "collision_loss", sim.diagnostics().collision_loss);
    f.set_attribute("/", "tc_elastic", sim.diagnostics().tc_elastic);

    const auto& rows = record.cycles;
    const std::size_t m = rows.size();
    f.write_dataset<std::int64_t>("/cycles/cycle", column<std::int64_t>(rows, [](auto& r) { return r.cycle; }), {m},
                                  {.unit = unit::one});
    f.write_dataset<double>("/cycles/time", column<double>(rows, [](auto& r) { return r.time; }), {m},
                            {.unit = unit::time});
    f.write_dataset<double>("/cycles/wall_seconds", column<double>(rows, [](auto& r) { return r.wall_seconds; }), {m},
                            {.unit = unit::wall_seconds});
    for (const auto& field : EventCounts::fields)
      f.write_dataset<std::uint64_t>(std::string("/cycles/") + field.name,
                                     column<std::uint64_t>(rows, [&](auto& r) { return r.counts.*field.member; }), {m},
                                     {.unit = unit::one});
    f.write_dataset<double>("/cycles/deepest_overlap",
                            column<double>(rows, [](auto& r) { return r.deepest_overlap; }), {m},
                            {.unit = unit::length});
    if (extra) extra(f);
    // Last, over everything above and the caller's groups.
    f.set_attribute("/", digest_attribute, f.content_digest(std::span(&digest_attribute, 1)));
    f.close();
  });
}

Restored load_checkpoint(const std::string& path, const Scene& scene) {
  const H5File f = H5File::open_read(path);
  const auto version = f.read_attribute<std::int64_t>("/", "format_version");
  require(version == 1 || version == format_version, path,
          "format version " + std::to_string(version) + " is not one this build reads (1 and " +
              std::to_string(format_version) + ")");
  if (version >= 2) {
    require(f.has_attribute("/", digest_attribute), path, "has no digest; refusing to resume from it");
    require(f.content_digest(std::span(&digest_attribute, 1)) == f.read_attribute<std::uint64_t>("/", digest_attribute),
            path, "its contents do not match its digest: the file is damaged; refusing to resume from it");
  }
  const std::string stored = resume_key(parse_scene(f.read_attribute<std::string>("/", "scene"), path));
  const std::string given = resume_key(scene);
  require(stored == given, path,
          "written for another scene: " + first_difference(stored, given) +
              " (only run.cycles, run.checkpoint_every and run.checkpoint_minutes may change); refusing to resume");

  const auto pos = f.read_dataset<double>("/particles/position").values;
  const auto vel = f.read_dataset<double>("/particles/velocity").values;
  const auto spin = f.read_dataset<double>("/particles/spin").values;
  const auto time = f.read_dataset<double>("/particles/time").values;
  const auto radius = f.read_dataset<double>("/particles/radius").values;
  const auto inv_mass = f.read_dataset<double>("/particles/inv_mass").values;
  const auto inv_inertia = f.read_dataset<double>("/particles/inv_inertia").values;
  const auto last = f.read_dataset<double>("/particles/last_contact").values;
  const auto contacts = f.read_dataset<std::uint64_t>("/particles/contacts").values;
  const auto cell = f.read_dataset<std::int32_t>("/particles/cell").values;
  const auto id = f.read_dataset<std::int32_t>("/particles/id").values;
  const std::size_t n = time.size();
  require(static_cast<std::int64_t>(n) == scene.particles, path, "holds a different number of spheres");
  for (const std::size_t size : {pos.size(), vel.size(), spin.size()}) require(size == 3 * n, path, "a vector dataset has the wrong shape");
  for (const std::size_t size : {radius.size(), inv_mass.size(), inv_inertia.size(), last.size(), contacts.size(),
                                 cell.size(), id.size()})
    require(size == n, path, "a sphere dataset has the wrong length");

  Particles ps(n);
  for (std::size_t i = 0; i < n; ++i) {
    Particle& p = ps[i];
    p.position = Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    p.velocity = Vec3(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]);
    p.spin = Vec3(spin[3 * i], spin[3 * i + 1], spin[3 * i + 2]);
    p.time = time[i];
    p.radius = radius[i];
    p.inv_mass = inv_mass[i];
    p.inv_inertia = inv_inertia[i];
    p.last_contact = last[i];
    p.contacts = contacts[i];
    p.cell = cell[i];
    p.id = id[i];
  }
  const auto et = f.read_dataset<double>("/events/time").values;
  const auto ek = f.read_dataset<std::uint8_t>("/events/kind").values;
  const auto ep = f.read_dataset<std::int32_t>("/events/partner").values;
  const auto ec = f.read_dataset<std::uint64_t>("/events/partner_contacts").values;
  for (const std::size_t size : {et.size(), ek.size(), ep.size(), ec.size()})
    require(size == n, path, "an event dataset has the wrong length");
  std::vector<Event> events(n);
  for (std::size_t i = 0; i < n; ++i) {
    require(ek[i] <= static_cast<std::uint8_t>(EventKind::recheck), path, "an event has an unknown kind");
    require(ek[i] != static_cast<std::uint8_t>(EventKind::pair) || (ep[i] >= 0 && static_cast<std::size_t>(ep[i]) < n),
            path, "a pair event names a sphere that does not exist");
    events[i] = {et[i], static_cast<EventKind>(ek[i]), ep[i], ec[i]};
  }

  EventCounts counts;
  for (const auto& field : EventCounts::fields)
    counts.*field.member = f.read_attribute<std::uint64_t>("/", std::string("count_") + field.name);
  const Diagnostics diag = read_diagnostics(f);
  const double now = f.read_attribute<double>("/", "time");
  const double origin = f.has_attribute("/", "clock_origin") ? f.read_attribute<double>("/", "clock_origin") : 0.0;
  const double next_reorder = f.read_attribute<double>("/", "next_reorder");
  require(std::isfinite(now) && now >= 0.0 && std::isfinite(next_reorder) && std::isfinite(origin), path,
          "its time, clock origin or next renumbering time is not finite; refusing to resume from a damaged state");
  validate_spheres(path, scene, ps, events, now);
  RunRecord record = read_run_record(f);
  validate_record(path, scene, record, counts, origin + now);

  std::optional<Simulation> sim;
  try {
    sim.emplace(scene, std::move(ps), std::move(events), now, counts, diag, next_reorder, origin);
  } catch (const std::exception& e) {
    require(false, path, std::string(e.what()) + "; refusing to resume from it");
  }
  validate_overlaps(path, *sim);
  return {std::move(*sim), std::move(record)};
}

RunRecord read_run_record(const H5File& f) {
  RunRecord record;
  record.wall_seconds = f.read_attribute<double>("/", "wall_seconds");
  record.cpu_seconds = f.has_attribute("/", "cpu_seconds") ? f.read_attribute<double>("/", "cpu_seconds")
                                                           : std::numeric_limits<double>::quiet_NaN();
  record.next_sample = f.read_attribute<std::int64_t>("/", "next_sample");
  const auto cyc = f.read_dataset<std::int64_t>("/cycles/cycle").values;
  const auto ct = f.read_dataset<double>("/cycles/time").values;
  const auto cw = f.read_dataset<double>("/cycles/wall_seconds").values;
  std::vector<std::vector<std::uint64_t>> cc;
  for (const auto& field : EventCounts::fields)
    cc.push_back(f.read_dataset<std::uint64_t>(std::string("/cycles/") + field.name).values);
  // Checkpoints written before the per-cycle overlap was recorded lack it: NaN there.
  const auto deepest = f.has("/cycles/deepest_overlap") ? f.read_dataset<double>("/cycles/deepest_overlap").values
                                                        : std::vector<double>(cyc.size(), CycleRecord{}.deepest_overlap);
  require(ct.size() == cyc.size() && cw.size() == cyc.size() && deepest.size() == cyc.size(), f.path(),
          "a /cycles dataset has the wrong length");
  for (const auto& counts : cc) require(counts.size() == cyc.size(), f.path(), "a /cycles count has the wrong length");
  for (std::size_t r = 0; r < cyc.size(); ++r) {
    CycleRecord row{cyc[r], ct[r], cw[r], {}, deepest[r]};
    for (std::size_t k = 0; k < cc.size(); ++k) row.counts.*EventCounts::fields[k].member = cc[k][r];
    record.cycles.push_back(row);
  }
  return record;
}

RecordedOverlap recorded_overlap(std::span<const CycleRecord> rows) {
  RecordedOverlap o;
  for (const CycleRecord& r : rows) {
    if (std::isnan(r.deepest_overlap)) continue;
    if (o.cycles++ == 0) o.first_cycle = r.cycle;
    o.deepest = std::max(o.deepest, r.deepest_overlap);
  }
  return o;
}

Diagnostics read_diagnostics(const H5File& f) {
  Diagnostics diag;
  diag.deepest_overlap = f.read_attribute<double>("/", "deepest_overlap");
  // Absent from checkpoints written before it was recorded: unknown, so that the
  // cycle in progress is not reported as if it had been watched whole.
  diag.deepest_in_window = f.has_attribute("/", "deepest_in_window")
                               ? f.read_attribute<double>("/", "deepest_in_window")
                               : std::numeric_limits<double>::quiet_NaN();
  diag.pair_virial = f.read_attribute<double>("/", "pair_virial");
  diag.floor_kicks = f.read_attribute<std::uint64_t>("/", "floor_kicks");
  // Absent from checkpoints written before it was counted: unknown.
  diag.floor_energy = f.has_attribute("/", "floor_energy") ? f.read_attribute<double>("/", "floor_energy")
                                                           : std::numeric_limits<double>::quiet_NaN();
  diag.collision_loss = f.has_attribute("/", "collision_loss") ? f.read_attribute<double>("/", "collision_loss")
                                                               : std::numeric_limits<double>::quiet_NaN();
  diag.tc_elastic = f.read_attribute<std::uint64_t>("/", "tc_elastic");
  return diag;
}

}  // namespace granular
