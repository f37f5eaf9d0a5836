#include "model/run/scene_file.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

namespace granular {

namespace {

// The schema: every table and the keys it allows. Kept beside the reader so
// that a key added to one is added to the other.
const std::map<std::string, std::set<std::string>>& schema() {
  static const std::map<std::string, std::set<std::string>> tables = {
      {"layer", {"particles", "depth", "box", "diameter_spread", "mass_law"}},
      {"drive", {"gamma", "f_star"}},
      {"material", {"epsilon", "alpha", "v0", "mu", "beta0"}},
      {"regularisation", {"min_rebound_speed", "tc_duration"}},
      {"container", {"kind", "lid_height"}},
      {"initial", {"seed", "speed", "gap"}},
      {"run", {"cycles", "samples_per_cycle", "checkpoint_every", "checkpoint_minutes"}},
  };
  return tables;
}

std::string joined(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

class Reader {
 public:
  Reader(const toml::table& root, std::string_view source) : root_(root), source_(source) {}

  void check_known_keys() const {
    std::set<std::string> tables;
    for (const auto& [name, _] : schema()) tables.insert(name);
    for (const auto& [key, node] : root_) {
      const std::string table{key.str()};
      const auto found = schema().find(table);
      if (found == schema().end())
        fail(table, "is not a known table; known tables: " + joined(tables));
      if (!node.is_table()) fail(table, "must be a table");
      for (const auto& [sub, _] : *node.as_table())
        if (!found->second.contains(std::string(sub.str())))
          fail(table + "." + std::string(sub.str()), "is not a known key; keys of [" + table + "]: " +
                                                         joined(found->second));
    }
  }

  [[nodiscard]] bool has(const std::string& table, const std::string& key) const {
    const auto* t = root_[table].as_table();
    return t && t->contains(key);
  }

  double number(const std::string& table, const std::string& key, double fallback, bool required = false) const {
    if (!has(table, key)) {
      if (required) fail(table + "." + key, "is required");
      return fallback;
    }
    const auto node = root_[table][key];
    if (auto v = node.value_exact<double>()) return *v;
    if (auto v = node.value_exact<std::int64_t>()) return static_cast<double>(*v);
    fail(table + "." + key, "must be a number");
  }

  std::int64_t integer(const std::string& table, const std::string& key, std::int64_t fallback,
                       bool required = false) const {
    if (!has(table, key)) {
      if (required) fail(table + "." + key, "is required");
      return fallback;
    }
    if (auto v = root_[table][key].value_exact<std::int64_t>()) return *v;
    fail(table + "." + key, "must be an integer");
  }

  std::string text(const std::string& table, const std::string& key, const std::string& fallback) const {
    if (!has(table, key)) return fallback;
    if (auto v = root_[table][key].value_exact<std::string>()) return *v;
    fail(table + "." + key, "must be a string");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw SceneError(std::string(source_) + ": scene key '" + key + "' " + what);
  }

 private:
  const toml::table& root_;
  std::string_view source_;
};

}  // namespace

Scene parse_scene(std::string_view text, std::string_view source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw SceneError(msg.str());
  }
  const Reader in(root, source);
  in.check_known_keys();

  Scene s;
  const double box = in.number("layer", "box", s.box, true);
  s.box = box;
  if (in.has("layer", "particles") == in.has("layer", "depth"))
    in.fail("layer.particles", "or layer.depth is required, and only one of them");
  if (in.has("layer", "particles")) {
    s.particles = in.integer("layer", "particles", s.particles);
  } else {
    const double depth = in.number("layer", "depth", 0.0);
    if (!(depth > 0.0 && depth <= 1e3)) in.fail("layer.depth", "is out of range: allowed (0, 1000]");
    s.particles = Scene::particles_for_depth(depth, box);
    if (s.particles < 1) {
      std::ostringstream least;
      least.precision(6);
      least << "= " << depth << " gives no sphere in this layer.box (P rounds to 0): allowed at least "
            << 0.5 * (pi / 6.0) / (box * box * packing_fraction) << " (half a sphere) at layer.box = " << box;
      in.fail("layer.depth", least.str());
    }
  }
  s.diameter_spread = in.number("layer", "diameter_spread", s.diameter_spread);
  const std::string law = in.text("layer", "mass_law", "equal");
  if (law == "equal") s.mass_law = MassLaw::equal;
  else if (law == "volume") s.mass_law = MassLaw::volume;
  else in.fail("layer.mass_law", "= \"" + law + "\" is not allowed: \"equal\" or \"volume\"");

  s.gamma = in.number("drive", "gamma", s.gamma, true);
  s.f_star = in.number("drive", "f_star", s.f_star, true);

  s.contact.restitution.epsilon = in.number("material", "epsilon", s.contact.restitution.epsilon);
  s.contact.restitution.alpha = in.number("material", "alpha", s.contact.restitution.alpha);
  s.contact.restitution.v0 = in.number("material", "v0", s.contact.restitution.v0);
  s.contact.mu = in.number("material", "mu", s.contact.mu);
  s.contact.beta0 = in.number("material", "beta0", s.contact.beta0);

  s.contact.min_rebound_speed = in.number("regularisation", "min_rebound_speed", s.contact.min_rebound_speed);
  s.tc_duration = in.number("regularisation", "tc_duration", s.tc_duration);

  const std::string kind = in.text("container", "kind", "vibrated_box");
  if (kind == "vibrated_box") s.container = Container::vibrated_box;
  else if (kind == "periodic_gas") s.container = Container::periodic_gas;
  else in.fail("container.kind", "= \"" + kind + "\" is not allowed: \"vibrated_box\" or \"periodic_gas\"");
  if (in.has("container", "lid_height")) s.lid_height = in.number("container", "lid_height", 0.0);

  const std::int64_t seed = in.integer("initial", "seed", 0, true);
  if (seed < 0) in.fail("initial.seed", "is out of range: allowed [0, 9223372036854775807]");
  s.seed = static_cast<std::uint64_t>(seed);
  s.initial_speed = in.number("initial", "speed", s.initial_speed);
  s.initial_gap = in.number("initial", "gap", s.initial_gap);

  s.cycles = in.integer("run", "cycles", s.cycles, true);
  s.samples_per_cycle = in.integer("run", "samples_per_cycle", s.samples_per_cycle);
  s.checkpoint_every = in.integer("run", "checkpoint_every", s.checkpoint_every);
  s.checkpoint_minutes = in.number("run", "checkpoint_minutes", s.checkpoint_minutes);

  try {
    s.validate();
  } catch (const SceneError& e) {
    throw SceneError(std::string(source) + ": " + e.what());
  }
  return s;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError("cannot read scene file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

std::string to_toml(const Scene& s) {
  std::ostringstream out;
  out.precision(17);
  out << "[layer]\nparticles = " << s.particles << "\nbox = " << s.box << "\ndiameter_spread = " << s.diameter_spread
      << "\nmass_law = \"" << (s.mass_law == MassLaw::equal ? "equal" : "volume") << "\"\n\n"
      << "[drive]\ngamma = " << s.gamma << "\nf_star = " << s.f_star << "\n\n"
      << "[material]\nepsilon = " << s.contact.restitution.epsilon << "\nalpha = " << s.contact.restitution.alpha
      << "\nv0 = " << s.contact.restitution.v0 << "\nmu = " << s.contact.mu << "\nbeta0 = " << s.contact.beta0
      << "\n\n"
      << "[regularisation]\nmin_rebound_speed = " << s.contact.min_rebound_speed
      << "\ntc_duration = " << s.tc_duration << "\n\n";
  out << "[container]\nkind = \"" << (s.container == Container::vibrated_box ? "vibrated_box" : "periodic_gas")
      << "\"\n";
  if (s.lid_height) out << "lid_height = " << *s.lid_height << "\n";
  out << "\n";
  out << "[initial]\nseed = " << s.seed << "\nspeed = " << s.initial_speed << "\ngap = " << s.initial_gap << "\n\n"
      << "[run]\ncycles = " << s.cycles << "\nsamples_per_cycle = " << s.samples_per_cycle
      << "\ncheckpoint_every = " << s.checkpoint_every << "\ncheckpoint_minutes = " << s.checkpoint_minutes << "\n";
  return out.str();
}

}  // namespace granular
