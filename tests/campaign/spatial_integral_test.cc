// Integral action in the spatial dispersed flight: its integrators, the law's own state
// integrated by forward Euler over each held step, against the continuous flight's
// (integrated with the body by RK4), and the removal of a misalignment's and a wind's
// offset in the full model.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "spatial_test_support.h"
#include "test_support.h"
#include "unthrottled/campaign/spatial_dispersed_loop.h"
#include "unthrottled/controller/spatial_flight.h"
#include "unthrottled/controller/spatial_integral_action.h"

namespace unthrottled::spatial {
namespace {

using testing::scientific;

FlightSetup windy_hover(PlantModel model) {
  FlightSetup s = testing::spatial_setup(model);
  s.plant.force = Eigen::Vector3d(0.3, -0.25, 0.2);
  s.reference = hover_reference(s.plant, Eigen::Vector3d(0.0, 0.0, 2.0));  // clear of the ground
  s.initial_state = upright_at_rest(Eigen::Vector3d(0.3, 0.2, 2.2));
  s.options.t_max = 30.0;
  s.integral = std::make_shared<const IntegralAction>(
      integral_action_lqr(s.plant, testing::spatial_q(), testing::spatial_r(), Integrals(0.1, 0.1, 1.0)));
  return s;
}

DispersedClosedLoop dispersed(const FlightSetup& s, bool integral) {
  DispersedClosedLoop loop;
  loop.plant = s.plant;
  loop.law = s.law;
  loop.reference = s.reference;
  if (s.model == PlantModel::kActuator) loop.actuator = s.actuator;
  if (integral) loop.integral = s.integral;
  loop.control_period = s.options.step;
  return loop;
}

std::vector<DispersedSample> fly_trace(const DispersedClosedLoop& loop, const FlightSetup& s) {
  std::vector<DispersedSample> trace;
  RunRandom random(1, 0);  // no noise is drawn
  fly_dispersed(loop, s.initial_state, s.options, SensorNoise{}, 0, &random, nullptr, &trace);
  return trace;
}

// The mean position over the last oscillation period minus the setpoint.
Eigen::Vector3d final_offset(const FlightSetup& s, const std::vector<DispersedSample>& trace) {
  const int per_period = static_cast<int>(std::lround(2.0 * 3.141592653589793 / s.law.omega / s.options.step));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < per_period; ++i) sum += trace[trace.size() - 1 - i].x.segment<3>(state::kPx);
  return sum / per_period - s.reference.r.segment<3>(error::kPx);
}

// Without noise or delay the dispersed flight differs from the continuous one only by the
// command held over each step and the integrators' forward Euler: both O(h). Measured
// worst position differences 2.8e-3 m (full) and 3.4e-2 m (actuator) over 30 s at
// h = 1/600 s, 1.4e-3 m and 1.4e-2 m at h / 2: first order (ratios 2.0 and 2.4).
TEST(SpatialDispersedIntegralAction, FollowsTheContinuousIntegralFlightToFirstOrderInTheStep) {
  for (PlantModel model : {PlantModel::kFull, PlantModel::kActuator}) {
    double worst[2] = {0.0, 0.0};
    for (int halving = 0; halving < 2; ++halving) {
      FlightSetup s = windy_hover(model);
      s.options.step /= (1 << halving);
      const FlightRecord continuous = fly(s);
      const std::vector<DispersedSample> trace = fly_trace(dispersed(s, true), s);
      ASSERT_GE(trace.size(), continuous.x.size() - 1) << to_string(model);
      for (size_t k = 0; k + 1 < continuous.x.size(); ++k)
        worst[halving] = std::max(worst[halving], (trace[k].x.segment<3>(state::kPx) -
                                                   continuous.x[k].segment<3>(state::kPx)).cwiseAbs().maxCoeff());
    }
    RecordProperty(std::string(to_string(model)) + "_difference", scientific(worst[0]));
    RecordProperty(std::string(to_string(model)) + "_difference_half_step", scientific(worst[1]));
    EXPECT_LT(worst[0], model == PlantModel::kFull ? 5e-3 : 5e-2) << to_string(model);
    EXPECT_GT(worst[0] / worst[1], 1.7) << to_string(model);  // first order: 2
    EXPECT_LT(worst[0] / worst[1], 2.7) << to_string(model);
  }
}

// A two-axis misalignment with the wind in the full model: the plain law holds an offset
// in every axis, the integrators of the dispersed law remove it (measured period means
// 7.9e-6 m horizontal, 6.8e-10 m vertical after 120 s; bounds 1e-4 m and 1e-8 m against a
// plain offset of 2.3e-2 m or more in each axis).
TEST(SpatialDispersedIntegralAction, RemovesTheOffsetOfWindAndMisalignment) {
  FlightSetup s = windy_hover(PlantModel::kFull);
  s.options.t_max = 120.0;  // the integral design's slowest pole -0.229 1/s: e^-27 of the offset left
  s.plant.misalignment = Eigen::Vector2d(0.004, -0.003);
  const Eigen::Vector3d plain = final_offset(s, fly_trace(dispersed(s, false), s));
  const Eigen::Vector3d removed = final_offset(s, fly_trace(dispersed(s, true), s));
  RecordProperty("plain_offset", scientific(plain.cwiseAbs().minCoeff()));
  RecordProperty("integral_offset", scientific(removed.cwiseAbs().maxCoeff()));
  EXPECT_GT(plain.cwiseAbs().minCoeff(), 0.02) << plain.transpose();
  EXPECT_LT(removed.head<2>().cwiseAbs().maxCoeff(), 1e-4) << removed.transpose();
  EXPECT_LT(std::abs(removed[2]), 1e-8) << removed.transpose();
}

}  // namespace
}  // namespace unthrottled::spatial
