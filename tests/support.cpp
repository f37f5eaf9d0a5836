#include "support.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "model/engine/initial_condition.hpp"
#include "model/engine/random.hpp"
#include "model/io/hdf5_file.hpp"

extern char** environ;  // the process environment, handed to the children spawned

namespace granular::testing {

TempFolder::TempFolder() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("granular-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

TempFolder::~TempFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

std::set<std::string> file_names_in(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

int spawn(const std::vector<std::string>& argv, const std::filesystem::path& out, const std::filesystem::path& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) ADD_FAILURE() << "cannot start " << argv[0] << ": " << std::strerror(failed);
  return failed != 0 ? -1 : pid;
}

int wait_for(int pid) {
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

int run_process(const std::vector<std::string>& argv, const std::filesystem::path& out,
                const std::filesystem::path& err) {
  return wait_for(spawn(argv, out, err));
}

Scene small_scene(std::int64_t particles, double box, double gamma, double f_star) {
  Scene s;
  s.particles = particles;
  s.box = box;
  s.gamma = gamma;
  s.f_star = f_star;
  return s;
}

Particle sphere(const Vec3& r, const Vec3& v, double diameter) {
  Particle p;
  set_mass(p, diameter, MassLaw::equal);
  p.position = r;
  p.velocity = v;
  return p;
}

double kinetic_energy(const Particles& particles, const std::vector<Vec3>& velocities) {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e += 0.5 * velocities[i].squaredNorm() / particles[i].inv_mass +
         0.5 * particles[i].spin.squaredNorm() / particles[i].inv_inertia;
  return e;
}

double brute_force_deepest_overlap(const Simulation& sim, double t) {
  const auto r = sim.positions_at(t);
  const auto& ps = sim.particles();
  const bool periodic = sim.scene().container == Container::periodic_gas;
  const double L = sim.scene().box;
  double deepest = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      Vec3 d = r[i] - r[j];
      if (periodic)  // the nearest image
        for (int axis = 0; axis < 3; ++axis) d[axis] -= L * std::round(d[axis] / L);
      deepest = std::max(deepest, ps[i].radius + ps[j].radius - d.norm());
    }
  return deepest;
}

void expect_same_checkpoint(const std::string& a, const std::string& b) {
  const H5File fa = H5File::open_read(a), fb = H5File::open_read(b);
  for (const char* name : {"/particles/position", "/particles/velocity", "/particles/spin", "/particles/time",
                           "/particles/radius", "/particles/inv_mass", "/particles/inv_inertia",
                           "/particles/last_contact", "/events/time"}) {
    const auto va = fa.read_dataset<double>(name).values, vb = fb.read_dataset<double>(name).values;
    ASSERT_EQ(va.size(), vb.size()) << name;
    EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)), 0) << name << " differs";
  }
  for (const char* name : {"/particles/contacts", "/events/partner_contacts"})
    EXPECT_EQ(fa.read_dataset<std::uint64_t>(name).values, fb.read_dataset<std::uint64_t>(name).values) << name;
  for (const char* name : {"/particles/cell", "/particles/id", "/events/partner"})
    EXPECT_EQ(fa.read_dataset<std::int32_t>(name).values, fb.read_dataset<std::int32_t>(name).values) << name;
  EXPECT_EQ(fa.read_dataset<std::uint8_t>("/events/kind").values, fb.read_dataset<std::uint8_t>("/events/kind").values);
  const double ta = fa.read_attribute<double>("/", "time"), tb = fb.read_attribute<double>("/", "time");
  EXPECT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0);
  EXPECT_EQ(fa.read_attribute<std::uint64_t>("/", "count_pair"), fb.read_attribute<std::uint64_t>("/", "count_pair"));
  EXPECT_EQ(fa.read_attribute<std::int64_t>("/", "next_sample"), fb.read_attribute<std::int64_t>("/", "next_sample"));
}

bool run_within_budget(Simulation& sim, double t_end, std::uint64_t budget) {
  const std::uint64_t start = sim.counts().all();
  while (sim.next_event_time() <= t_end) {
    if (sim.counts().all() - start >= budget) return false;
    sim.step();
  }
  sim.run_until(t_end);
  return true;
}

void expect_sound(const Simulation& sim) {
  for (const Particle& p : sim.particles())
    ASSERT_TRUE(p.position.allFinite() && p.velocity.allFinite() && p.spin.allFinite());
  EXPECT_LE(sim.diagnostics().deepest_overlap, overlap_limit);
  EXPECT_LE(sim.deepest_overlap_now(), overlap_limit);
  // Also over all pairs, independently of the engine's cell grid (which a
  // sphere filed in the wrong cell would escape), wherever that is affordable.
  if (sim.particles().size() <= brute_force_limit) {
    EXPECT_LE(brute_force_deepest_overlap(sim, sim.time()), overlap_limit);
  }
}

}  // namespace granular::testing
