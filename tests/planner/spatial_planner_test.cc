// The spatial planner (planner/spatial_transcription.h): its exact derivatives against
// central differences; in the x-z plane it returns the planar plan; rotating the problem
// about the vertical rotates the plan; the plan re-integrated with sim's spatial averaged
// dynamics under the transcription's input polynomials stays within the transcription's
// error, and its constraints hold between the points.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/planner/spatial_transcription_detail.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/simulate.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "planner_test_support.h"
#include "spatial_planner_test_support.h"
#include "spatial_test_support.h"

namespace unthrottled::spatial {
namespace {

using testing::kSource;
using testing::lifted;
using testing::scientific;

// The paper's minimum-time landing (scenarios/paper_landing_min_time.yaml) and its LQR guess.
struct PlanarCase {
  unthrottled::PlanProblem problem;
  unthrottled::GuessTrajectory guess;
};
PlanarCase planar_case() {
  const Scenario s = load_scenario(kSource + "/scenarios/paper_landing_min_time.yaml");
  return {scenario_plan_problem(s), scenario_lqr_guess(s)};
}

// The planner's attitude (tilt vector s, roll psi) moves as the quaternion it stands for:
// d/dt attitude_quaternion(s, psi) along (s', psi') = the quaternion kinematics q' = q (x)
// (0, w) / 2 of sim's dynamics, by central differences (step 1e-6: measured 3.1e-11),
// on both sides of the tilt functions' series threshold and at roll beyond pi; and the
// jets' quaternion is sim's attitude_quaternion.
TEST(SpatialPlanner, PlanStateKinematicsMatchTheQuaternion) {
  const PlanProblem p = lifted(planar_case().problem);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0, quaternion = 0.0;
  for (double tilt : {0.0, 0.004, 0.03, 0.035, 0.4, 1.2}) {
    for (int trial = 0; trial < 4; ++trial) {
      planner_detail::PointVariables<double> v;
      v.x.setZero();
      const double heading = 3.0 * unit(rng);
      v.x[plan_state::kSx] = tilt * std::cos(heading);
      v.x[plan_state::kSy] = tilt * std::sin(heading);
      v.x[plan_state::kRoll] = 4.0 * unit(rng);
      for (int i = 0; i < 3; ++i) v.x[plan_state::kWx + i] = unit(rng);
      v.delta_bar_1 = v.delta_bar_2 = v.amplitude_squared = 0.0;
      const PlanState rate = planner_detail::point_dynamics(v, p, p.factor_model());
      const double h = 1e-6;
      const State ahead = spatial_state_of(v.x + h * rate), behind = spatial_state_of(v.x - h * rate);
      const State x = spatial_state_of(v.x);
      const State f = averaged_dynamics<double>(x, hover_input(p.vehicle), p.vehicle);
      const Eigen::Vector4d numeric = (ahead - behind).segment<4>(state::kQw) / (2.0 * h);
      worst = std::max(worst, (numeric - f.segment<4>(state::kQw)).cwiseAbs().maxCoeff());
      quaternion = std::max(quaternion, (planner_detail::spatial_state(v.x) - x).cwiseAbs().maxCoeff());
    }
  }
  RecordProperty("kinematics_difference", scientific(worst));
  EXPECT_LT(worst, 3e-10);
  EXPECT_LT(quaternion, 1e-15);
}

TEST(SpatialPlanner, SparseJacobianAndHessianMatchCentralDifferences) {
  const PlanarCase c = planar_case();
  for (TranscriptionMethod method : {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    for (ThrustFactorModel model : {ThrustFactorModel(ThrustFactorModel::kPaper), ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
      PlanProblem p = lifted(c.problem);
      p.settings.transcription = method;
      p.settings.segments = 3;
      p.settings.objective = PlanObjective::kWeightedSum;
      p.thrust_factor_model = model;
      const Transcription tr(p, lifted(c.guess));
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      Eigen::VectorXd z(tr.variables()), lambda(tr.constraints());
      for (int i = 0; i < z.size(); ++i) z[i] = 0.3 * unit(rng);
      for (int j = 0; j < tr.points(); ++j) {
        double* b = z.data() + Transcription::kStride * j;
        if (j % 3 == 0) {  // below the tilt functions' series threshold |s| = 0.032 rad too
          b[plan_state::kSx] = 0.01 * unit(rng);
          b[plan_state::kSy] = 0.01 * unit(rng);
        }
        b[Transcription::kAmplitudeSquared] = 0.06 + 0.03 * unit(rng);  // A near 0.25 rad
      }
      z[tr.tf_index()] = 3.0;
      for (int i = 0; i < lambda.size(); ++i) lambda[i] = unit(rng);
      const testing::TranscriptionDerivatives d = testing::transcription_derivatives(tr, z, 0.7, lambda);
      const double jacobian = testing::relative_error(d.jacobian, d.jacobian_numeric);
      const double hessian = testing::relative_error(d.hessian, d.hessian_numeric);
      const double gradient = testing::relative_error(d.gradient, d.gradient_numeric);
      RecordProperty(std::string("errors_") + to_string(method),
                     scientific(jacobian) + " " + scientific(hessian) + " " + scientific(gradient));
      EXPECT_LT(jacobian, 3e-10) << to_string(method);
      EXPECT_TRUE(d.hessian_lower);
      EXPECT_LT(hessian, 1.5e-9) << to_string(method);
      EXPECT_LT(gradient, 5e-10) << to_string(method);
      EXPECT_TRUE(d.unique_entries);
    }
  }
}

// The solvers pass evaluate_points' values (PointValues::model) to the calls at the same z:
// constraints, Jacobian and Hessian from them are those each call evaluates alone, bit for
// bit, and values of another z, or without the jets where the jets are needed, are not used.
TEST(SpatialPlanner, PointValuesServeOnlyTheirOwnIterate) {
  const PlanarCase c = planar_case();
  PlanProblem p = lifted(c.problem);
  p.settings.segments = 3;
  p.settings.objective = PlanObjective::kWeightedSum;
  p.initial_state[state::kPy] = 0.5;  // out of the plane: every curved variable in play
  p.initial_state[state::kWz] = 0.2;
  const Transcription tr(p, lifted(c.guess));
  const Eigen::VectorXd z = tr.initial_point(unthrottled::GuessTrajectory{});
  Eigen::VectorXd other = z;
  for (int j = 1; j < tr.points(); ++j) other[Transcription::kStride * j + plan_state::kSx] += 0.01;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd lambda(tr.constraints());
  for (int i = 0; i < lambda.size(); ++i) lambda[i] = unit(rng);
  struct Values {
    std::vector<double> g, jacobian, hessian;
  };
  auto values = [&](const Eigen::VectorXd& at, const PointValues* points) {
    Values v{std::vector<double>(tr.constraints()), std::vector<double>(tr.jacobian_nonzeros()),
             std::vector<double>(tr.hessian_nonzeros())};
    tr.constraint_values(at.data(), v.g.data(), points);
    tr.jacobian_values(at.data(), v.jacobian.data(), points);
    tr.hessian_values(at.data(), 0.7, lambda.data(), v.hessian.data(), points);
    return v;
  };
  const Values alone = values(z, nullptr), alone_other = values(other, nullptr);
  ASSERT_NE(alone.jacobian, alone_other.jacobian);  // the stale values would show
  ASSERT_NE(alone.hessian, alone_other.hessian);
  PointValues at_z, at_other, without_jets;
  tr.evaluate_points(z.data(), true, &at_z);
  tr.evaluate_points(other.data(), true, &at_other);
  tr.evaluate_points(z.data(), false, &without_jets);
  for (const PointValues* points : {&at_z, &at_other, &without_jets}) {
    const Values v = values(z, points);
    EXPECT_EQ(v.g, alone.g);
    EXPECT_EQ(v.jacobian, alone.jacobian);
    EXPECT_EQ(v.hessian, alone.hessian);
  }
  tr.evaluate_points(z.data(), true, &without_jets);  // the jets added to values at z
  EXPECT_EQ(values(z, &without_jets).hessian, alone.hessian);
}

unthrottled::PlanProblem planar_problem(const std::string& scenario, TranscriptionMethod method) {
  unthrottled::PlanProblem p = scenario_plan_problem(load_scenario(kSource + "/scenarios/" + scenario));
  p.settings.transcription = method;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  p.settings.tolerance = 1e-10;
  return p;
}

// In the x-z plane the spatial problem is the planar one (same collocation, same feasible
// set): both solvers' plans agree. Measured: objective 7e-13 .. 2e-10 relative, states
// 2e-9 .. 4e-8 (the two stop at different iterates within tolerance 1e-10), out of plane
// exactly 0.
TEST(SpatialPlanner, PlanarEmbeddingReturnsThePlanarPlan) {
  for (const char* scenario : {"paper_landing.yaml", "paper_landing_min_effort.yaml"}) {
    for (TranscriptionMethod method : {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
      const unthrottled::PlanProblem planar = planar_problem(scenario, method);
      const unthrottled::GuessTrajectory guess = scenario_lqr_guess(load_scenario(kSource + "/scenarios/" + scenario));
      const unthrottled::PlanResult expected = solve_plan(planar, guess);
      ASSERT_EQ(expected.status, PlanStatus::kSolved);
      const PlanResult r = solve_plan(lifted(planar), lifted(guess));
      ASSERT_EQ(r.status, PlanStatus::kSolved) << scenario << " " << r.final_attempt().message;
      EXPECT_EQ(r.trajectory.x.size(), expected.trajectory.x.size());
      const testing::EmbeddingDifferences e = testing::embedding_differences(r, expected);
      const std::string tag = std::string(scenario) + " " + to_string(method);
      RecordProperty(tag, scientific(e.objective) + " " + scientific(e.states) + " " + scientific(e.out_of_plane));
      EXPECT_LT(e.objective, 1e-8) << tag;
      EXPECT_LT(e.states, 1e-6) << tag;
      EXPECT_EQ(e.out_of_plane, 0.0) << tag;
    }
  }
}

// A landing out of the plane: paper_landing's problem started 1.5 m to the side, moving
// sideways and rolling at 0.2 rad/s (roll is free: it winds on through the plan).
PlanProblem out_of_plane_problem(int segments) {
  unthrottled::PlanProblem planar = planar_problem("paper_landing.yaml", TranscriptionMethod::kHermiteSimpson);
  planar.settings.segments = segments;
  PlanProblem p = lifted(planar);
  p.initial_state[state::kPy] = 1.5;
  p.initial_state[state::kVy] = -0.4;
  p.initial_state[state::kWz] = 0.2;
  return p;
}

PlanResult plan_out_of_plane(const PlanProblem& p) {
  const PlanResult r = solve_plan(p, straight_line_guess(p));
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message;
  return r;
}

// Rotating the problem about the vertical by alpha rotates the plan: p, v and the tilt
// vector turn by alpha, the roll grows by alpha, the body rates and the gimbal inputs (body
// axes) stay. Measured: 2.4e-9 (states) and 1.1e-9 (inputs) between the two solves.
TEST(SpatialPlanner, RotatingTheProblemAboutTheVerticalRotatesThePlan) {
  const PlanProblem p = out_of_plane_problem(30);
  const double alpha = 0.7;
  const PlanResult a = plan_out_of_plane(p), b = plan_out_of_plane(testing::rotated_problem(p, alpha));
  ASSERT_EQ(a.trajectory.plan_x.size(), b.trajectory.plan_x.size());
  const auto [states, inputs] = testing::rotation_differences(a.trajectory, b.trajectory, alpha);
  RecordProperty("rotation_differences", scientific(states) + " " + scientific(inputs));
  EXPECT_LT(states, 1e-7);
  EXPECT_LT(inputs, 1e-7);
  EXPECT_GT(std::abs(a.trajectory.plan_x.back()[plan_state::kRoll] - a.trajectory.plan_x.front()[plan_state::kRoll]), 0.5);
}

// The averaged model flown open loop on a plan's inputs.
struct PlannedInputs {
  static constexpr int kDim = kStateDim;
  using Vector = State;
  const PlannedTrajectory* plan;
  Vehicle v;
  Vector derivative(double t, const Vector& x) const { return averaged_dynamics<double>(x, plan->input_at(t), v); }
};

// Each segment of the plan re-integrated by RK4 (40 steps) with sim's spatial averaged
// dynamics (the quaternion state) under the plan's inputs, from the plan's state at its
// start, ends at the plan's next node within the transcription's local error, which falls
// with the segment length as a fourth-order method's: measured max 3.7e-3 (30 segments) and
// 2.1e-4 m/s (60), ratio 17.6, both in the first segments' horizontal velocity, where the
// inputs turn fastest. (The whole flight re-integrated open loop drifts by ~0.1 m, the
// planar plans' as much: the lateral motion is four integrators of the gimbal angle.) The
// inputs keep their bounds between the points by construction, the tilt within 1e-6 rad.
TEST(SpatialPlanner, ReintegratedSegmentsEndWithinTheTranscriptionError) {
  double errors[2];
  int k = 0;
  for (int segments : {30, 60}) {
    const PlanProblem p = out_of_plane_problem(segments);
    const PlanResult r = plan_out_of_plane(p);
    const PlannedTrajectory& plan = r.trajectory;
    const double h = plan.tf / segments;
    double worst = 0.0, tilt_excess = 0.0, coupling = 0.0;
    for (int seg = 0; seg < segments; ++seg) {
      SimulationOptions o;
      o.step = h / 40.0;
      o.t_max = (seg + 1) * h;
      o.stop_at_touchdown = false;
      const int a = plan.transcription == TranscriptionMethod::kHermiteSimpson ? 2 * seg : seg;
      const int b = plan.transcription == TranscriptionMethod::kHermiteSimpson ? a + 2 : a + 1;
      const auto flight = simulate(PlannedInputs{&plan, p.vehicle}, seg * h, plan.x[a], o);
      const State d = flight.x.back() - plan.x[b];
      worst = std::max(worst, d.cwiseAbs().maxCoeff());
      for (std::size_t i = 0; i < flight.t.size(); ++i) {
        tilt_excess = std::max(tilt_excess, tilt_angle(plan.state_at(flight.t[i])) - p.settings.theta_max);
        const Input u = plan.input_at(flight.t[i]);
        const double amplitude = oscillation_amplitude(u[input::kThrustIncrement], p.vehicle.thrust, p.factor_model());
        coupling = std::max(coupling, amplitude + Gimbal(u[0], u[1]).norm() - p.vehicle.delta_max);
      }
    }
    RecordProperty("segment_error_" + std::to_string(segments), scientific(worst));
    errors[k++] = worst;
    EXPECT_LT(tilt_excess, 1e-6) << segments;
    EXPECT_LT(coupling, 1e-12) << segments;
  }
  EXPECT_LT(errors[1], 5e-4);
  EXPECT_GT(errors[0] / errors[1], 8.0);  // 16 for a fourth-order local error
}

}  // namespace
}  // namespace unthrottled::spatial
