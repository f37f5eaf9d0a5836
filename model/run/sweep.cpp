#include "model/run/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "model/io/atomic_file.hpp"
#include "model/io/csv_table.hpp"
#include "model/io/provenance.hpp"
#include "model/run/continuation.hpp"
#include "model/run/scene_file.hpp"

namespace granular {

namespace {

// Keys with a column of their own in every row (not repeated as varied columns).
const std::set<std::string> kStandardKeys = {"drive.gamma", "drive.f_star", "layer.depth", "layer.particles",
                                             "layer.box", "initial.seed"};

std::string value_text(const toml::node& node) {
  if (const auto* d = node.as_floating_point()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", d->get());
    return text;
  }
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  throw std::runtime_error("a swept value must be a number, a string or a boolean");
}

std::pair<std::string, std::string> split_key(const std::string& key, const std::string& where) {
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() || key.find('.', dot + 1) != std::string::npos)
    throw std::runtime_error(where + ": '" + key + "' is not a scene key of the form table.key");
  return {key.substr(0, dot), key.substr(dot + 1)};
}

// Sets table.key on a scene's TOML; layer.depth and layer.particles replace each other.
void set_key(toml::table& scene, const std::string& key, const toml::node& value, const std::string& where) {
  const auto [table, name] = split_key(key, where);
  if (!scene.contains(table)) scene.insert(table, toml::table{});
  toml::table* t = scene[table].as_table();
  if (!t) throw std::runtime_error(where + ": [" + table + "] of the base scene is not a table");
  if (table == "layer" && name == "depth") t->erase("particles");
  if (table == "layer" && name == "particles") t->erase("depth");
  t->insert_or_assign(name, value);
}

struct Group {
  std::vector<std::pair<std::string, std::vector<const toml::node*>>> lists;  // key -> values
  std::vector<std::int64_t> seeds{1};
};

Group read_group(const toml::table& t, const std::string& where) {
  Group g;
  for (const auto& [k, node] : t) {
    const std::string key{k.str()};
    if (key == "seeds") {
      const toml::array* a = node.as_array();
      if (!a || a->empty()) throw std::runtime_error(where + ": seeds must be a list of integers");
      g.seeds.clear();
      for (const toml::node& s : *a) {
        const auto v = s.value<std::int64_t>();
        if (!v || *v < 0) throw std::runtime_error(where + ": seeds must be a list of integers >= 0");
        g.seeds.push_back(*v);
      }
      continue;
    }
    split_key(key, where);
    std::vector<const toml::node*> values;
    if (const toml::array* a = node.as_array()) {
      if (a->empty()) throw std::runtime_error(where + ": '" + key + "' has no values");
      for (const toml::node& v : *a) values.push_back(&v);
    } else {
      values.push_back(&node);
    }
    g.lists.emplace_back(key, std::move(values));
  }
  return g;
}

// Every combination of a group's lists, the last key varying fastest.
std::vector<std::vector<std::pair<std::string, const toml::node*>>> product(const Group& g) {
  std::vector<std::vector<std::pair<std::string, const toml::node*>>> out;
  std::vector<std::size_t> at(g.lists.size(), 0);
  for (bool more = true; more;) {
    auto& c = out.emplace_back();
    for (std::size_t k = 0; k < g.lists.size(); ++k) c.emplace_back(g.lists[k].first, g.lists[k].second[at[k]]);
    more = false;
    for (std::size_t k = g.lists.size(); k-- > 0;) {
      if (++at[k] < g.lists[k].second.size()) {
        more = true;
        break;
      }
      at[k] = 0;
    }
  }
  return out;
}

std::string leaf(const std::string& key) { return key.substr(key.find('.') + 1); }

const toml::table& table_at(const toml::table& root, const std::string& name, const std::string& where) {
  const toml::table* t = root[name].as_table();
  if (!t) throw std::runtime_error(where + ": [" + name + "] is missing or not a table");
  return *t;
}

// The value of a scene key, as the canonical scene text gives it.
std::string scene_value(const Scene& scene, const std::string& key) {
  const toml::table t = toml::parse(to_toml(scene));
  const auto [table, name] = split_key(key, "scene");
  const toml::node* n = t[table][name].node();
  return n ? value_text(*n) : "";
}

// The scene of a point: the base with the point's keys set, validated.
Scene point_scene(const toml::table& base, const std::vector<std::pair<std::string, const toml::node*>>& keys,
                  std::int64_t seed, const std::string& path, const std::string& name, const std::string& where) {
  toml::table scene = base;
  for (const auto& [key, value] : keys) set_key(scene, key, *value, where);
  set_key(scene, "initial.seed", toml::value<std::int64_t>(seed), where);
  std::ostringstream text;
  text << scene;
  return parse_scene(text.str(), path + ", point " + name);
}

std::string two_digits(std::size_t k) { return (k < 10 ? "0" : "") + std::to_string(k); }

}  // namespace

Sweep load_sweep(const std::string& path, const std::string& preset, const std::string& root) {
  toml::table file;
  try {
    file = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error("sweep file '" + path + "': " + std::string(e.description()));
  }
  Sweep s;
  s.source = path;
  s.preset = preset;
  const toml::table& head = table_at(file, "sweep", path);
  s.claim = head["claim"].value_or(std::string{});
  const std::string base = head["base"].value_or(std::string{});
  if (s.claim.empty() || base.empty()) throw std::runtime_error(path + ": [sweep] needs claim and base");
  s.root = root;
  s.out_dir = root + (preset == "paper" ? "" : "/" + preset) + "/" + s.claim;

  const toml::table* presets = file["preset"].as_table();
  const toml::table* p = presets ? (*presets)[preset].as_table() : nullptr;
  if (!p) {
    std::string known;
    if (presets)
      for (const auto& [k, _] : *presets) known += (known.empty() ? "" : ", ") + std::string(k.str());
    throw std::runtime_error(path + ": no preset '" + preset + "' (presets: " + known + ")");
  }
  s.settle.window = (*p)["settle_window"].value_or(s.settle.window);
  s.settle.min_cycles = (*p)["settle_min_cycles"].value_or(s.settle.min_cycles);
  if (s.settle.window < 1 || s.settle.min_cycles < 2 * s.settle.window)
    throw std::runtime_error(path + ": preset " + preset + ": settle_window must be >= 1 and settle_min_cycles >= 2 "
                             "settle_window (the rule compares two windows)");

  toml::table base_scene;
  try {
    base_scene = toml::parse_file(base);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + ": base scene '" + base + "': " + std::string(e.description()));
  }
  if (const toml::table* set = (*p)["set"].as_table())
    for (const auto& [k, v] : *set) set_key(base_scene, std::string(k.str()), v, path + ": preset " + preset);

  const toml::array* groups = (*p)["points"].as_array();
  if (!groups) groups = file["points"].as_array();
  const toml::array* ramps = (*p)["ramps"].as_array();
  if (!ramps) ramps = file["ramps"].as_array();
  if ((!groups || groups->empty()) && (!ramps || ramps->empty()))
    throw std::runtime_error(path + ": no [[points]] and no [[ramps]]");
  // Columns of their own for the varied keys that the standard columns do not show.
  const auto note_varied = [&s](const std::string& key) {
    if (!kStandardKeys.contains(key) && std::find(s.varied_keys.begin(), s.varied_keys.end(), key) == s.varied_keys.end())
      s.varied_keys.push_back(key);
  };
  std::set<std::string> names;
  for (std::size_t gi = 0; groups && gi < groups->size(); ++gi) {
    const std::string where = path + ": points group " + std::to_string(gi + 1);
    const toml::table* gt = (*groups)[gi].as_table();
    if (!gt) throw std::runtime_error(where + " is not a table");
    const Group g = read_group(*gt, where);
    for (const auto& [key, _] : g.lists) note_varied(key);
    // The cartesian product, the last key varying fastest, then the seeds.
    for (const auto& combination : product(g)) {
      for (const std::int64_t seed : g.seeds) {
        SweepPoint pt;
        pt.group = static_cast<int>(gi);
        for (const auto& [key, value] : combination) {
          pt.values.emplace_back(key, value_text(*value));
          pt.name += leaf(key) + value_text(*value) + "_";
        }
        pt.name += "seed" + std::to_string(seed);
        if (!names.insert(pt.name).second) throw std::runtime_error(where + ": the point " + pt.name + " appears twice");
        pt.scene = point_scene(base_scene, combination, seed, path, pt.name, where);
        s.points.push_back(std::move(pt));
      }
    }
  }
  // Ramps: per combination and seed, the steps in order.
  for (std::size_t ri = 0; ramps && ri < ramps->size(); ++ri) {
    const std::string where = path + ": ramp " + std::to_string(ri + 1);
    const toml::table* rt = ramps->at(ri).as_table();
    if (!rt) throw std::runtime_error(where + " is not a table");
    toml::table lists = *rt;
    const std::string key = lists["ramp"].value_or(std::string{});
    const toml::array* values = lists["values"].as_array();
    if (key.empty() || !values || values->empty())
      throw std::runtime_error(where + ": needs ramp (a scene key) and values (a list)");
    split_key(key, where);
    note_varied(key);
    const std::string label = lists["name"].value_or(std::string{});  // tells two ramps of one point apart
    lists.erase("name");
    lists.erase("ramp");
    const toml::array steps = *values;
    lists.erase("values");
    const Group g = read_group(lists, where);
    for (const auto& [k, _] : g.lists) note_varied(k);
    for (auto combination : product(g)) {
      for (const std::int64_t seed : g.seeds) {
        std::string stem = label.empty() ? "" : label + "_";
        for (const auto& [k, value] : combination) stem += leaf(k) + value_text(*value) + "_";
        stem += "seed" + std::to_string(seed);
        std::string previous;
        for (std::size_t k = 0; k < steps.size(); ++k) {
          SweepPoint pt;
          auto keys = combination;
          keys.emplace_back(key, &steps[k]);
          for (const auto& [kk, value] : keys) pt.values.emplace_back(kk, value_text(*value));
          pt.name = stem + "_step" + two_digits(k) + "_" + leaf(key) + value_text(steps[k]);
          if (!names.insert(pt.name).second)
            throw std::runtime_error(where + ": the point " + pt.name + " appears twice");
          pt.scene = point_scene(base_scene, keys, seed, path, pt.name, where);
          pt.continues_from = previous;
          previous = pt.name;
          s.points.push_back(std::move(pt));
        }
      }
    }
  }
  return s;
}

Sweep load_sibling_sweep(const Sweep& sweep, const std::string& claim) {
  const std::filesystem::path file = std::filesystem::path(sweep.source).parent_path() / (claim + ".toml");
  return load_sweep(file.string(), sweep.preset, sweep.root);
}

std::size_t find_point(const Sweep& sweep, const std::string& name_or_index) {
  for (std::size_t k = 0; k < sweep.points.size(); ++k)
    if (sweep.points[k].name == name_or_index) return k;
  if (!name_or_index.empty() && name_or_index.find_first_not_of("0123456789") == std::string::npos) {
    const auto k = std::stoull(name_or_index);
    if (k < sweep.points.size()) return k;
  }
  throw std::runtime_error("sweep " + sweep.claim + " (" + sweep.source + ") has no point '" + name_or_index +
                           "': give a name from `list` or an index 0 .. " + std::to_string(sweep.points.size() - 1));
}

PointPaths point_paths(const std::string& out_dir, const std::string& name) {
  const std::string stem = out_dir + "/points/" + name;
  return {out_dir + "/runs/" + name, stem + ".row.csv", stem + ".states.csv", stem + ".h5", stem + ".trace.csv",
          stem + ".provenance"};
}

PointPaths point_paths(const Sweep& sweep, const SweepPoint& point) { return point_paths(sweep.out_dir, point.name); }

bool point_recorded(const Sweep& sweep, const SweepPoint& point) {
  const std::string row = point_paths(sweep, point).row;
  if (!std::filesystem::exists(row)) return false;
  const CsvTable t = CsvTable::read(row);
  // The cap is the sweep's, not the row's: a point run to a cap that has since been raised goes on.
  return t.rows() == 1 &&
         (t.cell(0, "settled") == "yes" || t.number(0, "cycles") >= static_cast<double>(point.scene.cycles));
}

int run_sweep_point(const Sweep& sweep, std::size_t index, bool simulate, const std::string& command) {
  const SweepPoint& pt = sweep.points.at(index);
  const PointPaths paths = point_paths(sweep, pt);
  std::filesystem::create_directories(sweep.out_dir + "/points");
  if (!pt.continues_from.empty() && simulate && !std::filesystem::exists(checkpoint_path(paths.folder))) {
    const SweepPoint& before = sweep.points.at(find_point(sweep, pt.continues_from));
    if (!point_recorded(sweep, before))
      throw std::runtime_error("ramp step " + pt.name + " begins from the final state of " + before.name +
                               ", which is not recorded yet: run that step first");
    std::filesystem::create_directories(paths.folder);
    const FolderLock lock(paths.folder);  // released before run_point takes it
    write_continuation(checkpoint_path(point_paths(sweep, before).folder), pt.scene, checkpoint_path(paths.folder),
                       [&](H5File& f) { open_layer_record(pt.scene, "", false).write(f); });
    append_provenance(paths.provenance, "continued from the final state of " + before.name);
  }
  const PointPlan plan{.name = sweep.claim + " " + pt.name,
                       .scene = pt.scene,
                       .folder = paths.folder,
                       .settle = sweep.settle,
                       .provenance = paths.provenance,
                       .command = command,
                       .row = paths.row};
  const PointRun run = run_point(plan, simulate);
  const Scene& scene = pt.scene;
  const std::vector<CycleState> states = cycle_states(run.record, scene.particles);
  write_text_atomically(paths.states, cycle_states_csv(states));
  write_text_atomically(paths.trace, layer_trace_csv(scene, run.record, kLayerTraceCycles));
  const WindowSummary& w = run.verdict.last;
  const std::int64_t phase = states.empty() ? 0 : strongest_phase(run.record, w.first_cycle, w.cycles);
  write_fields_at_phase(paths.fields, pt.name, scene, run.record, phase);
  const WavePeriod waves = wave_period(run.record, phase);
  const double spread = window_wavelength_spread(states, w);
  const double cycles = static_cast<double>(states.size());
  const double wall = run.run.wall_seconds;
  const double H = scene.depth();

  CsvRow row;
  row.add("point", pt.name).add("gamma", scene.gamma).add("f_star", scene.f_star).add("depth", H)
      .add("particles", scene.particles).add("box", scene.box);
  for (const std::string& key : sweep.varied_keys) row.add(key, scene_value(scene, key));
  row.add("seed", static_cast<std::int64_t>(scene.seed)).add("cycles", static_cast<std::int64_t>(states.size()))
      .add("cap", scene.cycles).add("settled", run.verdict.settled ? "yes" : "no")
      .add("settle_reason", run.verdict.reason).add("settle_window", sweep.settle.window)
      .add("pattern", std::string(to_string(w.pattern_class))).add("class_share", w.class_share)
      .add("period", std::string(to_string(waves.period)))
      .add("layer_flight_period", std::string(to_string(w.layer_flight)))
      .add("lambda", w.wavelength).add("lambda_spread", spread).add("lambda_star", w.wavelength / H)
      .add("lambda_star_spread", spread / H).add("lambda_over_box", w.wavelength / scene.box)
      .add("q2", w.q2).add("q4", w.q4).add("q6", w.q6).add("contrast", w.contrast)
      .add("peak_fraction", w.peak_fraction).add("strongest_phase", phase)
      .add("collisions_per_particle_per_cycle", w.contacts_per_particle_per_cycle).add("wall_s", wall)
      .add("wall_s_per_cycle", cycles > 0 ? wall / cycles : 0.0).add("core_hours", wall / 3600.0)
      .add("cpu_hours", run.run.cpu_seconds / 3600.0)
      .add("deepest_overlap", run.diagnostics.deepest_overlap)
      .add("floor_kicks", static_cast<std::int64_t>(run.diagnostics.floor_kicks))
      .add("floor_energy", run.diagnostics.floor_energy)
      .add("collision_loss", run.diagnostics.collision_loss)
      .add("tc_elastic", static_cast<std::int64_t>(run.diagnostics.tc_elastic))
      .add("commit", build_commit()).add("machine", machine_class());
  write_text_atomically(paths.row, row.header() + "\n" + row.line() + "\n");
  std::printf("%s %s: %s after %zu cycles (%s)\n", sweep.claim.c_str(), pt.name.c_str(),
              run.verdict.settled ? "settled" : "not settled", states.size(), run.verdict.reason.c_str());
  return run.status == RunStatus::interrupted ? 130 : 0;
}

std::vector<std::string> write_sweep_summary(const Sweep& sweep) {
  std::vector<std::string> header, missing;
  std::vector<CsvTable> rows;
  for (const SweepPoint& pt : sweep.points) {
    const std::string path = point_paths(sweep, pt).row;
    if (!std::filesystem::exists(path)) {
      missing.push_back(pt.name);
      continue;
    }
    rows.push_back(CsvTable::read(path));
    // The first row's columns, then any a later row adds (a column new since the first ran).
    for (const std::string& column : rows.back().header())
      if (std::find(header.begin(), header.end(), column) == header.end()) header.push_back(column);
  }
  std::string body;
  for (const CsvTable& row : rows) {
    for (std::size_t k = 0; k < header.size(); ++k) {
      const std::string cell = row.has(header[k]) ? row.cell(0, header[k]) : "";
      body += (k ? "," : "") + (cell.find(',') != std::string::npos ? '"' + cell + '"' : cell);
    }
    body += "\n";
  }
  std::string text = "# sweep " + sweep.claim + ", preset " + sweep.preset + ", from " + sweep.source +
                     "; one row per point (points/NAME.row.csv)\n"
                     "# units: box, depth, lambda, lambda_spread, deepest_overlap in D; gamma, f_star, lambda_star, "
                     "lambda_over_box, q2, q4, q6 dimensionless; contrast in D; wall_s, wall_s_per_cycle in s; "
                     "core_hours (wall) and cpu_hours (the process's CPU time) in h; floor_energy, collision_loss in m g D; lambda_spread is the standard "
                     "deviation of the per-cycle wavelength over the last settle window\n";
  if (header.empty()) header = {"point"};  // none recorded yet: a table with no rows
  for (std::size_t k = 0; k < header.size(); ++k) text += (k ? "," : "") + header[k];
  text += "\n" + body;
  std::filesystem::create_directories(sweep.out_dir);
  write_text_atomically(sweep.out_dir + "/summary.csv", text);
  return missing;
}

}  // namespace granular
