// Regression of the Figure 1 pipeline at a size where the answer is robust:
// a box of 20 D at the paper's depth N = 5.42 is too small to tell squares
// from stripes (the symmetry needs lambda <= L/4, spectrum.hpp), but not to
// tell the layer's flight and the waves' period apart. At panel (b)'s drive
// (Gamma = 3, f* = 0.44) the layer lands every cycle and its waves repeat every
// two (f/2); at panel (g)'s (Gamma = 6, f* = 0.84) it lands every other cycle
// and its waves repeat every four (f/4) (Bizon et al. 1998, Figs. 1 and 4).
// Both are measured exactly as experiments/fig1 measures them.
#include <gtest/gtest.h>

#include "model/run/run.hpp"
#include "model/observe/settling.hpp"
#include "support.hpp"

namespace granular {
namespace {

struct Measured {
  WindowSummary window;
  Response period = Response::unknown;
  TemporalCorrelations correlations;
};

Measured run_reduced(double gamma, double f_star, std::int64_t cycles, std::int64_t window) {
  testing::TempFolder tmp;
  Scene s = testing::small_scene(Scene::particles_for_depth(5.42, 20.0), 20.0, gamma, f_star);
  s.cycles = cycles;
  s.samples_per_cycle = 32;
  s.checkpoint_every = 0;
  LayerRecord record(32, 1, 6);
  run_scene(s, {.folder = tmp.str("run"), .progress = false},
            [&](const Simulation& sim, std::int64_t sample, double t) { record.observe(sim, sample, t); });
  const std::vector<CycleState> states = cycle_states(record, s.particles);
  Measured m;
  m.window = summarize_window(states, states.size() - static_cast<std::size_t>(window),
                              static_cast<std::size_t>(window));
  const WavePeriod w = wave_period(record, strongest_phase(record, m.window.first_cycle, m.window.cycles));
  m.correlations = w.correlations;
  m.period = w.period;
  return m;
}

TEST(Fig1Regression, PanelBDriveInASmallBoxGivesFOver2Waves) {
  const Measured m = run_reduced(3.0, 0.44, 30, 10);
  RecordProperty("c1", std::to_string(*m.correlations.c1));
  RecordProperty("c2", std::to_string(*m.correlations.c2));
  EXPECT_EQ(m.window.layer_flight, Response::f1);
  EXPECT_EQ(m.period, Response::f2);
  EXPECT_NE(m.window.pattern_class, Pattern::flat);
}

TEST(Fig1Regression, PanelGDriveInASmallBoxGivesFOver4Waves) {
  const Measured m = run_reduced(6.0, 0.84, 30, 10);
  RecordProperty("c2", std::to_string(*m.correlations.c2));
  RecordProperty("c4", std::to_string(*m.correlations.c4));
  EXPECT_EQ(m.window.layer_flight, Response::f2);
  EXPECT_EQ(m.period, Response::f4);
  EXPECT_NE(m.window.pattern_class, Pattern::flat);
}

}  // namespace
}  // namespace granular
