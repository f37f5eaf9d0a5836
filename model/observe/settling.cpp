#include "model/observe/settling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/engine/scene.hpp"
#include "model/observe/layer_flight.hpp"

namespace granular {

namespace {

// Cumulative counts at sample s (zero at s = 0, where no sample is taken).
const EventCounts* counts_at(const LayerRecord& record, std::int64_t s) {
  static const EventCounts none{};
  if (s == 0) return &none;
  const auto& samples = record.samples();
  if (samples.empty()) return nullptr;
  const std::int64_t i = s - samples.front().sample;
  if (i < 0 || i >= static_cast<std::int64_t>(samples.size())) return nullptr;
  return &samples[static_cast<std::size_t>(i)].counts;
}

// The tolerance, in cycles, within which a landing repeats another (rule 4 of settling.hpp).
constexpr double kLandingTolerance = 0.25;

// Whether the landings, shifted by `shift` cycles, fall on landings: each one
// whose shifted time lies inside the window (begin, end] with its tolerance
// has a landing within the tolerance there, the nearest, and no two share
// one (their partners come in their own order). Landings sorted.
bool shift_maps_landings_onto_landings(std::span<const double> landings, double shift, double begin, double end) {
  std::ptrdiff_t previous = -1;
  const auto n = static_cast<std::ptrdiff_t>(landings.size());
  for (const double t : landings) {
    const double target = t + shift;
    if (target - kLandingTolerance < begin || target + kLandingTolerance > end) continue;
    std::ptrdiff_t k = std::lower_bound(landings.begin(), landings.end(), target) - landings.begin();
    if (k == n || (k > 0 && target - landings[k - 1] <= landings[k] - target)) --k;  // the nearer neighbour
    if (std::abs(landings[k] - target) > kLandingTolerance || k <= previous) return false;
    previous = k;
  }
  return true;
}

// Whether the landings repeat after p cycles: under every shift by a multiple
// of p, forward and back, that fits in the window (all multiples, so that a
// phase drifting by less than the tolerance per period does not pass).
bool repeats_after(std::span<const double> landings, double p, double begin, double end) {
  for (double shift = p; shift + 2.0 * kLandingTolerance <= end - begin; shift += p)
    if (!shift_maps_landings_onto_landings(landings, shift, begin, end) ||
        !shift_maps_landings_onto_landings(landings, -shift, begin, end))
      return false;
  return true;
}

}  // namespace

Response response_from_landings(std::span<const double> landings, double begin, double end) {
  if (!std::is_sorted(landings.begin(), landings.end()))
    throw std::invalid_argument("response_from_landings: the landing times must be in order");
  if (landings.empty()) return Response::unknown;
  // A period p is tried only in a window of at least 2p + 2 tolerances, in
  // which every landing has room for a partner on at least one side.
  for (const auto& [p, response] : {std::pair{1.0, Response::f1}, {2.0, Response::f2}, {4.0, Response::f4}})
    if (end - begin >= 2.0 * (p + kLandingTolerance) && repeats_after(landings, p, begin, end)) return response;
  return Response::unknown;
}

Pattern classify_cycle(const CycleState& state, int cells_per_side, double cell_side, std::int64_t particles) {
  return classify_pattern_at(state.pattern, cells_per_side, cell_side, kFlatContrastThresholdD,
                             layer_depth(particles, cells_per_side * cell_side));
}

std::vector<CycleState> cycle_states(const LayerRecord& record, std::int64_t particles) {
  const std::int64_t S = record.samples_per_cycle();
  std::vector<CycleState> states;
  if (record.samples().empty()) return states;
  // The layer's landings over the whole record, as t / T.
  std::vector<double> times, bottom, plate, landings;
  for (const LayerSample& s : record.samples()) {
    times.push_back(static_cast<double>(s.sample) / static_cast<double>(S));
    bottom.push_back(s.layer_bottom);
    plate.push_back(s.plate_height);
  }
  for (const LayerCollision& c : layer_collisions(times, bottom, plate)) landings.push_back(c.time);
  std::size_t landing = 0;
  const std::int64_t last = record.samples().back().sample;
  std::size_t field = 0;
  const auto& fields = record.fields();
  for (std::int64_t k = 0; (k + 1) * S <= last; ++k) {
    const EventCounts* begin = counts_at(record, k * S);
    const EventCounts* end = counts_at(record, (k + 1) * S);
    if (!begin || !end) continue;  // a cycle before the record began
    CycleState c;
    c.cycle = k;
    const EventCounts in_cycle = *end - *begin;
    c.plate_contacts = in_cycle.plate;
    while (landing < landings.size() && landings[landing] <= static_cast<double>(k)) ++landing;
    for (; landing < landings.size() && landings[landing] <= static_cast<double>(k + 1); ++landing)
      c.landings.push_back(landings[landing]);
    c.contacts_per_particle = in_cycle.contacts_per_particle(particles);
    bool any = false;
    for (; field < fields.size() && fields[field].sample <= (k + 1) * S; ++field) {
      if (fields[field].sample <= k * S) continue;
      if (!any || fields[field].pattern.contrast > c.pattern.contrast) {
        c.pattern = fields[field].pattern;
        c.strongest_phase = record.field_phase(fields[field].sample);
        any = true;
      }
    }
    if (!any) continue;
    c.pattern_class = classify_cycle(c, record.cells_per_side(), record.cell_side(), particles);
    states.push_back(c);
  }
  return states;
}

WindowSummary summarize_window(std::span<const CycleState> states, std::size_t first, std::size_t count) {
  if (count == 0 || first + count > states.size())
    throw std::invalid_argument("summarize_window: the window lies outside the cycles");
  WindowSummary w;
  w.first_cycle = states[first].cycle;
  w.cycles = static_cast<std::int64_t>(count);
  std::vector<double> landings;
  double found = 0.0, measured = 0.0;
  w.peak_fraction = 0.0;  // a sum until the end
  for (std::size_t i = first; i < first + count; ++i) {
    const CycleState& c = states[i];
    if (c.pattern.wavelength.found) {
      w.wavelength += c.pattern.wavelength.wavelength;
      found += 1.0;
    }
    w.q2 += c.pattern.symmetry.q2;
    w.q4 += c.pattern.symmetry.q4;
    w.q6 += c.pattern.symmetry.q6;
    w.contrast += c.pattern.contrast;
    if (std::isfinite(c.pattern.peak_fraction)) {
      w.peak_fraction += c.pattern.peak_fraction;
      measured += 1.0;
    }
    w.contacts_per_particle_per_cycle += c.contacts_per_particle;
    landings.insert(landings.end(), c.landings.begin(), c.landings.end());
  }
  const double n = static_cast<double>(count);
  w.wavelength = found > 0.0 ? w.wavelength / found : std::numeric_limits<double>::infinity();
  w.q2 /= n;
  w.q4 /= n;
  w.q6 /= n;
  w.contrast /= n;
  w.peak_fraction = measured > 0.0 ? w.peak_fraction / measured : std::numeric_limits<double>::quiet_NaN();
  w.contacts_per_particle_per_cycle /= n;
  w.layer_flight = response_from_landings(landings, static_cast<double>(w.first_cycle),
                                          static_cast<double>(states[first + count - 1].cycle + 1));
  // The class, by the phases of the layer's flight (rule 2 in the header).
  const std::int64_t p = w.layer_flight == Response::f2 ? 2 : w.layer_flight == Response::f4 ? 4 : 1;
  const auto ordered = [](Pattern c) { return c == Pattern::stripes || c == Pattern::squares || c == Pattern::hexagons; };
  std::size_t best_count = 0, best_of = 1;  // the winner's votes among the cycles of its phase
  for (std::int64_t r = 0; r < p; ++r) {
    std::array<std::size_t, 5> phase_votes{};
    std::size_t of = 0;
    for (std::size_t i = first; i < first + count; ++i)
      if ((states[i].cycle - w.first_cycle) % p == r) {
        ++phase_votes[static_cast<std::size_t>(states[i].pattern_class)];
        ++of;
      }
    if (of == 0) continue;
    std::size_t top = 0;  // the most frequent (ties: the earlier in Pattern's order)
    for (std::size_t k = 1; k < phase_votes.size(); ++k)
      if (phase_votes[k] > phase_votes[top]) top = k;
    // A larger share wins; at an equal share an ordered class over flat or disordered.
    const std::size_t lhs = phase_votes[top] * best_of, rhs = best_count * of;
    const bool more_ordered = ordered(static_cast<Pattern>(top)) && !ordered(w.pattern_class);
    if (best_count == 0 || lhs > rhs || (lhs == rhs && more_ordered)) {
      w.pattern_class = static_cast<Pattern>(top);
      best_count = phase_votes[top], best_of = of;
    }
  }
  w.class_share = static_cast<double>(best_count) / static_cast<double>(best_of);
  return w;
}

std::int64_t strongest_phase(const LayerRecord& record, std::int64_t first_cycle, std::int64_t cycles) {
  const std::int64_t S = record.samples_per_cycle();
  std::vector<double> sum(static_cast<std::size_t>(record.field_phases()), 0.0);
  for (const FieldSample& f : record.fields())
    if (f.sample > first_cycle * S && f.sample <= (first_cycle + cycles) * S)
      sum[static_cast<std::size_t>(record.field_phase(f.sample))] += f.pattern.contrast;
  std::size_t best = 0;
  for (std::size_t p = 1; p < sum.size(); ++p)
    if (sum[p] > sum[best]) best = p;
  return static_cast<std::int64_t>(best);
}

WavePeriod wave_period(const LayerRecord& record, std::int64_t phase) {
  WavePeriod w;
  w.correlations = temporal_correlations(record.kept_at_phase(phase));
  w.period = classify_temporal_response(w.correlations);
  return w;
}

SettleVerdict assess_settling(std::span<const CycleState> states, const SettleCriterion& criterion) {
  SettleVerdict v;
  const auto K = static_cast<std::int64_t>(states.size());
  const std::int64_t W = criterion.window;
  if (K == 0) {
    v.reason = "no complete cycle yet";
    return v;
  }
  v.last = summarize_window(states, static_cast<std::size_t>(std::max<std::int64_t>(0, K - W)),
                            static_cast<std::size_t>(std::min(K, W)));
  if (K < criterion.min_cycles || K < 2 * W) {
    v.reason = std::to_string(K) + " cycles, fewer than " + std::to_string(std::max(criterion.min_cycles, 2 * W));
    return v;
  }
  const WindowSummary a = summarize_window(states, static_cast<std::size_t>(K - 2 * W), static_cast<std::size_t>(W));
  const WindowSummary& b = v.last;
  const std::string cls(to_string(b.pattern_class));
  if (b.class_share < criterion.dominance)
    v.reason = "no class holds " + std::to_string(static_cast<int>(std::lround(100.0 * criterion.dominance))) +
               " % of the last window";
  else if (a.pattern_class != b.pattern_class)
    v.reason = "the class changed from " + std::string(to_string(a.pattern_class)) + " to " + cls;
  else if (b.pattern_class == Pattern::disordered)
    v.reason = "the state is disordered";
  else if (std::abs(b.contrast - a.contrast) > criterion.contrast_tolerance * b.contrast)
    v.reason = "the contrast is still changing";
  else if (b.pattern_class != Pattern::flat &&
           !(std::abs(b.wavelength - a.wavelength) <= criterion.wavelength_tolerance * b.wavelength))
    v.reason = "the wavelength is still changing";
  else if (b.layer_flight == Response::unknown || a.layer_flight != b.layer_flight)
    v.reason = "the layer's flight period is unknown or changing";
  else {
    v.settled = true;
    v.reason = "settled";
  }
  return v;
}

}  // namespace granular
