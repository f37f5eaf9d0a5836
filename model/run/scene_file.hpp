#pragma once
// Scene files: TOML in, a validated Scene out, and back (docs/scenes.md, "Scene files").
//
// Required keys (they define the scene): layer.particles or layer.depth (N, from
// which P = N L^2 phi / (pi/6)), layer.box, drive.gamma, drive.f_star,
// initial.seed, run.cycles. Every other key defaults to the paper's model and may
// be given to change it. An unknown table or key, a value of the wrong type, a
// missing required key or a value out of range is a SceneError that names the
// key (and the allowed range or keys).
#include <string>
#include <string_view>

#include "model/engine/scene.hpp"

namespace granular {

[[nodiscard]] Scene parse_scene(std::string_view toml_text, std::string_view source_name = "scene");
[[nodiscard]] Scene load_scene(const std::string& path);

// Every key with its value, in a fixed order: the canonical text of a scene.
// parse_scene(to_toml(s)) == s, and checkpoints store it to refuse a resume
// under a different scene.
[[nodiscard]] std::string to_toml(const Scene& scene);

}  // namespace granular
