#include "model/run/ramps.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace granular {

namespace {

std::size_t top_of(const std::vector<RampStep>& steps) {
  std::size_t top = 0;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (steps[k].gamma > steps[top].gamma) top = k;
  return top;
}

// The first step of the leg whose test becomes `to` after a step where it was not.
Onset crossing(std::span<const RampStep> leg, const StepTest& has, bool to) {
  for (std::size_t k = 1; k < leg.size(); ++k)
    if (has(leg[k]) == to && has(leg[k - 1]) != to)
      return {.at = 0.5 * (leg[k].gamma + leg[k - 1].gamma),
              .half_width = 0.5 * std::abs(leg[k].gamma - leg[k - 1].gamma)};
  return {};
}

}  // namespace

std::span<const RampStep> Ramp::up() const {
  return steps.empty() ? std::span<const RampStep>() : std::span<const RampStep>(steps).first(top_of(steps) + 1);
}

std::span<const RampStep> Ramp::down() const {
  return steps.empty() ? std::span<const RampStep>() : std::span<const RampStep>(steps).subspan(top_of(steps));
}

std::string ramp_of(const std::string& point) { return point.substr(0, point.find("_step")); }

bool patterned(const std::string& pattern) {
  return pattern == "stripes" || pattern == "squares" || pattern == "hexagons";
}

bool Ramp::up_complete() const {
  if (planned.empty()) return false;
  const auto top = static_cast<std::size_t>(std::max_element(planned.begin(), planned.end()) - planned.begin());
  return steps.size() > top;
}

std::vector<Ramp> read_ramps(const Sweep& sweep, const CsvTable& summary) {
  std::map<std::string, std::size_t> row_of;
  for (std::size_t r = 0; r < summary.rows(); ++r) row_of[summary.cell(r, "point")] = r;
  std::vector<Ramp> ramps;
  std::map<std::string, std::size_t> index_of;  // a ramp's place in ramps
  std::map<std::string, bool> stopped;           // a ramp past a step not recorded
  for (const SweepPoint& pt : sweep.points) {
    const std::string name = ramp_of(pt.name);
    const auto [at, first] = index_of.try_emplace(name, ramps.size());
    if (first) ramps.emplace_back();
    Ramp& ramp = ramps[at->second];
    if (first) ramp.name = name, ramp.f_star = pt.scene.f_star, ramp.depth = pt.scene.depth();
    ramp.planned.push_back(pt.scene.gamma);
    const auto row = row_of.find(pt.name);
    if (stopped[name] || row == row_of.end() || !point_recorded(sweep, pt)) {
      stopped[name] = true;
      continue;
    }
    const std::size_t r = row->second;
    ramp.steps.push_back({summary.number(r, "gamma"), summary.cell(r, "pattern"), summary.cell(r, "period"),
                          summary.cell(r, "settled") == "yes", pt.name});
    ramp.core_hours += summary.number(r, "core_hours");
  }
  return ramps;
}

Onset onset_going_up(const Ramp& ramp, const StepTest& has) {
  const std::span<const RampStep> up = ramp.up();
  if (up.empty()) return {};
  if (has(up.front())) return {.below = up.front().gamma};
  Onset onset = crossing(up, has, true);
  if (!onset.found() && ramp.up_complete()) onset.above = up.back().gamma;
  return onset;
}

Onset onset_coming_down(const Ramp& ramp, const StepTest& has) {
  const std::span<const RampStep> down = ramp.down();
  if (!ramp.up_complete() || !has(down.front())) return {};
  Onset onset = crossing(down, has, false);
  if (!onset.found() && ramp.complete()) onset.below = down.back().gamma;
  return onset;
}

std::optional<bool> hysteretic(const Ramp& ramp, const StepTest& has) {
  const Onset up = onset_going_up(ramp, has), down = onset_coming_down(ramp, has);
  if (!up.found()) return std::nullopt;
  // Going up the state was absent at `without` and present from `with`; the
  // legs' steps need not be the same, so a Gamma between the two says nothing.
  const double without = up.at - up.half_width, with = up.at + up.half_width;
  if (down.found()) {
    const double last_with = down.at + down.half_width;  // coming down
    if (last_with <= without) return true;
    if (last_with >= with) return false;
    return std::nullopt;
  }
  // No step down has lost the state yet: it lasts below its onset once a step at or below `without` has it.
  if (ramp.up_complete() && has(ramp.down().front()) && ramp.steps.back().gamma <= without) return true;
  return std::nullopt;
}

OnsetVerdict judge_onset(const Ramp& ramp, const Onset& onset, double paper, double tolerance) {
  if (ramp.steps.empty()) return {"not run", "not yet decided"};
  if (onset.found()) {
    const double off = std::abs(onset.at - paper);
    return {number_or_empty(onset.at), off <= tolerance                       ? "agrees"
                                       : off - onset.half_width > tolerance ? "differs"
                                                                            : "not yet decided"};
  }
  if (!std::isnan(onset.above))
    return {"above " + fixed(onset.above, 1), onset.above > paper + tolerance ? "differs" : "not yet decided"};
  if (!std::isnan(onset.below))
    return {"below " + fixed(onset.below, 1), onset.below < paper - tolerance ? "differs" : "not yet decided"};
  return {"not crossed yet", "not yet decided"};
}

}  // namespace granular
