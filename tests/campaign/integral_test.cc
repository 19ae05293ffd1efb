// Integral action: the augmented LQR design, the exact Jacobian of the augmented
// closed loop, and the hover orbit without static pz offset, Floquet-stable, at 3 and 1 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/integral_action.h"
#include "test_support.h"

namespace unthrottled {
namespace {
Scenario hover_integral() {
  return load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/hover_integral.yaml");
}

FloquetResult hover_orbit(Scenario s, double nu_hz, bool integral) {
  FloquetOptions options;
  options.steps_per_period = std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
  s.controller.nu_hz = nu_hz;
  if (!integral) s.controller.integral_weights.reset();
  s.setpoint = hover_setpoint(s.setpoint);
  const FlightSetup setup =
      scenario_flight(s, PlantModel::kFull, scenario_law(s, gain_matrix(scenario_lqr(s))));
  EXPECT_EQ(static_cast<bool>(setup.integral), integral);
  return floquet_analysis(setup, options);
}

TEST(IntegralAction, AugmentedLqrIsStabilizingWithIntegralGains) {
  const Scenario s = hover_integral();
  ASSERT_TRUE(s.controller.integral_weights);
  const IntegralAction a =
      integral_action_lqr(s.vehicle, s.controller.q_diag, s.controller.r_diag, *s.controller.integral_weights);
  ASSERT_EQ(a.lqr.closed_loop_eigenvalues.size(), kAugmentedDim);
  EXPECT_LT(a.lqr.closed_loop_eigenvalues.real().maxCoeff(), 0.0);
  EXPECT_LT(a.lqr.care_residual, 1e-9);
  // The dT row integrates the altitude error, the delta_bar row the horizontal one.
  EXPECT_GT(std::abs(a.integral_gains(input::kThrustIncrement, 1)), 0.1);
  EXPECT_GT(std::abs(a.integral_gains(input::kDeltaBar, 0)), 0.01);
  EXPECT_NEAR(a.integral_gains(input::kThrustIncrement, 0), 0.0, 1e-9);
}

TEST(IntegralAction, JacobianMatchesCentralDifferences) {
  const Scenario s = hover_integral();
  IntegralClosedLoop loop;
  loop.plant = s.vehicle;
  loop.law = scenario_law(s, gain_matrix(scenario_lqr(s)));
  loop.reference = hover_reference(s.vehicle, s.setpoint);
  loop.integral = integral_action_lqr(s.vehicle, s.controller.q_diag, s.controller.r_diag,
                                      *s.controller.integral_weights);
  IntegralClosedLoop::Vector x;
  x << 0.03, 0.98, -0.02, 0.01, 0.01, 0.05, 0.02, -0.03;
  for (double t : {0.01, 0.07, 0.2}) {
    const auto f = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd {
      return loop.derivative(t, IntegralClosedLoop::Vector(y));
    };
    const Eigen::MatrixXd numeric = testing::numerical_jacobian(f, x);
    // Central differences (h = 1e-6): measured at most 3.2e-11; bound 2e-10.
    EXPECT_LT(testing::relative_error(loop.jacobian(t, x), numeric), 2e-10) << "t = " << t;
  }
}

TEST(IntegralAction, RemovesTheHoverOffsetAndStaysFloquetStable) {
  const Scenario s = hover_integral();
  for (double nu : {3.0, 1.0}) {
    const FloquetResult plain = hover_orbit(s, nu, false);
    const FloquetResult with = hover_orbit(s, nu, true);
    ASSERT_TRUE(plain.orbit_exists) << nu;
    ASSERT_TRUE(with.orbit_exists) << nu;
    EXPECT_EQ(with.multipliers.size(), kAugmentedDim);
    // The integrator zeroes the mean pz error on the orbit up to the orbit's own residual:
    // measured 8.9e-12 m at 3 Hz and 3.0e-10 m at 1 Hz; bound 1e-9 m.
    EXPECT_LT(std::abs(with.hover_pz_offset), 1e-9) << "nu = " << nu;
    EXPECT_TRUE(with.stable) << "nu = " << nu << ": max |mu| = " << with.max_abs_multiplier;
    // The plain law's offset is what the integrator removes.
    EXPECT_GT(std::abs(plain.hover_pz_offset), 10.0 * std::abs(with.hover_pz_offset)) << nu;
    std::printf("nu = %g Hz: pz offset %.3e m without, %.3e m with integral action; max |mu| %.6f / %.6f\n",
                nu, plain.hover_pz_offset, with.hover_pz_offset, plain.max_abs_multiplier,
                with.max_abs_multiplier);
  }
}

}  // namespace
}  // namespace unthrottled
