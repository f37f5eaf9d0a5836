// Snapshots (model/run/snapshot.hpp): the HDF5 file holds the spheres at time t in
// id order, the XDMF file is well formed and names exactly what the HDF5 file
// holds, and a second snapshot to the same stem replaces both files cleanly.
#include "model/run/snapshot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "model/io/hdf5_file.hpp"
#include "model/engine/initial_condition.hpp"
#include "support.hpp"

namespace granular {
namespace {

namespace fs = std::filesystem;
using testing::file_names_in;
using testing::read_text;
using testing::TempFolder;


// The index of each sphere id in the engine's current order.
std::map<std::int32_t, std::size_t> index_of_id(const Simulation& sim) {
  std::map<std::int32_t, std::size_t> index;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) index[sim.particles()[i].id] = i;
  return index;
}

// Every dataset of a snapshot row by row against the simulation at t.
void expect_spheres_at(const H5File& f, const Simulation& sim, double t) {
  const auto r = sim.positions_at(t), v = sim.velocities_at(t);
  const auto index = index_of_id(sim);
  const std::size_t n = sim.particles().size();
  const auto id = f.read_dataset<std::int32_t>("id");
  const auto position = f.read_dataset<double>("position"), velocity = f.read_dataset<double>("velocity");
  const auto spin = f.read_dataset<double>("spin");
  const auto diameter = f.read_dataset<double>("diameter"), speed = f.read_dataset<double>("speed");
  ASSERT_EQ(id.shape, (Shape{n}));
  ASSERT_EQ(position.shape, (Shape{n, 3}));
  ASSERT_EQ(velocity.shape, (Shape{n, 3}));
  ASSERT_EQ(spin.shape, (Shape{n, 3}));
  ASSERT_EQ(diameter.shape, (Shape{n}));
  ASSERT_EQ(speed.shape, (Shape{n}));
  EXPECT_TRUE(std::is_sorted(id.values.begin(), id.values.end()));
  EXPECT_EQ(std::set<std::int32_t>(id.values.begin(), id.values.end()).size(), n) << "ids repeat";
  for (std::size_t row = 0; row < n; ++row) {
    ASSERT_TRUE(index.contains(id.values[row])) << "unknown id " << id.values[row];
    const std::size_t i = index.at(id.values[row]);
    const Particle& p = sim.particles()[i];
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(position.values[3 * row + k], r[i][k]) << "row " << row;
      EXPECT_EQ(velocity.values[3 * row + k], v[i][k]) << "row " << row;
      EXPECT_EQ(spin.values[3 * row + k], p.spin[k]) << "row " << row;
    }
    EXPECT_EQ(diameter.values[row], 2.0 * p.radius);
    EXPECT_EQ(speed.values[row], v[i].norm());
  }
}

// A few spheres placed by hand, given ids out of order, in flight with spin.
Simulation hand_placed() {
  const Scene s = testing::small_scene(3, 6.0, 2.0, 0.4);
  Particles ps = {testing::sphere({1.5, 2.0, 3.0}, {0.3, 0.0, 0.5}, 1.0),
                  testing::sphere({4.0, 4.5, 2.0}, {-0.2, 0.1, 0.0}, 0.995),
                  testing::sphere({3.0, 1.0, 4.0}, {0.0, -0.4, -0.1}, 1.01)};
  ps[0].id = 7, ps[1].id = 2, ps[2].id = 5;
  ps[0].spin = {1.0, -2.0, 0.5};
  ps[2].spin = {0.0, 0.25, -3.0};
  Simulation sim(s, std::move(ps));
  sim.run_until(0.2);
  return sim;
}

TEST(Snapshot, HandPlacedSpheresReadBackInIdOrderAtTimeT) {
  const TempFolder folder;
  const Simulation sim = hand_placed();
  const double t = 0.25;  // later than the clock: every sphere is brought forward
  write_snapshot(folder.path() / "snap", sim, t);

  const H5File f = H5File::open_read(folder.str("snap.h5"));
  expect_spheres_at(f, sim, t);
  EXPECT_EQ(f.read_dataset<std::int32_t>("id").values, (std::vector<std::int32_t>{2, 5, 7}));
  EXPECT_EQ(f.read_dataset<double>("diameter").values, (std::vector<double>{0.995, 1.01, 1.0}));
  EXPECT_EQ(f.read_dataset<std::int32_t>("vertices").values, (std::vector<std::int32_t>{0, 1, 2}));

  const PlateDrive& drive = sim.drive();
  EXPECT_EQ(f.read_attribute<double>("/", "time"), t);
  EXPECT_EQ(f.read_attribute<double>("/", "plate_height"), drive.height(t));
  EXPECT_EQ(f.read_attribute<double>("/", "plate_velocity"), drive.velocity(t));
  EXPECT_EQ(f.read_attribute<double>("/", "box"), 6.0);
  EXPECT_EQ(f.read_attribute<std::int64_t>("/", "particles"), 3);
  const double h = drive.height(t);
  const auto corners = f.read_dataset<double>("plate/corners");
  EXPECT_EQ(corners.shape, (Shape{4, 3}));
  EXPECT_EQ(corners.values, (std::vector<double>{0, 0, h, 6, 0, h, 6, 6, h, 0, 6, h}));
}

TEST(Snapshot, RenumberedLayerIsWrittenInIdOrder) {
  const TempFolder folder;
  const Scene s = testing::small_scene(200, 8.0, 3.0, 0.44);
  Simulation sim(s, make_initial_layer(s));
  sim.run_until(1.5 * Simulation::reorder_interval);
  const auto& ps = sim.particles();
  const bool renumbered =
      !std::is_sorted(ps.begin(), ps.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });
  ASSERT_TRUE(renumbered) << "the engine kept id order: this test would not show the sort";
  write_snapshot(folder.path() / "layer", sim, sim.time());

  const H5File f = H5File::open_read(folder.str("layer.h5"));
  expect_spheres_at(f, sim, sim.time());
  const auto id = f.read_dataset<std::int32_t>("id").values;
  for (std::size_t k = 0; k < id.size(); ++k) ASSERT_EQ(id[k], static_cast<std::int32_t>(k));
}

// The elements of a small XML document, in document order, with their
// attributes and text; fails the test if the tags do not nest into one root.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
};

std::vector<Element> parse_xml(const std::string& xml) {
  std::vector<Element> elements;
  std::vector<std::size_t> open;
  int roots = 0;
  std::size_t at = 0;
  const std::regex attribute(R"(([A-Za-z_:][-\w.:]*)\s*=\s*"([^"]*)\")");
  while ((at = xml.find('<', at)) != std::string::npos) {
    if (xml.compare(at, 2, "<?") == 0) {
      at = xml.find("?>", at);
      EXPECT_NE(at, std::string::npos) << "unterminated <?";
      continue;
    }
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos) {
      ADD_FAILURE() << "unterminated tag at " << at;
      break;
    }
    std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.starts_with('/')) {
      if (open.empty() || elements[open.back()].name != tag.substr(1)) {
        ADD_FAILURE() << "</" << tag.substr(1) << "> closes nothing open";
        break;
      }
      open.pop_back();
    } else {
      const bool empty = tag.ends_with('/');
      if (empty) tag.pop_back();
      Element e;
      e.name = tag.substr(0, tag.find_first_of(" \t\n"));
      for (std::sregex_iterator m(tag.begin(), tag.end(), attribute), none; m != none; ++m)
        EXPECT_TRUE(e.attributes.emplace((*m)[1], (*m)[2]).second) << "attribute repeated in <" << e.name << ">";
      if (open.empty()) ++roots;
      elements.push_back(e);
      if (!empty) open.push_back(elements.size() - 1);
    }
    at = end + 1;
    const std::size_t next = xml.find('<', at);
    if (!open.empty()) elements[open.back()].text += xml.substr(at, next - at);
  }
  EXPECT_TRUE(open.empty()) << "unclosed <" << (open.empty() ? "" : elements[open.back()].name) << ">";
  EXPECT_EQ(roots, 1);
  return elements;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\n"), last = s.find_last_not_of(" \t\n");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

std::string dimensions_of(const Shape& shape) {
  std::string out;
  for (const std::size_t extent : shape) out += (out.empty() ? "" : " ") + std::to_string(extent);
  return out;
}

// The shape of the dataset an XDMF DataItem points at, read with the element
// type the item states (so a mismatch of type fails too).
Shape stated_type_shape(const H5File& f, const std::string& path, const Element& item) {
  const std::string type = item.attributes.at("NumberType") + item.attributes.at("Precision");
  if (type == "Float8") return f.read_dataset<double>(path).shape;
  if (type == "Int4") return f.read_dataset<std::int32_t>(path).shape;
  ADD_FAILURE() << "unexpected number type " << type << " for " << path;
  return {};
}

// Every HDF item of the XDMF file names file_name (no directory) and a dataset
// there with the stated type and dimensions; returns the paths it names.
std::set<std::string> check_hdf_items(const std::vector<Element>& elements, const fs::path& h5,
                                      const std::string& file_name) {
  const H5File f = H5File::open_read(h5.string());
  std::set<std::string> paths;
  for (const Element& e : elements) {
    if (e.name != "DataItem" || e.attributes.at("Format") != "HDF") continue;
    const std::string reference = trimmed(e.text);
    const std::size_t colon = reference.find(':');
    EXPECT_EQ(reference.substr(0, colon), file_name) << reference;
    const std::string path = reference.substr(colon + 1);
    EXPECT_TRUE(path.starts_with('/')) << reference;
    EXPECT_TRUE(f.has(path)) << path;
    if (f.has(path)) {
      EXPECT_EQ(dimensions_of(stated_type_shape(f, path, e)), e.attributes.at("Dimensions")) << path;
    }
    paths.insert(path);
  }
  return paths;
}

TEST(Snapshot, XdmfIsWellFormedAndDescribesTheHdf5File) {
  const TempFolder folder;
  const Simulation sim = hand_placed();
  const double t = 0.25;
  write_snapshot(folder.path() / "snap", sim, t);
  const std::string xml = read_text(folder.path() / "snap.xdmf");

  const std::vector<Element> elements = parse_xml(xml);
  ASSERT_FALSE(elements.empty());
  EXPECT_EQ(elements[0].name, "Xdmf");
  EXPECT_EQ(elements[0].attributes.at("Version"), "3.0");
  EXPECT_EQ(xml.find(folder.str()), std::string::npos) << "the XDMF file names a directory";

  std::map<std::string, const Element*> grids, attributes;
  const Element* time = nullptr;
  for (const Element& e : elements) {
    if (e.name == "Grid") grids[e.attributes.at("Name")] = &e;
    if (e.name == "Attribute") attributes[e.attributes.at("Name")] = &e;
    if (e.name == "Time") time = &e;
  }
  ASSERT_TRUE(grids.contains("spheres") && grids.contains("plate"));
  EXPECT_EQ(grids["snapshot"]->attributes.at("GridType"), "Collection");
  EXPECT_EQ(grids["snapshot"]->attributes.at("CollectionType"), "Spatial");
  ASSERT_NE(time, nullptr);
  EXPECT_EQ(std::stod(time->attributes.at("Value")), t);
  for (const auto& [name, type] : std::map<std::string, std::string>{
           {"diameter", "Scalar"}, {"speed", "Scalar"}, {"id", "Scalar"}, {"velocity", "Vector"}, {"spin", "Vector"}}) {
    ASSERT_TRUE(attributes.contains(name)) << name;
    EXPECT_EQ(attributes[name]->attributes.at("AttributeType"), type) << name;
    EXPECT_EQ(attributes[name]->attributes.at("Center"), "Node") << name;
  }
  EXPECT_NE(xml.find("TopologyType=\"Polyvertex\" NumberOfElements=\"3\""), std::string::npos);
  EXPECT_NE(xml.find("<DataItem Dimensions=\"3 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">snap.h5:/position<"),
            std::string::npos);
  EXPECT_NE(xml.find("TopologyType=\"Quadrilateral\" NumberOfElements=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("Format=\"XML\">0 1 2 3</DataItem>"), std::string::npos);

  const std::set<std::string> paths = check_hdf_items(elements, folder.path() / "snap.h5", "snap.h5");
  EXPECT_EQ(paths, (std::set<std::string>{"/vertices", "/position", "/diameter", "/speed", "/id", "/velocity",
                                          "/spin", "/plate/corners"}));
}

TEST(Snapshot, WritingTwiceReplacesBothFilesAndLeavesNoTemporaries) {
  const TempFolder folder;
  Simulation sim = hand_placed();
  const fs::path stem = folder.path() / "snap";
  write_snapshot(stem, sim, 0.25);
  sim.run_until(0.5);
  write_snapshot(stem, sim, 0.5);

  EXPECT_EQ(file_names_in(folder.path()), (std::set<std::string>{"snap.h5", "snap.xdmf"}));
  const H5File f = H5File::open_read(folder.str("snap.h5"));
  EXPECT_EQ(f.read_attribute<double>("/", "time"), 0.5);
  expect_spheres_at(f, sim, 0.5);
  const std::string xml = read_text(folder.path() / "snap.xdmf");
  EXPECT_NE(xml.find("<Time Value=\"0.5\"/>"), std::string::npos);
  EXPECT_EQ(xml.find("0.25"), std::string::npos);
}

TEST(Snapshot, PeriodicGasHasNoPlate) {
  const TempFolder folder;
  testing::Gas gas = testing::make_gas(3, 0.2, 1.0, 4);
  const Simulation sim(gas.scene, std::move(gas.particles));
  write_snapshot(folder.path() / "gas", sim, 0.0);

  const H5File f = H5File::open_read(folder.str("gas.h5"));
  expect_spheres_at(f, sim, 0.0);
  EXPECT_FALSE(f.has("plate"));
  EXPECT_FALSE(f.has_attribute("/", "plate_height"));
  const std::string xml = read_text(folder.path() / "gas.xdmf");
  EXPECT_EQ(xml.find("plate"), std::string::npos);
  const std::set<std::string> paths = check_hdf_items(parse_xml(xml), folder.path() / "gas.h5", "gas.h5");
  EXPECT_EQ(paths.size(), 7u);
}

TEST(Snapshot, RefusesAColonInTheFileName) {
  const TempFolder folder;
  const Simulation sim = hand_placed();
  EXPECT_THROW(write_snapshot(folder.path() / "a:b", sim, 0.25), std::invalid_argument);
  EXPECT_TRUE(file_names_in(folder.path()).empty());
}

}  // namespace
}  // namespace granular
