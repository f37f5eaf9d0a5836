#include "model/run/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/io/atomic_file.hpp"
#include "model/io/hdf5_file.hpp"
#include "model/io/provenance.hpp"
#include "model/run/scene_file.hpp"

namespace granular {

namespace {

constexpr std::int64_t format_version = 1;

// What must match for a resume: the whole scene but how long to run and how
// often to checkpoint, so that a finished run can be extended.
std::string resume_key(Scene scene) {
  scene.cycles = 1;
  scene.checkpoint_every = 0;
  return to_toml(scene);
}

void require(bool ok, const std::string& path, const std::string& what) {
  if (!ok) throw std::runtime_error("checkpoint '" + path + "': " + what);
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
    f.set_attribute("/", "time", sim.time());
    f.set_attribute("/", "next_reorder", sim.next_reorder());
    f.set_attribute("/", "commit", build_commit());  // provenance of the latest session
    f.set_attribute("/", "machine", machine_class());
    f.set_attribute("/", "wall_seconds", record.wall_seconds);
    f.set_attribute("/", "next_sample", record.next_sample);

    f.write_dataset<double>("/particles/position", flatten(ps, &Particle::position), {n, 3});
    f.write_dataset<double>("/particles/velocity", flatten(ps, &Particle::velocity), {n, 3});
    f.write_dataset<double>("/particles/spin", flatten(ps, &Particle::spin), {n, 3});
    const auto scalar = [&](const char* name, auto get) {
      using T = decltype(get(ps[0]));
      std::vector<T> v;
      v.reserve(n);
      for (const Particle& p : ps) v.push_back(get(p));
      f.write_dataset<T>(std::string("/particles/") + name, v, {n});
    };
    scalar("time", [](const Particle& p) { return p.time; });
    scalar("radius", [](const Particle& p) { return p.radius; });
    scalar("inv_mass", [](const Particle& p) { return p.inv_mass; });
    scalar("inv_inertia", [](const Particle& p) { return p.inv_inertia; });
    scalar("last_contact", [](const Particle& p) { return p.last_contact; });
    scalar("contacts", [](const Particle& p) { return p.contacts; });
    scalar("cell", [](const Particle& p) { return p.cell; });
    scalar("id", [](const Particle& p) { return p.id; });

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
    f.write_dataset<double>("/events/time", et, {n});
    f.write_dataset<std::uint8_t>("/events/kind", ek, {n});
    f.write_dataset<std::int32_t>("/events/partner", ep, {n});
    f.write_dataset<std::uint64_t>("/events/partner_contacts", ec, {n});

    for (const auto& field : EventCounts::fields)
      f.set_attribute("/", std::string("count_") + field.name, sim.counts().*field.member);
    f.set_attribute("/", "deepest_overlap", sim.diagnostics().deepest_overlap);
    f.set_attribute("/", "deepest_in_window", sim.diagnostics().deepest_in_window);
    f.set_attribute("/", "pair_virial", sim.diagnostics().pair_virial);
    f.set_attribute("/", "floor_kicks", sim.diagnostics().floor_kicks);
    f.set_attribute("/", "tc_elastic", sim.diagnostics().tc_elastic);

    const auto& rows = record.cycles;
    const std::size_t m = rows.size();
    f.write_dataset<std::int64_t>("/cycles/cycle", column<std::int64_t>(rows, [](auto& r) { return r.cycle; }), {m});
    f.write_dataset<double>("/cycles/time", column<double>(rows, [](auto& r) { return r.time; }), {m});
    f.write_dataset<double>("/cycles/wall_seconds", column<double>(rows, [](auto& r) { return r.wall_seconds; }), {m});
    for (const auto& field : EventCounts::fields)
      f.write_dataset<std::uint64_t>(std::string("/cycles/") + field.name,
                                     column<std::uint64_t>(rows, [&](auto& r) { return r.counts.*field.member; }), {m});
    f.write_dataset<double>("/cycles/deepest_overlap",
                            column<double>(rows, [](auto& r) { return r.deepest_overlap; }), {m});
    if (extra) extra(f);
    f.close();
  });
}

Restored load_checkpoint(const std::string& path, const Scene& scene) {
  const H5File f = H5File::open_read(path);
  require(f.read_attribute<std::int64_t>("/", "format_version") == format_version, path, "unknown format version");
  require(resume_key(parse_scene(f.read_attribute<std::string>("/", "scene"), path)) == resume_key(scene), path,
          "written for another scene (only run.cycles and run.checkpoint_every may change); refusing to resume");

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

  return {Simulation(scene, std::move(ps), std::move(events), f.read_attribute<double>("/", "time"), counts, diag,
                     f.read_attribute<double>("/", "next_reorder")),
          read_run_record(f)};
}

RunRecord read_run_record(const H5File& f) {
  RunRecord record;
  record.wall_seconds = f.read_attribute<double>("/", "wall_seconds");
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
  diag.tc_elastic = f.read_attribute<std::uint64_t>("/", "tc_elastic");
  return diag;
}

}  // namespace granular
