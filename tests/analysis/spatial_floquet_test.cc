// Floquet analysis of the spatial hover orbit against the planar one: with the planar gains
// and the body upright, every planar multiplier is among the spatial ones, the roll pair is
// neutral, and the orbit is stable.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "test_support.h"
#include "unthrottled/analysis/floquet.h"
#include "unthrottled/analysis/spatial_floquet.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled {
namespace {

using testing::scientific;


// The paper vehicle at hover 1 m up (scenarios/hover.yaml's weights), planar and spatial.
FlightSetup planar_hover(PlantModel model) {
  const Vehicle v = paper_vehicle();
  FlightSetup s;
  s.model = model;
  s.plant = v;
  s.law = make_oscillatory_law(v, gain_matrix(hover_lqr(v, (State() << 1, 1, 1, 100, 1, 0.1).finished(), Input(10, 1))),
                               3.0, ThrustFactorModel::kPaper);
  State setpoint = State::Zero();
  setpoint[state::kPz] = 1.0;
  s.reference = hover_reference(v, setpoint);
  s.actuator = Actuator{};
  return s;
}

spatial::FlightSetup spatial_hover(const FlightSetup& planar) {
  const spatial::Vehicle v = spatial::axisymmetric(planar.plant, 0.00375);
  spatial::FlightSetup s;
  s.model = planar.model;
  s.plant = v;
  s.law = spatial::make_law(v, spatial::gains_from_planar(planar.law.gains), 3.0, ThrustFactorModel::kPaper,
                            spatial::Oscillation::kInnerAxis);
  s.reference = spatial::hover_reference(v, Eigen::Vector3d(0.0, 0.0, 1.0));
  s.actuator = planar.actuator;
  return s;
}

// The spatial multipliers of the controlled coordinates hold the planar ones (x-z block)
// and the x channel's once more (its mirror in y-z); central differences in the chart
// against the planar variational monodromy (figures in the test's XML properties).
TEST(SpatialFloquet, PlanarMultipliersAreAmongTheSpatialOnesAndRollIsNeutral) {
  for (PlantModel model : {PlantModel::kFull, PlantModel::kActuator}) {
    const FlightSetup planar = planar_hover(model);
    const FloquetResult p = floquet_analysis(planar, FloquetOptions{});
    ASSERT_TRUE(p.orbit_exists) << to_string(model);
    spatial::FloquetOptions options;
    options.orbit.transient_tolerance = 1e-11;  // the orbit point to ~1e-10, below the bounds here
    const spatial::FloquetResult s = spatial::floquet_analysis(spatial_hover(planar), options);
    ASSERT_TRUE(s.orbit_exists) << to_string(model);
    EXPECT_EQ(s.neutral_multipliers, 2);
    // The mirrored x channel: px, vx, theta, q (and the actuator's angle and rate).
    EXPECT_EQ(s.multipliers.size(), p.multipliers.size() + (model == PlantModel::kActuator ? 6 : 4));
    double worst = 0.0;
    for (Eigen::Index i = 0; i < p.multipliers.size(); ++i) {
      double nearest = 1e300;
      for (Eigen::Index j = 0; j < s.multipliers.size(); ++j)
        nearest = std::min(nearest, std::abs(s.multipliers[j] - p.multipliers[i]));
      worst = std::max(worst, nearest);
    }
    RecordProperty(std::string(to_string(model)) + "_multiplier_difference", scientific(worst));
    EXPECT_LT(worst, 1e-6) << to_string(model);
    EXPECT_TRUE(s.stable);
    EXPECT_NEAR(s.max_abs_multiplier, p.max_abs_multiplier, 1e-6);
    EXPECT_NEAR(s.hover_pz_offset, p.hover_pz_offset, 1e-8);
  }
}

}  // namespace
}  // namespace unthrottled
