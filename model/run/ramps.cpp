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
  std::map<std::string, std::vector<double>> planned;
  std::map<std::string, const SweepPoint*> by_name;
  for (const SweepPoint& pt : sweep.points) {
    planned[ramp_of(pt.name)].push_back(pt.scene.gamma);
    by_name[pt.name] = &pt;
  }
  std::vector<Ramp> ramps;
  std::map<std::string, bool> stopped;  // a ramp past a step not recorded
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    const std::string point = summary.cell(r, "point");
    const std::string name = ramp_of(point);
    const auto pt = by_name.find(point);
    if (stopped[name] || pt == by_name.end() || !point_recorded(sweep, *pt->second)) {
      stopped[name] = true;
      continue;
    }
    auto it = std::find_if(ramps.begin(), ramps.end(), [&](const Ramp& x) { return x.name == name; });
    if (it == ramps.end()) {
      Ramp ramp;
      ramp.name = name;
      ramp.f_star = summary.number(r, "f_star");
      ramp.depth = summary.number(r, "depth");
      ramp.planned = planned[name];
      ramps.push_back(std::move(ramp));
      it = ramps.end() - 1;
    }
    it->steps.push_back({summary.number(r, "gamma"), summary.cell(r, "pattern"), summary.cell(r, "period"),
                         summary.cell(r, "settled") == "yes", summary.cell(r, "point")});
    it->core_hours += summary.number(r, "core_hours");
  }
  return ramps;
}

Onset onset_going_up(const Ramp& ramp, const StepTest& has) {
  const std::span<const RampStep> up = ramp.up();
  Onset onset = crossing(up, has, true);
  if (onset.found() || !ramp.up_complete() || up.empty()) return onset;
  if (std::none_of(up.begin(), up.end(), has)) onset.above = up.back().gamma;
  else if (std::all_of(up.begin(), up.end(), has)) onset.below = up.front().gamma;
  return onset;
}

Onset onset_coming_down(const Ramp& ramp, const StepTest& has) { return crossing(ramp.down(), has, false); }

OnsetVerdict judge_onset(const Onset& onset, double paper, double tolerance) {
  if (onset.found())
    return {number_or_empty(onset.at), std::abs(onset.at - paper) <= tolerance ? "agrees" : "differs"};
  if (!std::isnan(onset.above))
    return {"above " + fixed(onset.above, 1), onset.above > paper + tolerance ? "differs" : "not yet decided"};
  if (!std::isnan(onset.below))
    return {"below " + fixed(onset.below, 1), onset.below < paper - tolerance ? "differs" : "not yet decided"};
  return {"", "not yet decided"};
}

}  // namespace granular
