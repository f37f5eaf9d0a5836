#include "model/observe/layer_flight.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace granular {

namespace {

void check_input(std::span<const double> t, std::span<const double> b, std::span<const double> p,
                 const LayerFlightRule& rule) {
  if (t.size() != b.size() || t.size() != p.size())
    throw std::invalid_argument("layer flights: times, layer_bottom and plate_height differ in length (" +
                                std::to_string(t.size()) + ", " + std::to_string(b.size()) + ", " +
                                std::to_string(p.size()) + ")");
  if (!std::isfinite(rule.contact_gap) || !std::isfinite(rule.flight_gap) || !std::isfinite(rule.rest_gap) ||
      rule.rest_gap < 0.0 || rule.contact_gap < rule.rest_gap || rule.flight_gap <= rule.contact_gap)
    throw std::invalid_argument("layer flights: the rule needs 0 <= rest_gap <= contact_gap < flight_gap");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(b[i]) || !std::isfinite(p[i]))
      throw std::invalid_argument("layer flights: sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument("layer flights: times do not increase strictly at sample " + std::to_string(i));
  }
}

// Linear interpolation of y at time x in [t[i-1], t[i]].
double interpolate(std::span<const double> t, std::span<const double> y, std::size_t i, double x) {
  const double w = (x - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

// The plate at time x, linearly between the samples around it (t[0] <= x <= t.back()).
double plate_at(std::span<const double> t, std::span<const double> p, double x) {
  std::size_t i = 1;
  while (i + 1 < t.size() && t[i] < x) ++i;
  return interpolate(t, p, i, x);
}

struct Apogee {
  double time, height;
};

// The vertex of the parabola through samples m-1, m, m+1, or sample m itself.
Apogee refine_apogee(std::span<const double> t, std::span<const double> b, std::size_t m) {
  const Apogee sample{t[m], b[m]};
  if (m == 0 || m + 1 >= t.size()) return sample;
  const double x0 = t[m - 1], x1 = t[m], x2 = t[m + 1];
  const double d1 = (b[m] - b[m - 1]) / (x1 - x0);
  const double d2 = (b[m + 1] - b[m]) / (x2 - x1);
  const double c = (d2 - d1) / (x2 - x0);  // p(x) = b0 + d1 (x - x0) + c (x - x0)(x - x1)
  if (!(c < 0.0)) return sample;
  const double x = 0.5 * (x0 + x1) - d1 / (2.0 * c);
  if (!(x >= x0 && x <= x2)) return sample;
  return {x, b[m - 1] + d1 * (x - x0) + c * (x - x0) * (x - x1)};
}

// Mean and sample standard deviation (n - 1; 0 for n < 2), in two passes.
struct MeanStd {
  double mean = 0.0, std = 0.0;
};

template <class T, class F>
MeanStd mean_std(std::span<const T> items, F value) {
  MeanStd r;
  const double n = static_cast<double>(items.size());
  for (const T& f : items) r.mean += value(f);
  r.mean /= n;
  if (items.size() < 2) return r;
  double ss = 0.0;
  for (const T& f : items) ss += (value(f) - r.mean) * (value(f) - r.mean);
  r.std = std::sqrt(ss / (n - 1.0));
  return r;
}

}  // namespace

std::vector<LayerCollision> layer_collisions(std::span<const double> times, std::span<const double> layer_bottom,
                                             std::span<const double> plate_height, const LayerFlightRule& rule) {
  check_input(times, layer_bottom, plate_height, rule);
  std::vector<LayerCollision> out;
  const auto gap = [&](std::size_t i) { return layer_bottom[i] - plate_height[i]; };
  bool in_flight = false;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!in_flight) {
      in_flight = gap(i) > rule.flight_gap;
      continue;
    }
    if (gap(i) > rule.contact_gap) continue;
    // A landing only if the layer comes to rest before it flies again: a near
    // miss (the falling layer grazing the plate's crest) rises above h_f first.
    std::size_t j = i;
    while (j < times.size() && gap(j) > rule.rest_gap && gap(j) <= rule.flight_gap) ++j;
    if (j == times.size()) break;  // the series ends before it is decided
    if (gap(j) > rule.flight_gap) {
      i = j;  // still in flight
      continue;
    }
    // i >= 1: sample 0 cannot be in flight and in contact at once, and h_{i-1} > delta >= h_i.
    const double before = gap(i - 1);
    const double tc = times[i - 1] + (before - rule.contact_gap) / (before - gap(i)) * (times[i] - times[i - 1]);
    out.push_back({tc, interpolate(times, plate_height, i, tc), i});
    in_flight = false;
  }
  return out;
}

std::vector<LayerFlight> layer_flights(std::span<const double> times, std::span<const double> layer_bottom,
                                       std::span<const double> plate_height, const LayerFlightRule& rule) {
  const std::vector<LayerCollision> hits = layer_collisions(times, layer_bottom, plate_height, rule);
  std::vector<LayerFlight> out;
  for (std::size_t k = 0; k + 1 < hits.size(); ++k) {
    const LayerCollision& a = hits[k];
    const LayerCollision& b = hits[k + 1];
    // Samples strictly between the two collision times: a.sample .. b.sample - 1
    // (t at a.sample >= a.time, and it is > a.time unless the gap there equals delta).
    std::size_t m = a.sample;
    bool found = false;
    for (std::size_t i = a.sample; i < b.sample; ++i) {
      if (!(times[i] > a.time && times[i] < b.time)) continue;
      if (!found || layer_bottom[i] > layer_bottom[m]) m = i;
      found = true;
    }
    if (!found) continue;  // not expected: the sample that armed the flight lies between
    const Apogee top = refine_apogee(times, layer_bottom, m);
    LayerFlight f;
    f.t_collision = a.time;
    f.t_apogee = top.time;
    f.t_next_collision = b.time;
    f.t_d = top.time - a.time;
    f.t_g = b.time - top.time;
    f.apogee_height = top.height;
    f.apogee_above_plate = top.height - plate_at(times, plate_height, top.time);
    f.collision_height = a.plate_height;
    f.next_collision_height = b.plate_height;
    f.fall = top.height - b.plate_height;
    out.push_back(f);
  }
  return out;
}

FlightSummary summarize_flights(std::span<const LayerFlight> flights, double drive_period) {
  if (!std::isfinite(drive_period) || !(drive_period > 0.0))
    throw std::invalid_argument("summarize_flights: the drive period must be > 0");
  FlightSummary s;
  s.flights = flights.size();
  if (flights.empty()) return s;
  const double T = drive_period;
  const MeanStd td = mean_std(flights, [T](const LayerFlight& f) { return f.t_d / T; });
  const MeanStd tg = mean_std(flights, [T](const LayerFlight& f) { return f.t_g / T; });
  const MeanStd per = mean_std(flights, [T](const LayerFlight& f) { return (f.t_next_collision - f.t_collision) / T; });
  s.td_mean = td.mean;
  s.td_std = td.std;
  s.tg_mean = tg.mean;
  s.tg_std = tg.std;
  const MeanStd split = mean_std(flights, [T](const LayerFlight& f) { return (f.t_d - f.t_g) / T; });
  s.td_minus_tg = split.mean;
  s.td_minus_tg_error = split.std / std::sqrt(static_cast<double>(flights.size()));
  s.periods_between_collisions = per.mean;
  s.periods_std = per.std;
  s.apogee_height = mean_std(flights, [](const LayerFlight& f) { return f.apogee_height; }).mean;
  s.fall = mean_std(flights, [](const LayerFlight& f) { return f.fall; }).mean;
  return s;
}

std::vector<ApogeeAgainstPlate> apogees_against_plate(std::span<const LayerFlight> flights,
                                                      std::span<const double> times,
                                                      std::span<const double> plate_phase, double drive_period,
                                                      double amplitude) {
  if (times.size() != plate_phase.size() || times.empty())
    throw std::invalid_argument("apogees_against_plate: the times and the plate's phases must be as many, and some");
  if (!std::isfinite(drive_period) || !(drive_period > 0.0) || !std::isfinite(amplitude) || !(amplitude > 0.0))
    throw std::invalid_argument("apogees_against_plate: the drive period and the amplitude must be > 0");
  std::vector<ApogeeAgainstPlate> out;
  out.reserve(flights.size());
  for (const LayerFlight& f : flights) {
    const auto after = std::upper_bound(times.begin(), times.end(), f.t_apogee);
    const std::size_t m = after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin()) - 1;
    const double phase = plate_phase[m] + (f.t_apogee - times[m]) / drive_period;
    const double u = phase - std::floor(phase) - 0.75;
    out.push_back({u - std::floor(u + 0.5), f.apogee_height / amplitude + 1.0});
  }
  return out;
}

ApogeeSummary summarize_apogees(std::span<const ApogeeAgainstPlate> apogees) {
  ApogeeSummary s;
  s.apogees = apogees.size();
  if (apogees.empty()) return s;
  const double root_n = std::sqrt(static_cast<double>(apogees.size()));
  const MeanStd offset = mean_std(apogees, [](const ApogeeAgainstPlate& a) { return a.offset; });
  const MeanStd height = mean_std(apogees, [](const ApogeeAgainstPlate& a) { return a.height; });
  s.offset = offset.mean, s.offset_error = offset.std / root_n;
  s.height = height.mean, s.height_error = height.std / root_n;
  return s;
}

}  // namespace granular
