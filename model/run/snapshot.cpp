#include "model/run/snapshot.hpp"

#include <algorithm>
#include <charconv>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/engine/units.hpp"
#include "model/io/atomic_file.hpp"
#include "model/io/hdf5_file.hpp"

namespace granular {

namespace {

// The shortest text that reads back as the same double.
std::string exact(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return {buffer, end};
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// The XDMF description of a snapshot of P spheres in the HDF5 file h5_name.
std::string xdmf(const std::string& h5_name, std::size_t particles, double t, bool plate) {
  const std::string P = std::to_string(particles);
  const std::string file = xml_escaped(h5_name);
  const auto item = [&](const std::string& dimensions, const std::string& path, bool integer = false) {
    return "<DataItem Dimensions=\"" + dimensions + "\" NumberType=\"" + (integer ? "Int" : "Float") +
           "\" Precision=\"" + (integer ? "4" : "8") + "\" Format=\"HDF\">" + file + ":" + path + "</DataItem>";
  };
  const auto attribute = [&](const std::string& name, const std::string& type, const std::string& item_text) {
    return "        <Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"Node\">\n          " +
           item_text + "\n        </Attribute>\n";
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"snapshot\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
    << "      <Time Value=\"" << exact(t) << "\"/>\n"
    << "      <Grid Name=\"spheres\" GridType=\"Uniform\">\n"
    << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << P << "\" NodesPerElement=\"1\">\n"
    << "          " << item(P, "/vertices", true) << "\n"
    << "        </Topology>\n"
    << "        <Geometry GeometryType=\"XYZ\">\n"
    << "          " << item(P + " 3", "/position") << "\n"
    << "        </Geometry>\n"
    << attribute("diameter", "Scalar", item(P, "/diameter")) << attribute("speed", "Scalar", item(P, "/speed"))
    << attribute("id", "Scalar", item(P, "/id", true)) << attribute("velocity", "Vector", item(P + " 3", "/velocity"))
    << attribute("spin", "Vector", item(P + " 3", "/spin")) << "      </Grid>\n";
  if (plate)
    x << "      <Grid Name=\"plate\" GridType=\"Uniform\">\n"
      << "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"1\">\n"
      << "          <DataItem Dimensions=\"1 4\" NumberType=\"Int\" Precision=\"4\" Format=\"XML\">0 1 2 3</DataItem>\n"
      << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          " << item("4 3", "/plate/corners") << "\n"
      << "        </Geometry>\n"
      << "      </Grid>\n";
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

}  // namespace

void write_snapshot(const std::filesystem::path& stem, const Simulation& sim, double t) {
  std::filesystem::path h5_path = stem, xdmf_path = stem;
  h5_path += ".h5";
  xdmf_path += ".xdmf";
  const std::string h5_name = h5_path.filename().string();
  if (h5_name.find(':') != std::string::npos)
    throw std::invalid_argument("snapshot '" + stem.string() + "': a ':' in the file name cannot be named in XDMF");

  const Particles& ps = sim.particles();
  const std::size_t n = ps.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ps[a].id < ps[b].id; });

  const std::vector<Vec3> r = sim.positions_at(t), v = sim.velocities_at(t);
  std::vector<double> position, velocity, spin, diameter, speed;
  std::vector<std::int32_t> id, vertices;
  for (std::vector<double>* a : {&position, &velocity, &spin}) a->reserve(3 * n);
  for (const std::size_t i : order) {
    for (int k = 0; k < 3; ++k) {
      position.push_back(r[i][k]);
      velocity.push_back(v[i][k]);
      spin.push_back(ps[i].spin[k]);
    }
    diameter.push_back(2.0 * ps[i].radius);
    speed.push_back(v[i].norm());
    id.push_back(ps[i].id);
    vertices.push_back(static_cast<std::int32_t>(vertices.size()));
  }

  const bool plate = sim.scene().container == Container::vibrated_box;
  const double L = sim.scene().box, h = sim.drive().height(t);
  write_atomically(h5_path, [&](const std::filesystem::path& tmp) {
    H5File f = H5File::create(tmp.string());
    f.write_dataset<double>("position", position, {n, 3}, {.unit = unit::length});
    f.write_dataset<double>("velocity", velocity, {n, 3}, {.unit = unit::velocity});
    f.write_dataset<double>("spin", spin, {n, 3}, {.unit = unit::spin});
    f.write_dataset<double>("diameter", diameter, {n}, {.unit = unit::length});
    f.write_dataset<double>("speed", speed, {n}, {.unit = unit::velocity});
    f.write_dataset<std::int32_t>("id", id, {n}, {.unit = unit::one});
    f.write_dataset<std::int32_t>("vertices", vertices, {n}, {.unit = unit::one});
    f.set_attribute("/", "time", t);
    f.set_attribute("/", "box", L);
    f.set_attribute("/", "particles", static_cast<std::int64_t>(n));
    if (plate) {
      const std::vector<double> corners = {0.0, 0.0, h, L, 0.0, h, L, L, h, 0.0, L, h};
      f.write_dataset<double>("plate/corners", corners, {4, 3}, {.unit = unit::length});
      f.set_attribute("/", "plate_height", h);
      f.set_attribute("/", "plate_velocity", sim.drive().velocity(t));
    }
    f.close();
  });
  write_text_atomically(xdmf_path, xdmf(h5_name, n, t, plate));
}

}  // namespace granular
