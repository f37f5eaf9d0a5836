#pragma once
// Helpers shared by the tests: small scenes, hand-placed spheres, invariants.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "model/engine/hard_sphere_gas.hpp"
#include "model/engine/particles.hpp"
#include "model/engine/scene.hpp"
#include "model/engine/simulation.hpp"

namespace granular::testing {

// A fresh directory per object, removed with it, so that tests never see each
// other's files and can run in parallel processes.
class TempFolder {
 public:
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  [[nodiscard]] std::string str(const std::string& sub = "") const { return (path_ / sub).string(); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A file's whole content, and the names of the entries of a folder.
std::string read_text(const std::filesystem::path& path);
std::set<std::string> file_names_in(const std::filesystem::path& folder);

// A child process running argv[0] with the arguments argv[1..] (no shell),
// its stdout and stderr written to the files named (truncated first).
int spawn(const std::vector<std::string>& argv, const std::filesystem::path& out, const std::filesystem::path& err);
// Waits for a child: its exit status, or 128 + the signal that ended it, as a shell reports it.
int wait_for(int pid);
// spawn, then wait_for.
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& out,
                const std::filesystem::path& err);

// Three draws of f in the order x, y, z, one statement each. The order in which
// a function's arguments are evaluated is unspecified, and gcc and clang differ,
// so Vec3(f(), f(), f()) would give each compiler other cases from the same seed.
template <class F>
Vec3 draw3(F&& f) {
  const double x = f();
  const double y = f();
  const double z = f();
  return Vec3(x, y, z);
}

// A scene of the paper's model with a small box and the given drive.
Scene small_scene(std::int64_t particles, double box, double gamma, double f_star);

// A sphere of diameter d at r with velocity v (equal-mass law).
Particle sphere(const Vec3& r, const Vec3& v, double diameter = 1.0);

// Total kinetic energy (translation + rotation), in m g D.
double kinetic_energy(const Particles& particles, const std::vector<Vec3>& velocities);

// The deepest overlap among all pairs, by brute force over every pair at time t.
double brute_force_deepest_overlap(const Simulation& sim, double t);

// The overlap the hard cases allow (docs/testing.md), in D.
inline constexpr double overlap_limit = 1e-9;

// Two checkpoints bit for bit: every sphere and event dataset, the clock, the
// pair count and the next sample. Exact restarts promise all of it, so a test
// of one compares everything rather than the fields it thinks of.
void expect_same_checkpoint(const std::string& a, const std::string& b);

// Runs to t_end unless the event budget runs out first (a stall); returns
// whether t_end was reached.
bool run_within_budget(Simulation& sim, double t_end, std::uint64_t budget);

// Every state finite, and no overlap deeper than overlap_limit, now or at any
// contact; now also by brute force over all pairs up to brute_force_limit spheres.
inline constexpr std::size_t brute_force_limit = 10000;
void expect_sound(const Simulation& sim);

// The hard-sphere gas of the validation tests (model/engine/hard_sphere_gas.hpp).
using Gas = HardSphereGas;
inline Gas make_gas(int per_side, double phi, double temperature, std::uint64_t seed) {
  return make_hard_sphere_gas(per_side, phi, temperature, seed);
}

}  // namespace granular::testing
