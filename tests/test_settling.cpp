// The settle rule on synthetic cycle histories (each clause made to fail in
// turn), and the cycle states read from a real record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/io/atomic_file.hpp"
#include "model/run/point.hpp"
#include "model/run/run.hpp"
#include "model/observe/settling.hpp"
#include "support.hpp"

namespace granular {
namespace {

CycleState state(std::int64_t cycle, Pattern cls, double lambda, double contrast, std::uint64_t plate = 1000) {
  CycleState c;
  c.cycle = cycle;
  c.pattern_class = cls;
  c.pattern.wavelength.found = true;
  c.pattern.wavelength.wavelength = lambda;
  c.pattern.contrast = contrast;
  c.pattern.symmetry = {0.1, 0.9, 0.05};
  c.plate_contacts = plate;
  c.landings = {static_cast<double>(cycle) + 0.8};  // lands once a cycle, at phase 0.8
  c.contacts_per_particle = 200.0;
  return c;
}

std::vector<CycleState> steady(std::int64_t cycles, Pattern cls = Pattern::squares) {
  std::vector<CycleState> s;
  for (std::int64_t k = 0; k < cycles; ++k) s.push_back(state(k, cls, 20.0 + 0.1 * (k % 3), 0.8 + 0.01 * (k % 2)));
  return s;
}

const SettleCriterion rule{.window = 10, .min_cycles = 30};

TEST(Settling, ASteadyPatternSettlesOnceLongEnough) {
  EXPECT_FALSE(assess_settling(steady(25), rule).settled);  // fewer than min_cycles
  const SettleVerdict v = assess_settling(steady(30), rule);
  EXPECT_TRUE(v.settled) << v.reason;
  EXPECT_EQ(v.last.first_cycle, 20);
  EXPECT_EQ(v.last.cycles, 10);
  EXPECT_EQ(v.last.pattern_class, Pattern::squares);
  EXPECT_DOUBLE_EQ(v.last.class_share, 1.0);
  EXPECT_EQ(v.last.layer_flight, Response::f1);  // the layer lands every cycle
  EXPECT_DOUBLE_EQ(v.last.q4, 0.9);
  EXPECT_DOUBLE_EQ(v.last.contacts_per_particle_per_cycle, 200.0);
}

TEST(Settling, WindowMeansAreExact) {
  std::vector<CycleState> s = {state(0, Pattern::stripes, 10.0, 1.0), state(1, Pattern::stripes, 14.0, 2.0),
                               state(2, Pattern::squares, 12.0, 3.0)};
  const WindowSummary w = summarize_window(s, 0, 3);
  EXPECT_DOUBLE_EQ(w.wavelength, 12.0);
  EXPECT_DOUBLE_EQ(w.contrast, 2.0);
  EXPECT_EQ(w.pattern_class, Pattern::stripes);
  EXPECT_DOUBLE_EQ(w.class_share, 2.0 / 3.0);
  EXPECT_THROW(summarize_window(s, 2, 2), std::invalid_argument);
  EXPECT_THROW(summarize_window(s, 0, 0), std::invalid_argument);
  // The peak fraction is averaged over the cycles where it was measured only.
  EXPECT_TRUE(std::isnan(w.peak_fraction));  // none was
  s[0].pattern.peak_fraction = 0.5;
  s[2].pattern.peak_fraction = 0.9;
  EXPECT_DOUBLE_EQ(summarize_window(s, 0, 3).peak_fraction, 0.7);
}

TEST(Settling, AClassThatFlickersOrChangedHasNotSettled) {
  std::vector<CycleState> s = steady(40);
  for (std::int64_t k = 30; k < 40; k += 2) s[static_cast<std::size_t>(k)].pattern_class = Pattern::stripes;
  EXPECT_EQ(assess_settling(s, rule).reason.rfind("no class holds", 0), 0u) << assess_settling(s, rule).reason;
  std::vector<CycleState> changed = steady(40);
  for (std::int64_t k = 20; k < 30; ++k) changed[static_cast<std::size_t>(k)].pattern_class = Pattern::stripes;
  EXPECT_EQ(assess_settling(changed, rule).reason, "the class changed from stripes to squares");
}

TEST(Settling, ADisorderedStateRunsOn) {
  const SettleVerdict v = assess_settling(steady(40, Pattern::disordered), rule);
  EXPECT_FALSE(v.settled);
  EXPECT_EQ(v.reason, "the state is disordered");
}

TEST(Settling, DriftingWavelengthOrContrastHasNotSettled) {
  std::vector<CycleState> s = steady(40);
  for (std::int64_t k = 30; k < 40; ++k) s[static_cast<std::size_t>(k)].pattern.wavelength.wavelength *= 1.08;
  EXPECT_EQ(assess_settling(s, rule).reason, "the wavelength is still changing");
  std::vector<CycleState> c = steady(40);
  for (std::int64_t k = 30; k < 40; ++k) c[static_cast<std::size_t>(k)].pattern.contrast *= 1.3;
  EXPECT_EQ(assess_settling(c, rule).reason, "the contrast is still changing");
}

TEST(Settling, AFlatLayerIgnoresItsNoiseWavelength) {
  std::vector<CycleState> s = steady(40, Pattern::flat);
  for (std::size_t k = 0; k < s.size(); ++k) s[k].pattern.wavelength.wavelength = 3.0 + 7.0 * static_cast<double>(k % 5);
  EXPECT_TRUE(assess_settling(s, rule).settled);
}

TEST(Settling, AChangingFlightPeriodHasNotSettled) {
  std::vector<CycleState> s = steady(40);
  for (std::int64_t k = 30; k < 40; ++k)
    if (k % 2) s[static_cast<std::size_t>(k)].landings.clear();  // now it lands every other cycle
  const SettleVerdict v = assess_settling(s, rule);
  EXPECT_EQ(v.last.layer_flight, Response::f2);  // the layer lands every other cycle
  EXPECT_EQ(v.reason, "the layer's flight period is unknown or changing");
}

// An f/4 state (the layer lands every other cycle) is classed per phase of
// its flight: squares in every odd cycle beside disorder in the even ones is
// squares, held by all of its phase; the same classes in a layer that lands
// every cycle are counted together and hold half. At an equal share an
// ordered class wins over flat or disordered in the other phase.
std::vector<CycleState> alternating(std::int64_t cycles, Pattern odd, Pattern even, bool every_other_cycle) {
  std::vector<CycleState> s = steady(cycles);
  for (CycleState& c : s) {
    c.pattern_class = c.cycle % 2 ? odd : even;
    if (every_other_cycle && c.cycle % 2) c.landings.clear();
  }
  return s;
}

TEST(Settling, AnF4StateIsClassedPerPhaseOfItsFlight) {
  const SettleVerdict f4 = assess_settling(alternating(40, Pattern::squares, Pattern::disordered, true), rule);
  EXPECT_EQ(f4.last.layer_flight, Response::f2);
  EXPECT_EQ(f4.last.pattern_class, Pattern::squares);
  EXPECT_DOUBLE_EQ(f4.last.class_share, 1.0);
  EXPECT_TRUE(f4.settled) << f4.reason;

  const SettleVerdict f2 = assess_settling(alternating(40, Pattern::squares, Pattern::disordered, false), rule);
  EXPECT_EQ(f2.last.layer_flight, Response::f1);
  EXPECT_EQ(f2.last.pattern_class, Pattern::squares);  // a tie of the plain count: the earlier class
  EXPECT_DOUBLE_EQ(f2.last.class_share, 0.5);
  EXPECT_FALSE(f2.settled);

  for (const Pattern other : {Pattern::flat, Pattern::disordered}) {
    const WindowSummary w = summarize_window(alternating(20, other, Pattern::stripes, true), 0, 20);
    EXPECT_EQ(w.pattern_class, Pattern::stripes) << to_string(other);
  }
  // A larger share wins whatever its class: 8 of 10 disordered beside 6 of 10 squares.
  std::vector<CycleState> s = alternating(20, Pattern::squares, Pattern::disordered, true);
  for (const std::size_t k : {1, 3, 5, 7}) s[k].pattern_class = Pattern::hexagons;
  for (const std::size_t k : {0, 2}) s[k].pattern_class = Pattern::flat;
  const WindowSummary w = summarize_window(s, 0, 20);
  EXPECT_EQ(w.pattern_class, Pattern::disordered);
  EXPECT_DOUBLE_EQ(w.class_share, 0.8);
}

TEST(Settling, FlightPeriodIsTheLeastShiftAfterWhichTheLandingsRepeat) {
  using V = std::vector<double>;
  EXPECT_EQ(response_from_landings(V{0.8, 1.8, 2.79, 3.81}, 0, 4), Response::f1);
  // Every other cycle, landing on both sides of the cycle boundary: still period 2.
  EXPECT_EQ(response_from_landings(V{1.98, 4.03, 5.99, 8.02, 9.97}, 0, 10), Response::f2);
  EXPECT_EQ(response_from_landings(V{0.5, 4.4, 8.6}, 0, 9), Response::f4);
  EXPECT_EQ(response_from_landings(V{0.5, 1.5, 3.5}, 0, 4), Response::unknown);  // 1 then 2
  EXPECT_EQ(response_from_landings(V{0.5, 1.8, 3.1}, 0, 4), Response::unknown);  // 1.3: neither
  EXPECT_EQ(response_from_landings(V{0.5, 1.5}, 0, 2), Response::unknown);       // too short a window for any p
  EXPECT_EQ(response_from_landings(V{}, 0, 20), Response::unknown);              // no landing at all
  EXPECT_EQ(response_from_landings(V{10.3}, 0, 20), Response::unknown);          // one landing, no repeat
}

TEST(Settling, AFlightThatLandsThreeTimesEveryFourCyclesHasPeriodFour) {
  // The landing times of Figure 1 panel (h) at Gamma = 7 (data/fig1/panel_h.states.csv,
  // cycles 386 .. 405): phases 0.12 and 0.78, then 0.83 two cycles later.
  std::vector<double> landings;
  for (double k = 386; k < 406; k += 4)
    for (const double t : {k + 0.122, k + 0.781, k + 2.834}) landings.push_back(t);
  EXPECT_EQ(response_from_landings(landings, 386, 406), Response::f4);
  // One landing more, once, far from the others or close beside one: no period.
  for (const double t : {391.5, 390.95}) {
    std::vector<double> extra = landings;
    extra.insert(std::upper_bound(extra.begin(), extra.end(), t), t);
    EXPECT_EQ(response_from_landings(extra, 386, 406), Response::unknown) << t;
  }
  // Landings every cycle with a second landing every other cycle: period 2, not 1.
  std::vector<double> two;
  for (int k = 0; k < 20; ++k) {
    two.push_back(k + 0.8);
    if (k % 2 == 0) two.push_back(k + 0.3);
  }
  std::sort(two.begin(), two.end());
  EXPECT_EQ(response_from_landings(two, 0, 20), Response::f2);
}

TEST(Settling, ALandingRepeatsOneToOneAndUnderEveryMultipleOfThePeriod) {
  using V = std::vector<double>;
  V every;  // once a cycle at phase 0.8
  for (int k = 0; k < 20; ++k) every.push_back(k + 0.8);
  ASSERT_EQ(response_from_landings(every, 0, 20), Response::f1);
  V extra = every;  // one landing more, at 5.0: nothing repeats it
  extra.insert(extra.begin() + 5, 5.0);
  EXPECT_EQ(response_from_landings(extra, 0, 20), Response::unknown);
  V stray = every;  // in the last cycle, where only a partner one cycle earlier could repeat it
  stray.insert(stray.end() - 1, 19.5);
  EXPECT_EQ(response_from_landings(stray, 0, 20), Response::unknown);
  // Two landings close together in even cycles, one in odd ones: period 2,
  // though every landing has some landing within 1/4 cycle one cycle on.
  V pairs;
  for (int k = 0; k < 20; ++k) {
    if (k % 2 == 0) pairs.push_back(k + 0.6);
    pairs.push_back(k + 0.8);
  }
  EXPECT_EQ(response_from_landings(pairs, 0, 20), Response::f2);
  // Landings 1.2 cycles apart: each interval is within 1/4 cycle of 1, the
  // phase drifts, and nothing repeats.
  V drift;
  for (double t = 0.1; t <= 20; t += 1.2) drift.push_back(t);
  EXPECT_EQ(response_from_landings(drift, 0, 20), Response::unknown);
  // Period 4 needs a window of 8.5 cycles at least.
  EXPECT_EQ(response_from_landings(V{0.5, 4.5}, 0, 8), Response::unknown);
  EXPECT_EQ(response_from_landings(V{0.5, 4.5, 8.5}, 0, 8.5), Response::f4);
  EXPECT_THROW(response_from_landings(V{2.0, 1.0}, 0, 4), std::invalid_argument);
}

TEST(Settling, ALandingJustOutsideTheWindowDoesNotBreakThePeriod) {
  // Period 4; the partner of the landing at 15.8 comes at 20.02, after the window (0, 20].
  EXPECT_EQ(response_from_landings(std::vector<double>{3.8, 8.02, 11.8, 15.8}, 0, 20), Response::f4);
}

TEST(Settling, CycleStatesOfARealRecordAddUpToTheRunsCounts) {
  testing::TempFolder tmp;
  Scene s = testing::small_scene(800, 12.0, 3.0, 0.44);
  s.cycles = 3;
  s.samples_per_cycle = 8;
  s.checkpoint_every = 0;
  LayerRecord record(8, 2, 2);
  const RunResult r = run_scene(s, {.folder = tmp.str("run"), .progress = false},
                                [&](const Simulation& sim, std::int64_t sample, double t) { record.observe(sim, sample, t); });
  const std::vector<CycleState> states = cycle_states(record, s.particles);
  ASSERT_EQ(states.size(), 3u);
  double contacts = 0.0;
  std::uint64_t plate = 0;
  for (const CycleState& c : states) {
    contacts += c.contacts_per_particle;
    plate += c.plate_contacts;
    // The strongest phase is the field of largest contrast in the cycle.
    for (const FieldSample& f : record.fields())
      if (f.sample > c.cycle * 8 && f.sample <= (c.cycle + 1) * 8) {
        EXPECT_LE(f.pattern.contrast, c.pattern.contrast);
      }
  }
  EXPECT_NEAR(contacts, r.counts.contacts_per_particle(s.particles), 1e-9);
  // Each landing lies in its cycle.
  for (const CycleState& c : states)
    for (const double t : c.landings) {
      EXPECT_GT(t, static_cast<double>(c.cycle));
      EXPECT_LE(t, static_cast<double>(c.cycle + 1));
    }
  EXPECT_EQ(plate, r.counts.plate);
  EXPECT_GE(strongest_phase(record, 0, 3), 0);
  EXPECT_LT(strongest_phase(record, 0, 3), 4);

  // Written as states.csv and read back (fig1 settle judges committed histories
  // so), they are the same states to the six digits written: the same file again,
  // and the same verdict.
  const std::string path = tmp.str("states.csv");
  write_text_atomically(path, cycle_states_csv(states));
  const std::vector<CycleState> read = read_cycle_states_csv(path);
  ASSERT_EQ(read.size(), states.size());
  EXPECT_EQ(cycle_states_csv(read), cycle_states_csv(states));
  const SettleCriterion short_rule{.window = 1, .min_cycles = 2};
  EXPECT_EQ(assess_settling(read, short_rule).reason, assess_settling(states, short_rule).reason);
}

}  // namespace
}  // namespace granular
