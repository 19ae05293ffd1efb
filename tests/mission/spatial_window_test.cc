// The landing window of a spatial solid-motor scenario (mission/spatial_window_run.h) against
// the planar window (the planar embedding): solid_landing.yaml given a spatial section in the
// x-z plane, as spatial_motor_plan_run_test.cc's, on a small grid. A spatial cell along the
// planar plan lifted flies the planar cell; the spatial window from its own plans lands the
// planar window's cells; the cells do not depend on the thread count; the guided and
// oracle laws are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "unthrottled/controller/spatial_reference.h"
#include "unthrottled/mission/spatial_fly.h"
#include "unthrottled/mission/spatial_window_run.h"
#include "unthrottled/mission/window_run.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/attitude.h"
#include "spatial_test_support.h"
#include "test_support.h"

namespace unthrottled {
namespace {

// solid_landing.yaml (G25, objective centered) with the spatial lander in the x-z plane and a
// 5 x 5 grid over its window's ranges (the centre cell on schedule at nominal thrust).
Scenario embedded_solid_window() {
  Scenario s = load_scenario(testing::kSource + "/scenarios/solid_landing.yaml");
  s.window->grid.ignition_points = 5;
  s.window->grid.thrust_points = 5;
  SpatialSettings spatial;
  spatial.vehicle = spatial::axisymmetric(s.vehicle, testing::kRollInertia);
  spatial.initial_state = spatial::from_planar(s.initial_state);
  s.spatial = spatial;
  return s;
}

template <class Job>
void fly_window_cells(Job* job, int threads) {
  parallel::RunOptions run;
  run.threads = threads;
  collect_window_cells(*parallel::run_items(window_items(*job), run), job);
}

struct EmbeddedWindows {
  Scenario scenario;
  WindowJob planar;
  SpatialWindowJob spatial;
};

const EmbeddedWindows& embedded_windows() {
  static const EmbeddedWindows w = [] {
    EmbeddedWindows out;
    out.scenario = embedded_solid_window();
    Scenario planar = out.scenario;
    planar.spatial.reset();
    out.planar = window_job(planar, {});
    out.spatial = spatial_window_job(out.scenario, {});
    if (out.planar.ready()) fly_window_cells(&out.planar, 2);
    if (out.spatial.ready()) fly_window_cells(&out.spatial, 2);
    return out;
  }();
  return w;
}

// How far a law's spatial cells are from its planar ones: the final (px, vx, vz, theta) lifted
// back (to_planar), py and vy, the stop time and the judged figures (position error, speed,
// tilt), over the cells that do not tumble (planar |theta| < pi/2 at the end: past it the
// 3-D tilt angle and |theta| differ by definition, and the plain law's tumbling flights
// part); `landed_differs` and `stop_differs` count every cell.
struct CellDifferences {
  double state = 0.0, lateral = 0.0, time = 0.0, judged = 0.0;
  int compared = 0, landed_differs = 0, stop_differs = 0;
  std::string text() const {
    return testing::scientific(state) + " " + testing::scientific(lateral) + " " + testing::scientific(time) + " " +
           testing::scientific(judged) + " over " + std::to_string(compared) + " cells";
  }
};

CellDifferences cell_differences(const std::vector<WindowCell>& planar,
                                 const std::vector<spatial::WindowCell>& spatial_cells) {
  CellDifferences d;
  EXPECT_EQ(planar.size(), spatial_cells.size());
  for (std::size_t k = 0; k < std::min(planar.size(), spatial_cells.size()); ++k) {
    const WindowCell& a = planar[k];
    const spatial::WindowCell& b = spatial_cells[k];
    EXPECT_EQ(a.ignition_error, b.ignition_error);
    EXPECT_EQ(a.thrust_scale, b.thrust_scale);
    d.landed_differs += a.landed != b.landed;
    d.stop_differs += a.stop_reason != b.stop_reason;
    if (!(std::abs(a.final_state[state::kTheta]) < std::numbers::pi / 2)) continue;
    ++d.compared;
    const State lifted = spatial::to_planar(b.final_state);
    for (int i : {state::kPx, state::kVx, state::kVz, state::kTheta})
      d.state = std::max(d.state, std::abs(lifted[i] - a.final_state[i]));
    d.lateral = std::max({d.lateral, std::abs(b.final_state[spatial::state::kPy]),
                          std::abs(b.final_state[spatial::state::kVy])});
    d.time = std::max(d.time, std::abs(a.stop_time - b.stop_time));
    d.judged = std::max({d.judged, std::abs(a.position_error - b.position_error), std::abs(a.speed - b.speed),
                         std::abs(a.tilt - b.tilt)});
  }
  return d;
}

// The spatial cell (spatial::fly_window_cell with the scenario's spatial TVLQR gains along
// the planar plan lifted) flies each planar window cell of both laws: the same stop and
// landing, the final state within 1e-9 (m, m/s, rad), py and vy within 1e-20, the stop time
// within 1e-10 s, the judged figures within 1e-9 (measured worst 3.9e-11, 2.8e-27, 7.1e-12 s
// and 1.6e-11: the attitude interpolated as a quaternion against an angle and the gains'
// own Riccati sweep, SpatialTvlqr.PlanarEmbedding*).
TEST(SpatialWindow, SpatialCellAlongTheLiftedPlanarPlanFliesThePlanarCell) {
  const EmbeddedWindows& w = embedded_windows();
  ASSERT_TRUE(w.planar.ready());
  const spatial::WindowSetup setup = spatial_window_setup(w.scenario, w.planar.settings);
  for (int law = 0; law < 2; ++law) {
    const LawWindow& p = w.planar.laws[law];
    spatial::FlightSetup f = spatial_tracking_setups(
        w.scenario, testing::lifted_reference(p.law.tracking->reference, w.scenario.spatial->vehicle),
        {PlantModel::kFull}).front();
    const spatial::WindowLaw spatial_law{f.law, f.tracking};
    ASSERT_EQ(spatial_law.law.motor->ignition_time(), p.law.law.motor->ignition_time());
    spatial::WindowLaw flown = spatial_law;
    flown.law.thrust_modulation = p.law.law.thrust_modulation;
    std::vector<spatial::WindowCell> cells;
    for (int cell = 0; cell < w.planar.settings.grid.cells(); ++cell)
      cells.push_back(spatial::fly_window_cell(setup, flown, w.planar.settings.grid, cell));
    const CellDifferences d = cell_differences(p.cells, cells);
    std::printf("%s, lifted plan: %s\n", p.name, d.text().c_str());
    RecordProperty(std::string(p.name) + "_differences", d.text());
    EXPECT_EQ(d.landed_differs, 0) << p.name;
    EXPECT_EQ(d.stop_differs, 0) << p.name;
    EXPECT_LT(d.state, 1e-9) << p.name;
    EXPECT_LT(d.lateral, 1e-20) << p.name;
    EXPECT_LT(d.time, 1e-10) << p.name;
    EXPECT_LT(d.judged, 1e-9) << p.name;
    EXPECT_GE(d.compared, 20) << p.name;
  }
}

// The spatial window job (its own spatial plans) lands each law in the cells the planar
// window lands. Its oscillatory plan's dT differs from the planar plan's by up to 2.2e-2 N
// where both plans' states agree to 3e-8 (the centered objective is flat there; the plain
// plans hold dT = 0), so its final states are within 5e-3 (measured 3.3e-4 m, m/s, rad; the
// plain law's 2.3e-6), its stop times within 5e-4 s (measured 6.4e-5) and its judged figures
// within 5e-3 (measured 3.2e-4); py and vy within 1e-20 (measured 2.8e-27).
TEST(SpatialWindow, PlanarEmbeddingLandsTheCellsThePlanarWindowLands) {
  const EmbeddedWindows& w = embedded_windows();
  ASSERT_TRUE(w.planar.ready());
  ASSERT_TRUE(w.spatial.ready());
  ASSERT_EQ(w.spatial.laws.size(), 2u);
  for (int law = 0; law < 2; ++law) {
    const LawWindow& p = w.planar.laws[law];
    const SpatialLawWindow& s = w.spatial.laws[law];
    EXPECT_STREQ(p.name, s.name);
    const CellDifferences d = cell_differences(p.cells, s.cells);
    std::printf("%s, own plans: %s\n", p.name, d.text().c_str());
    RecordProperty(std::string(p.name) + "_differences", d.text());
    EXPECT_EQ(d.landed_differs, 0) << p.name;
    EXPECT_EQ(d.stop_differs, 0) << p.name;
    EXPECT_EQ(p.area.landed, s.area.landed) << p.name;
    EXPECT_EQ(p.area.area, s.area.area) << p.name;
    EXPECT_LT(d.state, 5e-3) << p.name;
    EXPECT_LT(d.lateral, 1e-20) << p.name;
    EXPECT_LT(d.time, 5e-4) << p.name;
    EXPECT_LT(d.judged, 5e-3) << p.name;
    EXPECT_GE(d.compared, 20) << p.name;
    // Each law lands somewhere and misses somewhere on this grid: both outcomes compared.
    EXPECT_GT(s.area.landed, 0) << s.name;
    EXPECT_LT(s.area.landed, 25) << s.name;
  }
}

TEST(SpatialWindow, CellsDoNotDependOnTheThreadCount) {
  const EmbeddedWindows& w = embedded_windows();
  ASSERT_TRUE(w.spatial.ready());
  SpatialWindowJob one = w.spatial;
  fly_window_cells(&one, 1);
  EXPECT_EQ(window_csv(one.laws), window_csv(w.spatial.laws));
  EXPECT_EQ(window_json(w.scenario, one.settings, one.laws).dump(),
            window_json(w.scenario, w.spatial.settings, w.spatial.laws).dump());
}

TEST(SpatialWindow, GuidedAndOracleLawsAreRefusedInOneLine) {
  const Scenario s = embedded_solid_window();
  for (const WindowLaws& which : {WindowLaws{.guided = true}, WindowLaws{.oracle = true},
                                  WindowLaws{.oracle_after_ignition = true}}) {
    try {
      spatial_window_job(s, which);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("solid_landing.yaml: window --"), std::string::npos) << what;
      EXPECT_NE(what.find("not available yet for a spatial scenario"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace unthrottled
