// engine_bench: wall seconds per drive cycle of the engine on the paper's scenes.
//
// Each scene first runs --warmup cycles from its initial condition (the layer
// starts as a loose lattice and needs a few cycles to land and bounce as a
// body; at scene (b) the contacts per cycle are steady from cycle 6 on), so the
// timed cycles come after that transient. The warmed-up state is cached as a
// checkpoint in the build folder, keyed by scene and commit, so a rerun measures at once. Then it runs --cycles cycles and prints a table. Speeds on a
// shared machine are noisy: compare them as ratios within one run.
//
//   engine_bench [--scene FILE ...] [--warmup N] [--cycles N] [--cache DIR]
//   engine_bench --sweep [...]   scene (b)'s depth and drive at P = 1e4 .. 1e6
//                                (L grown with sqrt(P)): is the cost per collision flat?
//   engine_bench --gas [--sweep] [--phi F] [--melt C] [--timed C]
//                                the elastic hard-sphere gas in the periodic cube
//                                (model/engine/hard_sphere_gas.hpp) at N = 64000
//                                (--sweep: N = 1e4 .. 1e6), the workload every
//                                event-driven code runs: melted for C collisions
//                                per sphere, then timed over C; its reduced
//                                pressure beside Carnahan-Starling's checks
//                                that the timed run is the right physics;
//                                --side S (repeatable): N = S^3 instead;
//                                --cell-side A: cells at least A D wide, so
//                                that the instructions per collision against
//                                the candidates per search price a candidate;
//                                --sectors K [--window W]: K cubes of S^3
//                                taking turns, W mean free times each (the
//                                floor of an event order local in space),
//                                after one cube of as many in time order
//                                and before one cube of S^3 alone;
//                                --numbering lattice|morton|random: the
//                                spheres' order in memory, kept through the run
//   engine_bench --memory [--chains K]
//                                nanoseconds per load of the machine's caches and
//                                DRAM, dependent and K at a time
//                                (bench/memory_latency.hpp): the bound on an event
//                                whose data miss every cache
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "memory_latency.hpp"
#include "model/engine/hard_sphere_gas.hpp"
#include "model/engine/initial_condition.hpp"
#include "model/engine/random.hpp"
#include "model/run/checkpoint.hpp"
#include "reference/hard_sphere_theory.hpp"
#include "model/io/provenance.hpp"
#include "model/run/scene_file.hpp"

using namespace granular;

namespace {

struct Measurement {
  std::string name;
  std::int64_t particles = 0;
  double cycles = 0, wall = 0;
  EventCounts counts;
  std::uint64_t searches = 0;  // neighbour searches (predictions of all of a sphere's events)
};

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

Simulation warmed_up(const Scene& scene, int warmup, const std::string& cache) {
  const std::string path = cache + "/" + std::to_string(std::hash<std::string>{}(to_toml(scene) + build_commit())) +
                           "-warm" + std::to_string(warmup) + ".h5";
  if (std::filesystem::exists(path)) {
    try {
      return std::move(load_checkpoint(path, scene).simulation);
    } catch (const std::exception&) {
      // a stale cache entry: warm up again
    }
  }
  Simulation sim(scene, make_initial_layer(scene));
  std::fprintf(stderr, "warming up %d cycles (cached in %s)\n", warmup, path.c_str());
  sim.run_until(warmup * scene.period());
  std::filesystem::create_directories(cache);
  save_checkpoint(path, sim, {});
  return sim;
}

Measurement measure(const std::string& name, const Scene& scene, int warmup, double cycles, const std::string& cache) {
  Simulation sim = warmed_up(scene, warmup, cache);
  const EventCounts before = sim.counts();
  const std::uint64_t searches_before = sim.searches();
  const double t0 = sim.time();
  const auto start = std::chrono::steady_clock::now();
  sim.run_until(t0 + cycles * scene.period());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {name, scene.particles, cycles, wall, sim.counts() - before, sim.searches() - searches_before};
}

// Scene (b) of the sweep: the same depth N and drive in a box of P spheres.
Scene scaled(const Scene& base, std::int64_t particles) {
  Scene s = base;
  s.box = std::sqrt(particles * (pi / 6.0) / (base.depth() * packing_fraction));
  s.particles = Scene::particles_for_depth(base.depth(), s.box);
  s.validate();
  return s;
}

// Runs the gas until `collisions` more pair collisions have happened (in steps
// of a tenth of a mean free time, so the overshoot is small).
void run_pair_collisions(Simulation& sim, std::uint64_t collisions, double step) {
  const std::uint64_t target = sim.counts().pair + collisions;
  while (sim.counts().pair < target) sim.run_until(sim.time() + step);
}

// The order in which the gas's spheres are numbered. The engine renumbers in
// cell order only every Simulation::reorder_interval (5 time units, about 140
// collisions per sphere of the gas at phi = 0.45), so a run of the default
// lengths (--melt 20, --timed under 120) keeps it throughout; the row of one
// sector alone, timed over K times as many collisions per sphere, lasts long
// enough to be renumbered.
// "lattice": as built, the lattice's rows (z fastest, where the cell index runs
// x fastest); "morton": along the Z curve of the lattice's sites, so that
// neighbours in all three directions are mostly near in memory; "random": no
// order, each candidate of a search in a line of its own.
enum class Numbering { lattice, morton, random };

// The bits of three indices interleaved: the place of a site along the Z curve.
std::uint64_t morton_code(std::int32_t ix, std::int32_t iy, std::int32_t iz) {
  std::uint64_t code = 0;
  for (int bit = 0; bit < 21; ++bit)
    code |= ((static_cast<std::uint64_t>(ix) >> bit & 1U) << (3 * bit)) |
            ((static_cast<std::uint64_t>(iy) >> bit & 1U) << (3 * bit + 1)) |
            ((static_cast<std::uint64_t>(iz) >> bit & 1U) << (3 * bit + 2));
  return code;
}

// spacing: the lattice's; seed: the shuffle's.
void renumber(Particles& particles, double spacing, std::uint64_t seed, Numbering numbering) {
  switch (numbering) {
    case Numbering::lattice:
      return;
    case Numbering::random: {  // Fisher-Yates, with the engine's generator for reproducible bits
      Random random(seed);
      for (std::size_t i = particles.size(); i-- > 1;)
        std::swap(particles[i], particles[static_cast<std::size_t>(random.uniform() * static_cast<double>(i + 1))]);
      return;
    }
    case Numbering::morton: {
      const auto site = [spacing](double x) { return static_cast<std::int32_t>(std::floor(x / spacing)); };
      const auto code = [&site](const Particle& p) {
        return morton_code(site(p.position.x()), site(p.position.y()), site(p.position.z()));
      };
      std::stable_sort(particles.begin(), particles.end(),
                       [&code](const Particle& p, const Particle& q) { return code(p) < code(q); });
      return;
    }
  }
}

std::uint64_t pair_collisions(const std::vector<Simulation>& sims) {
  std::uint64_t sum = 0;
  for (const Simulation& sim : sims) sum += sim.counts().pair;
  return sum;
}

// The gas of sectors x per_side^3 spheres at phi, melted, then timed; one line of
// the table. With one sector it is one periodic cube, its events in time order.
// With more, each sector is a periodic cube of its own (its own seed and state),
// and they take turns, each advanced `window` mean free times before the next:
// the ideal of an event loop whose order is local in space (sectors of a large
// box advanced through short windows of time), without the exchanges at the
// sectors' borders that such a loop must add. Its cost per collision at 10^6
// spheres is the floor of that loop's. cell_side: the grid's smallest cell side
// (0: the engine's own, the largest diameter).
double time_gas(int per_side, int sectors, double window, Numbering numbering, double phi, double melt, double timed,
                double cell_side, double first_ns) {
  std::vector<Simulation> sims;
  sims.reserve(static_cast<std::size_t>(sectors));
  for (int k = 0; k < sectors; ++k) {
    HardSphereGas gas = make_hard_sphere_gas(per_side, phi, 1.0, static_cast<std::uint64_t>(k + 1));
    gas.scene.min_cell_side = cell_side;  // checked by the Simulation's scene validation
    renumber(gas.particles, gas.scene.box / per_side, 0x5eed0000U + static_cast<std::uint64_t>(k), numbering);
    sims.emplace_back(gas.scene, gas.particles);
  }
  const auto per_sector = static_cast<double>(sims.front().particles().size());
  const double n = per_sector * sectors;
  const double z_cs = reference::carnahan_starling_compressibility_factor(phi);
  // Enskog's collision rate per sphere at T = 1 (pair collisions per unit time, each counted once per sphere).
  const double rate = 4.0 * (6.0 * phi / pi) * std::sqrt(pi) * reference::carnahan_starling_contact_value(phi);
  for (Simulation& sim : sims)
    run_pair_collisions(sim, static_cast<std::uint64_t>(0.5 * melt * per_sector), 0.1 / rate);
  EventCounts before;
  std::uint64_t searches0 = 0;
  std::vector<double> t0, w0;
  for (const Simulation& sim : sims) {
    before = before + sim.counts();
    searches0 += sim.searches();
    t0.push_back(sim.time());
    w0.push_back(sim.diagnostics().pair_virial);
  }
  const std::uint64_t target = pair_collisions(sims) + static_cast<std::uint64_t>(0.5 * timed * n);
  const auto start = std::chrono::steady_clock::now();
  while (pair_collisions(sims) < target)
    for (Simulation& sim : sims) sim.run_until(sim.time() + window / rate);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EventCounts after;
  std::uint64_t searches = 0;
  // Z = p / (n k T) = 1 + sum(r_12 . J_1) / (3 N T t), T = 1 (elastic: it stays 1); over the sectors, which
  // all hold per_sector spheres, the mean of theirs.
  double z = 1.0;
  for (std::size_t k = 0; k < sims.size(); ++k) {
    after = after + sims[k].counts();
    searches += sims[k].searches();
    z += (sims[k].diagnostics().pair_virial - w0[k]) / (3.0 * n * (sims[k].time() - t0[k]));
  }
  const EventCounts c = after - before;
  const double ns = 1e9 * wall / static_cast<double>(c.pair);
  // A search takes the spheres of 27 cells: on average 27 N / cells of them.
  const double per_collision = static_cast<double>(searches - searches0) / static_cast<double>(c.pair);
  const double candidates = 27.0 * per_sector / static_cast<double>(sims.front().grid().cells());
  const std::string name = sectors == 1 ? "gas" : std::to_string(sectors) + "x" + std::to_string(per_side) + "^3";
  std::printf("%-10s %8.0f %5.3f %12.4g %10.4g %10.4g %10.4g %10.4g %9.1f %6.3f %6.3f %7.2f %11.3f %11.2f\n",
              name.c_str(), n, phi, c.pair / wall, c.all() / wall, c.cell_cross / wall, c.stale / wall,
              c.recheck / wall, ns, z, z_cs, first_ns > 0.0 ? ns / first_ns : 1.0, per_collision, candidates);
  std::fflush(stdout);
  return ns;
}

int gas_table(std::vector<int> sides, bool sweep, int sectors, double window, Numbering numbering, double phi,
              double melt, double timed, double cell_side) {
  std::printf("engine_bench --gas, commit %s, %s, %s\n", build_commit().c_str(), machine_class().c_str(),
              utc_timestamp().c_str());
  std::printf("elastic hard spheres in the periodic cube, melted %g collisions per sphere, timed over %g; Z = p/(n kT) "
              "from the virial, Z_CS Carnahan-Starling's\n", melt, timed);
  if (cell_side > 0.0) std::printf("cells at least %g D a side\n", cell_side);
  if (numbering != Numbering::lattice)
    std::printf("spheres numbered %s\n", numbering == Numbering::morton ? "along the Z curve" : "at random");
  if (sectors > 1)
    std::printf("the first row: one cube of about as many spheres, in time order; then %d independent cubes of S^3 "
                "taking turns, %g mean free times each; the last: one cube of S^3 alone\n", sectors, window);
  std::printf("%-10s %8s %5s %12s %10s %10s %10s %10s %9s %6s %6s %7s %11s %11s\n", "workload", "N", "phi",
              "collisions/s", "events/s", "cross/s", "stale/s", "recheck/s", "ns/coll", "Z", "Z_CS", "ns/ns0",
              "search/coll", "cand/search");
  double first = 0.0;
  if (sides.empty()) sides = sweep ? std::vector<int>{22, 40, 46, 67, 100} : std::vector<int>{40};
  if (sectors > 1) {  // the reference: one cube of the same number of spheres (to the nearest whole side)
    const double total = static_cast<double>(sectors) * std::pow(sides.front(), 3);
    first = time_gas(static_cast<int>(std::lround(std::cbrt(total))), 1, 0.1, numbering, phi, melt, timed, cell_side,
                     0.0);
  }
  for (const int side : sides) {
    const double ns = time_gas(side, sectors, window, numbering, phi, melt, timed, cell_side, first);
    if (first == 0.0) first = ns;
  }
  // One sector alone, its state in the caches throughout (as many collisions timed as in the rows above).
  if (sectors > 1) time_gas(sides.front(), 1, 0.1, numbering, phi, melt, timed * sectors, cell_side, first);
  std::printf("peak memory: %.1f MiB\n", peak_memory_mib());
  return 0;
}

int memory_table(int chains) {
  std::printf("engine_bench --memory, commit %s, %s, %s\n", build_commit().c_str(), machine_class().c_str(),
              utc_timestamp().c_str());
  std::printf("a chase through a random cycle of 64-byte lines: ns per load, one chase (each load waits for the "
              "last) and %d interleaved\n", chains);
  std::printf("%12s %14s %14s\n", "bytes", "dependent", ("interleaved x" + std::to_string(chains)).c_str());
  std::vector<std::size_t> sets;
  for (std::size_t b = std::size_t{16} << 10; b <= std::size_t{1} << 30; b *= 2) sets.push_back(b);
  for (const bench::LoadCost& row : bench::measure_load_costs(sets, std::size_t{1} << 22, chains)) {
    std::printf("%12zu %14.2f %14.2f\n", row.bytes, row.ns_dependent, row.ns_independent);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"engine_bench: seconds per drive cycle on the paper's scenes"};
  std::vector<std::string> scenes{std::string(GRANULAR_SOURCE_DIR) + "/configs/scene_b.toml"};
  int warmup = 5;
  double cycles = 3;
  std::string cache = "bench_cache";
  app.add_option("--scene", scenes, "scene files to time; the last one gives the closing lines");
  app.add_option("--warmup", warmup, "cycles run before timing")->check(CLI::Range(0, 10000));
  app.add_option("--cycles", cycles, "cycles timed (a fraction is fine, e.g. under callgrind)")
      ->check(CLI::Range(1e-3, 1e4));
  app.add_option("--cache", cache, "folder for warmed-up checkpoints");
  bool sweep = false;
  app.add_flag("--sweep", sweep, "time the last scene's depth and drive at P = 1e4, 3e4, 1e5, 3e5, 1e6 "
                                 "(with --gas: the gas at N = 22^3, 40^3, 46^3, 67^3, 100^3)");
  bool gas = false;
  double phi = 0.45, melt = 20.0, timed = 20.0;  // melt: at 5, Z is still 13 % above CS at phi = 0.45; at 20, 0.7 %
  app.add_flag("--gas", gas, "time the elastic hard-sphere gas at N = 64000 instead of the scenes");
  app.add_option("--phi", phi, "the gas's packing fraction")->check(CLI::Range(0.01, 0.5));
  app.add_option("--melt", melt, "collisions per sphere before timing the gas")->check(CLI::Range(0.0, 1e4));
  app.add_option("--timed", timed, "collisions per sphere timed in the gas")->check(CLI::Range(0.1, 1e4));
  std::vector<int> sides;
  app.add_option("--side", sides, "with --gas: time N = S^3 spheres (repeatable)")->check(CLI::Range(4, 200));
  double cell_side = 0.0;
  int sectors = 1;
  double window = 0.1;
  app.add_option("--sectors", sectors, "with --gas: K independent cubes of S^3 spheres taking turns (the ideal of an "
                 "event order local in space), after one cube of as many spheres in time order")
      ->check(CLI::Range(1, 100000));
  CLI::Option* sectors_option = app.get_option("--sectors");
  app.add_option("--window", window, "with --sectors: mean free times a cube runs before the next takes its turn")
      ->check(CLI::Range(1e-4, 1e3))
      ->needs(sectors_option);
  Numbering numbering = Numbering::lattice;
  app.add_option("--numbering", numbering, "with --gas: the spheres' order in memory, kept through the run")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Numbering>{{"lattice", Numbering::lattice},
                                                                           {"morton", Numbering::morton},
                                                                           {"random", Numbering::random}}));
  app.add_option("--cell-side", cell_side, "with --gas: the grid's cells at least this wide (D; default the "
                 "largest diameter), to price a candidate of a search")->check(CLI::Range(1.0, 10.0));
  bool memory = false;
  int chains = 8;
  app.add_flag("--memory", memory, "time loads from the caches and DRAM instead of the engine");
  app.add_option("--chains", chains, "with --memory: independent chases in flight")->check(CLI::Range(1, 64));
  CLI11_PARSE(app, argc, argv);
  if (memory) return memory_table(chains);
  if (sectors > 1 && (sweep || sides.size() != 1)) {
    std::fprintf(stderr, "engine_bench: --sectors takes one --side S (the cubes' size) and no --sweep\n");
    return 2;
  }
  if (gas) {
    try {
      return gas_table(sides, sweep, sectors, window, numbering, phi, melt, timed, cell_side);
    } catch (const SceneError& e) {  // --cell-side beyond a third of the cube
      std::fprintf(stderr, "engine_bench: %s\n", e.what());
      return 2;
    }
  }
  std::vector<std::pair<std::string, Scene>> runs;
  for (const std::string& file : scenes) runs.emplace_back(std::filesystem::path(file).stem().string(), load_scene(file));
  if (sweep) {
    const Scene base = runs.back().second;
    runs.clear();
    for (const std::int64_t p : {10000, 30000, 100000, 300000, 1000000})
      runs.emplace_back("P=" + std::to_string(p), scaled(base, p));
  }

  std::printf("engine_bench, commit %s, %s, %s\n", build_commit().c_str(), machine_class().c_str(),
              utc_timestamp().c_str());
  std::printf("%-10s %7s %8s %12s %10s %10s %10s %12s %10s %9s\n", "scene", "P", "s/cycle", "collisions/s",
              "pair/s", "wall/s", "plate/s", "bookkeep/s", "coll/P/cyc", "ns/coll");
  Measurement last;
  double first_ns = 0.0;
  for (const auto& [name, scene] : runs) {
    last = measure(name, scene, warmup, cycles, cache);
    const EventCounts& c = last.counts;
    const double w = last.wall;
    std::printf("%-10s %7lld %8.3f %12.4g %10.4g %10.4g %10.4g %12.4g %10.1f %9.1f\n", last.name.c_str(),
                static_cast<long long>(last.particles), w / last.cycles, c.physical() / w, c.pair / w,
                (c.side_wall + c.lid) / w, c.plate / w, c.bookkeeping() / w,
                c.contacts_per_particle(last.particles) / last.cycles,
                1e9 * w / c.physical());
    if (sweep) {
      const double ns = 1e9 * w / c.physical();
      if (first_ns == 0.0) first_ns = ns;
      std::printf("           L = %.1f D; ns per collision %.2f x that at the smallest P; peak memory so far %.0f B per sphere\n",
                  scene.box, ns / first_ns, peak_memory_mib() * 1048576.0 / last.particles);
    }
    std::fflush(stdout);
  }
  std::printf("bookkeeping: cell crossings %llu, rechecks %llu, stale pair events %llu, neighbour searches %llu "
              "(%.2f per physical collision; last scene)\n",
              static_cast<unsigned long long>(last.counts.cell_cross),
              static_cast<unsigned long long>(last.counts.recheck), static_cast<unsigned long long>(last.counts.stale),
              static_cast<unsigned long long>(last.searches),
              static_cast<double>(last.searches) / static_cast<double>(last.counts.physical()));
  std::printf("peak memory: %.1f MiB (%.0f bytes per sphere of the last scene)\n", peak_memory_mib(),
              peak_memory_mib() * 1048576.0 / last.particles);
  std::printf("s/cycle: %.4f\n", last.wall / last.cycles);
  std::printf("collisions/s: %.4g\n", last.counts.physical() / last.wall);
}
