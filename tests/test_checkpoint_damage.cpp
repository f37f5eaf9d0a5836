// Regression: a damaged checkpoint was accepted. One flipped bit in a position,
// a velocity exponent, an inverse mass, a spin or a past cycle count went
// unnoticed and the run resumed from a state no run had reached. Now the
// digest refuses every such file, and the checks of the restored state refuse
// the ones a digest would not see (a file damaged before it was sealed, or of
// format version 1, which has none), each with a message naming what failed;
// nothing in the run folder is written.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "model/io/hdf5_file.hpp"
#include "model/run/run.hpp"
#include "support.hpp"

namespace granular {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

Scene damage_scene() {
  Scene s = testing::small_scene(300, 10.0, 3.0, 0.44);
  s.cycles = 2;
  s.samples_per_cycle = 8;
  s.checkpoint_every = 0;
  s.seed = 3;
  return s;
}

// One small run's checkpoint, made once for every test of this file.
const std::string& original() {
  static TempFolder folder;
  static const std::string path = [] {
    run_scene(damage_scene(), {.folder = folder.str("run"), .progress = false});
    return checkpoint_path(folder.str("run"));
  }();
  return path;
}

// The byte offset in the file of a contiguous dataset's element.
std::uint64_t offset_of(const std::string& path, const std::string& dataset, std::size_t element) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  const hid_t type = H5Dget_type(set);
  const haddr_t base = H5Dget_offset(set);
  const std::size_t size = H5Tget_size(type);
  H5Tclose(type);
  H5Dclose(set);
  H5Fclose(file);
  EXPECT_NE(base, HADDR_UNDEF) << dataset << " is not stored contiguously";
  return base + element * size;
}

// Flips one bit of one element (little-endian in the file, as this machine writes it) in place.
void flip_bit(const std::string& path, const std::string& dataset, std::size_t element, int bit) {
  const std::uint64_t at = offset_of(path, dataset, element) + static_cast<std::uint64_t>(bit / 8);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char byte = 0;
  f.read(&byte, 1);
  byte = static_cast<char>(byte ^ (1 << (bit % 8)));
  f.seekp(static_cast<std::streamoff>(at));
  f.write(&byte, 1);
}

// Makes the digest match the contents again, as a file damaged before it was sealed would.
void reseal(const std::string& path) {
  const std::string skip = "digest";
  const std::uint64_t digest = H5File::open_read(path).content_digest(std::span(&skip, 1));
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t attribute = H5Aopen(file, "digest", H5P_DEFAULT);
  ASSERT_GE(H5Awrite(attribute, H5T_NATIVE_UINT64, &digest), 0);
  H5Aclose(attribute);
  H5Fclose(file);
}

// The message load_checkpoint refuses the file with ("" if it accepts it).
std::string refusal(const std::string& path) {
  try {
    (void)load_checkpoint(path, damage_scene());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<double> doubles(const std::string& path, const std::string& dataset) {
  return H5File::open_read(path).read_dataset<double>(dataset).values;
}

// The lowest exponent bit (52..62) that is 0 in x: flipping it multiplies |x| by at least 2.
int lowest_zero_exponent_bit(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  for (int b = 52; b < 63; ++b)
    if (((bits >> b) & 1u) == 0) return b;
  return -1;
}

// The first element of a vector dataset whose value is nonzero and below 2 in
// magnitude: flipping its top exponent bit (62) makes it astronomically large.
std::size_t small_nonzero(const std::vector<double>& v, std::size_t from = 0, std::size_t stride = 1) {
  for (std::size_t i = from; i < v.size(); i += stride)
    if (v[i] != 0.0 && std::abs(v[i]) < 2.0) return i;
  ADD_FAILURE() << "no small nonzero value";
  return 0;
}

struct Damage {
  const char* what;
  std::string dataset;
  std::size_t element;
  int bit;
};

// One bit in each of the places of the finding.
std::vector<Damage> single_bit_damages() {
  return {{"a position's lowest bit", "/particles/position", 3 * 17 + 2, 0},
          {"a velocity's exponent", "/particles/velocity", 3 * 42 + 2, 55},
          {"an inverse mass", "/particles/inv_mass", 101, 0},
          {"a spin", "/particles/spin", 3 * 7, 10},
          {"a past cycle count", "/cycles/pair", 0, 0},
          {"a time stamp", "/particles/time", 5, 3},
          {"a pending event", "/events/time", 9, 1}};
}

TEST(CheckpointDamage, TheUndamagedCheckpointIsAccepted) {
  EXPECT_EQ(refusal(original()), "");
}

TEST(CheckpointDamage, EverySingleFlippedBitIsRefusedByTheDigest) {
  TempFolder tmp;
  for (const Damage& d : single_bit_damages()) {
    const std::string copy = tmp.str("damaged.h5");
    fs::copy_file(original(), copy, fs::copy_options::overwrite_existing);
    flip_bit(copy, d.dataset, d.element, d.bit);
    const std::string e = refusal(copy);
    EXPECT_NE(e.find("digest"), std::string::npos) << d.what << ": " << (e.empty() ? "accepted" : e);
    EXPECT_NE(e.find("damaged"), std::string::npos) << d.what << ": " << e;
  }
}

// Flips one bit, reseals the digest, and expects the state checks to refuse
// the file with a message holding `named`.
void expect_state_check_refuses(const std::string& dataset, std::size_t element, int bit, const std::string& named) {
  TempFolder tmp;
  const std::string copy = tmp.str("damaged.h5");
  fs::copy_file(original(), copy);
  flip_bit(copy, dataset, element, bit);
  reseal(copy);
  const std::string e = refusal(copy);
  EXPECT_NE(e.find(named), std::string::npos) << dataset << "[" << element << "] bit " << bit << ": "
                                              << (e.empty() ? "accepted" : e);
  EXPECT_EQ(e.find("digest"), std::string::npos) << e;
}

TEST(CheckpointDamage, APositionOutsideTheContainerIsRefusedEvenWithAMatchingDigest) {
  const std::vector<double> r = doubles(original(), "/particles/position");
  std::size_t k = 0;  // an x in [2, 8): its top exponent bit set, so that the flip makes it ~1e-308
  while (!(r[3 * k] >= 2.0 && r[3 * k] < 8.0)) ++k;
  expect_state_check_refuses("/particles/position", 3 * k, 62, "outside the side walls");
}

TEST(CheckpointDamage, AVelocityExponentIsRefusedEvenWithAMatchingDigest) {
  const std::size_t i = small_nonzero(doubles(original(), "/particles/velocity"), 2, 3);
  const double v = doubles(original(), "/particles/velocity")[i];
  // ~1e308: beyond any speed of the scene, or, from [1, 2), not finite.
  expect_state_check_refuses("/particles/velocity", i, 62, std::abs(v) >= 1.0 ? "not finite" : "faster");
}

TEST(CheckpointDamage, AnInverseMassIsRefusedEvenWithAMatchingDigest) {
  expect_state_check_refuses("/particles/inv_mass", 101, 0, "layer.mass_law");
}

TEST(CheckpointDamage, ASpinIsRefusedEvenWithAMatchingDigest) {
  const std::vector<double> w = doubles(original(), "/particles/spin");
  const std::size_t i = small_nonzero(w);
  expect_state_check_refuses("/particles/spin", i, 62, std::abs(w[i]) >= 1.0 ? "not finite" : "spins faster");
}

TEST(CheckpointDamage, APastCycleCountIsRefusedEvenWithAMatchingDigest) {
  expect_state_check_refuses("/cycles/pair", 0, 40, "cumulative pair count out of order");
}

TEST(CheckpointDamage, ATimeStampAfterTheCheckpointIsRefusedEvenWithAMatchingDigest) {
  const std::vector<double> t = doubles(original(), "/particles/time");
  const auto latest = static_cast<std::size_t>(std::max_element(t.begin(), t.end()) - t.begin());
  expect_state_check_refuses("/particles/time", latest, lowest_zero_exponent_bit(t[latest]), "after the checkpoint");
}

// Two spheres of one cell pushed 1e-4 D into each other (the closest such pair
// whose moved sphere stays in its cell): the overlap check refuses them.
TEST(CheckpointDamage, AnOverlapDeeperThanTheBoundIsRefused) {
  TempFolder tmp;
  const std::string copy = tmp.str("damaged.h5");
  fs::copy_file(original(), copy);
  const Simulation sim = load_checkpoint(original(), damage_scene()).simulation;  // in the file's order
  const Particles& ps = sim.particles();
  const std::vector<Vec3> now = sim.positions_at(sim.time());
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;  // gap, i, j
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j)
      if (ps[i].cell == ps[j].cell) pairs.emplace_back((now[i] - now[j]).norm() - ps[i].radius - ps[j].radius, i, j);
  std::sort(pairs.begin(), pairs.end());
  std::vector<double> moved = H5File::open_read(copy).read_dataset<double>("/particles/position").values;
  bool done = false;
  for (const auto& [gap, i, j] : pairs) {
    const Vec3 shift = (now[j] - now[i]).normalized() * (gap + 1e-4);
    const Vec3 r = ps[i].position + shift;
    if (!sim.grid().holds(ps[i].cell, r, 0.0)) continue;
    for (int k = 0; k < 3; ++k) moved[3 * i + static_cast<std::size_t>(k)] = r[k];
    done = true;
    break;
  }
  ASSERT_TRUE(done) << "no pair to push together";
  {
    const hid_t file = H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t set = H5Dopen2(file, "/particles/position", H5P_DEFAULT);
    ASSERT_GE(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, moved.data()), 0);
    H5Dclose(set);
    H5Fclose(file);
  }
  reseal(copy);
  const std::string e = refusal(copy);
  EXPECT_NE(e.find("overlap"), std::string::npos) << (e.empty() ? "accepted" : e);
}

// The old format, without a digest: read, its state checked all the same.
void make_version_1(const std::string& path) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Adelete(file, "digest"), 0);
  const hid_t attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
  const std::int64_t one = 1;
  ASSERT_GE(H5Awrite(attribute, H5T_NATIVE_INT64, &one), 0);
  H5Aclose(attribute);
  H5Fclose(file);
}

TEST(CheckpointDamage, AVersion1FileIsReadWithoutADigestAndItsStateStillChecked) {
  TempFolder tmp;
  const std::string copy = tmp.str("v1.h5");
  fs::copy_file(original(), copy);
  make_version_1(copy);
  EXPECT_EQ(refusal(copy), "");
  flip_bit(copy, "/particles/inv_mass", 3, 0);
  EXPECT_NE(refusal(copy).find("layer.mass_law"), std::string::npos) << refusal(copy);
}

TEST(CheckpointDamage, AnUnknownFormatVersionIsRefusedNamingIt) {
  TempFolder tmp;
  const std::string copy = tmp.str("v7.h5");
  fs::copy_file(original(), copy);
  const hid_t file = H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
  const std::int64_t seven = 7;
  ASSERT_GE(H5Awrite(attribute, H5T_NATIVE_INT64, &seven), 0);
  H5Aclose(attribute);
  H5Fclose(file);
  EXPECT_NE(refusal(copy).find("format version 7"), std::string::npos) << refusal(copy);
}

// A resume from a damaged checkpoint stops before anything in the folder is written.
TEST(CheckpointDamage, AResumeFromADamagedCheckpointWritesNothing) {
  TempFolder tmp;
  const std::string folder = tmp.str("run");
  fs::create_directories(folder);
  fs::copy_file(original(), checkpoint_path(folder));
  flip_bit(checkpoint_path(folder), "/particles/spin", 3 * 7, 10);
  const std::string before = testing::read_text(checkpoint_path(folder));
  const std::set<std::string> files = testing::file_names_in(folder);
  Scene longer = damage_scene();
  longer.cycles = 3;
  EXPECT_THROW(run_scene(longer, {.folder = folder, .resume = true, .progress = false}), std::runtime_error);
  EXPECT_EQ(testing::read_text(checkpoint_path(folder)), before);
  EXPECT_EQ(testing::file_names_in(folder), files);
}

}  // namespace
}  // namespace granular
