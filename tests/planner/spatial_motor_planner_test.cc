// The spatial planner with a solid motor (planner/spatial_motor_phase.h,
// spatial_transcription.h) against independent checks: the exact coast against sim's
// spatial dynamics integrated without thrust; the exact derivatives, the ignition time's
// and the powered duration's columns included, against central differences; in the x-z
// plane the planar motor plan (scenarios/solid_landing.yaml's problem lifted); rotating the
// problem about the vertical rotates the plan; the powered segments re-integrated with sim's
// spatial averaged dynamics at the motor's T(t), m(t), J(t) (spatial::vehicle_at).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/spatial_motor_phase.h"
#include "unthrottled/planner/spatial_transcription.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "planner_test_support.h"
#include "spatial_planner_test_support.h"
#include "spatial_test_support.h"

namespace unthrottled::spatial {
namespace {

using testing::kSource;
using testing::lifted;
using testing::scientific;

// solid_landing.yaml's planar problem (a 2.4 kg lander on the AeroTech G25, inertia scaled
// with the mass; its objective is centered) with `objective`.
unthrottled::PlanProblem solid_planar(PlanObjective objective, TranscriptionMethod method) {
  unthrottled::PlanProblem p = scenario_plan_problem(load_scenario(kSource + "/scenarios/solid_landing.yaml"));
  p.settings.objective = objective;
  p.settings.regularization = objective == PlanObjective::kMinTime ? 0.1 : 0.0;
  p.settings.transcription = method;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  p.settings.tolerance = 1e-10;
  return p;
}

// The lifted solid problem moved out of the plane: 0.7 m to the side, drifting back, spinning
// about the roll axis at 0.2 rad/s (a principal axis: the exact coast holds), in a wind.
PlanProblem out_of_plane_solid(PlanObjective objective, int segments) {
  unthrottled::PlanProblem planar = solid_planar(objective, TranscriptionMethod::kHermiteSimpson);
  planar.settings.segments = segments;
  PlanProblem p = lifted(planar);
  p.initial_state[state::kPy] = 0.7;
  p.initial_state[state::kVy] = -0.3;
  p.initial_state[state::kWz] = 0.2;
  p.vehicle.force = Eigen::Vector3d(0.15, -0.1, 0.2);
  return p;
}

// sim's spatial averaged dynamics with no thrust (the motor not yet lit).
struct Unpowered {
  using Vector = State;
  Vehicle v;
  Vector derivative(double, const Vector& x) const {
    return averaged_dynamics<double, double>(x, Input::Zero(), v, Propulsion<double>{0.0, v.mass, v.inertia});
  }
};

// The exact coast is sim's unpowered flight: RK4 (1 ms steps over 2 s) of the spatial
// averaged dynamics at T = 0 from states turning about the pitch axis (the planar coast),
// spinning about the roll axis tilted, and turning about a transverse axis of the
// axisymmetric body, in a wind, ends where coast_state says within 1e-10 (measured 6.6e-13,
// RK4's own error); coast_point's time derivatives match central differences of its state
// (step 1e-5 s: measured 7.7e-11 (rate), 4.7e-11 (curvature)). Body rates off the principal
// axes, or a roll-torque disturbance, are refused: the body would nutate.
TEST(SpatialMotorPlanner, CoastIsSimsFlightWithoutThrust) {
  const Vehicle loaded = axisymmetric(unthrottled::paper_vehicle(), testing::kRollInertia);
  struct Start {
    Eigen::Vector2d tilt;
    double roll;
    Eigen::Vector3d w;
  };
  const Start starts[] = {{{0.0, -0.1}, 0.0, {0.0, -0.3, 0.0}},
                          {{0.1, 0.05}, 0.3, {0.0, 0.0, 0.8}},
                          {{0.05, -0.1}, -2.9, {0.2, -0.15, 0.0}}};
  double worst = 0.0, rate = 0.0, curvature = 0.0;
  for (const Start& start : starts) {
    PlanProblem p;
    p.vehicle = loaded;
    p.vehicle.force = Eigen::Vector3d(0.3, -0.2, 0.5);
    p.initial_state.segment<3>(state::kPx) = Eigen::Vector3d(-2.0, 1.0, 20.0);
    p.initial_state.segment<3>(state::kVx) = Eigen::Vector3d(1.0, -0.5, -10.0);
    p.initial_state.segment<4>(state::kQw) = attitude_quaternion(start.tilt, start.roll);
    p.initial_state.segment<3>(state::kWx) = start.w;
    EXPECT_EQ(coast_problem(p), "");
    const Unpowered flight{p.vehicle};
    State x = p.initial_state;
    const int steps = 2000;
    const double h = 2.0 / steps;
    for (int i = 0; i < steps; ++i) x = rk4_step(flight, i * h, x, h, flight.derivative(i * h, x));
    worst = std::max(worst, (coast_state(p.initial_state, 2.0, coast_acceleration(p.vehicle)) - x).cwiseAbs().maxCoeff());
    for (double t : {0.4, 1.7}) {
      const double step = 1e-5;
      const CoastPoint c = coast_point(p, t), ahead = coast_point(p, t + step), behind = coast_point(p, t - step);
      rate = std::max(rate, ((ahead.x - behind.x) / (2.0 * step) - c.rate).cwiseAbs().maxCoeff());
      curvature = std::max(curvature, ((ahead.rate - behind.rate) / (2.0 * step) - c.curvature).cwiseAbs().maxCoeff());
    }
  }
  RecordProperty("coast_errors", scientific(worst) + " " + scientific(rate) + " " + scientific(curvature));
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(rate, 1e-9);
  EXPECT_LT(curvature, 1e-9);

  PlanProblem nutating = lifted(solid_planar(PlanObjective::kMinEffort, TranscriptionMethod::kHermiteSimpson));
  nutating.initial_state[state::kWx] = 0.3;
  nutating.initial_state[state::kWz] = 0.2;
  EXPECT_NE(coast_problem(nutating), "");
  EXPECT_THROW(Transcription(nutating, ignition_guess(nutating)), std::invalid_argument);
  PlanProblem torqued = lifted(solid_planar(PlanObjective::kMinEffort, TranscriptionMethod::kHermiteSimpson));
  torqued.vehicle.roll_torque = 1e-3;
  EXPECT_NE(coast_problem(torqued), "");
}

// The exact sparse derivatives with a motor against central differences (test support's
// transcription_derivatives, h = 1e-6 max(1, |z_i|)), out of the plane, at a random point
// with the powered duration near 2.3 s and the ignition near 0.8 s, for both transcriptions,
// the objectives with a motor term (the effort's T(tau), m(tau), the centered target
// -k T(tau) / 2 and the touchdown time), both factor shapes; the columns of t_p and t_ign on
// their own. Measured: 6.6e-11 (Jacobian), 5.1e-10 (Hessian), 4.0e-10 (gradient), 2.8e-10
// and 4.2e-10 (the t_p, t_ign columns); bounds ~10x. The points avoid the
// G25's knots (and the blends' ends) by more than the step with the fixed seeds, where T''
// jumps and the differences would not converge (planner test PlannerMotorDerivatives).
TEST(SpatialMotorPlanner, SparseJacobianAndHessianMatchCentralDifferences) {
  unsigned seed = 21;
  double worst[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (TranscriptionMethod method : {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
    for (PlanObjective objective : {PlanObjective::kWeightedSum, PlanObjective::kMinTime, PlanObjective::kCentered}) {
      for (ThrustFactorModel model : {ThrustFactorModel(ThrustFactorModel::kPaper), ThrustFactorModel(ThrustFactorModel::kBessel, 1.37)}) {
        PlanProblem p = out_of_plane_solid(objective, 3);
        p.settings.transcription = method;
        p.settings.time_weight = 0.5;
        p.thrust_factor_model = model;
        const Transcription tr(p, ignition_guess(p));
        ASSERT_TRUE(tr.has_motor());
        std::mt19937 rng(seed++);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        Eigen::VectorXd z(tr.variables()), lambda(tr.constraints());
        for (int i = 0; i < z.size(); ++i) z[i] = 0.3 * unit(rng);
        for (int j = 0; j < tr.points(); ++j) {
          double* b = z.data() + Transcription::kStride * j;
          if (j % 3 == 0) b[plan_state::kSx] = 0.01 * unit(rng), b[plan_state::kSy] = 0.01 * unit(rng);
          b[Transcription::kAmplitudeSquared] = 0.06 + 0.03 * unit(rng);
        }
        z[tr.tf_index()] = 2.3 + 0.2 * unit(rng);
        z[tr.ignition_index()] = 0.8 + 0.3 * unit(rng);
        for (int i = 0; i < lambda.size(); ++i) lambda[i] = unit(rng);
        const testing::TranscriptionDerivatives d = testing::transcription_derivatives(tr, z, 0.7, lambda);
        const std::string tag = std::string(to_string(method)) + " " + to_string(objective);
        const double errors[5] = {testing::relative_error(d.jacobian, d.jacobian_numeric),
                                  testing::relative_error(d.hessian, d.hessian_numeric),
                                  testing::relative_error(d.gradient, d.gradient_numeric), 0.0, 0.0};
        for (int k = 0; k < 3; ++k) worst[k] = std::max(worst[k], errors[k]);
        for (int col : {tr.tf_index(), tr.ignition_index()}) {
          worst[3] = std::max(worst[3], testing::relative_error(d.jacobian.col(col), d.jacobian_numeric.col(col)));
          worst[4] = std::max(worst[4], testing::relative_error(d.hessian.col(col), d.hessian_numeric.col(col)));
          EXPECT_GT(d.jacobian_numeric.col(col).cwiseAbs().maxCoeff(), 1e-3) << tag << " column " << col;
          EXPECT_GT(d.hessian_numeric.col(col).cwiseAbs().maxCoeff(), 1e-3) << tag << " column " << col;
        }
        EXPECT_TRUE(d.hessian_lower) << tag;
        EXPECT_TRUE(d.unique_entries) << tag;
      }
    }
  }
  RecordProperty("errors", scientific(worst[0]) + " " + scientific(worst[1]) + " " + scientific(worst[2]) + " " +
                               scientific(worst[3]) + " " + scientific(worst[4]));
  EXPECT_LT(worst[0], 1e-9);  // Jacobian
  EXPECT_LT(worst[1], 5e-9);  // Hessian
  EXPECT_LT(worst[2], 5e-9);  // objective gradient
  EXPECT_LT(worst[3], 5e-9);  // the t_p and t_ign columns of the Jacobian
  EXPECT_LT(worst[4], 5e-9);  // and of the Hessian
}

// In the x-z plane the spatial motor problem is the planar one (same collocation, coast and
// feasible set): solid_landing.yaml's problem (its centered objective) solved by both
// planners from the planar ignition guess gives the planar plan. Measured: objective 3.0e-9
// relative, states 3.1e-8, ignition time 2.5e-11 s (both transcriptions; the two stop at
// different iterates within tolerance 1e-10); out of plane exactly 0. (Min time and min
// effort drive this plan to A = delta_max with delta_bar = 0, the apex of the round gimbal
// cone, where the spatial coupling row has no gradient: neither solver converges there.)
TEST(SpatialMotorPlanner, PlanarEmbeddingReturnsThePlanarMotorPlan) {
  for (PlanObjective objective : {PlanObjective::kCentered}) {
    for (TranscriptionMethod method : {TranscriptionMethod::kHermiteSimpson, TranscriptionMethod::kTrapezoidal}) {
      const unthrottled::PlanProblem planar = solid_planar(objective, method);
      const unthrottled::GuessTrajectory guess = unthrottled::ignition_guess(planar);
      const unthrottled::PlanResult expected = solve_plan(planar, guess);
      const std::string tag = std::string(to_string(objective)) + " " + to_string(method);
      ASSERT_EQ(expected.status, PlanStatus::kSolved) << tag << " " << expected.most_violated;
      const PlanResult r = solve_plan(lifted(planar), lifted(guess));
      ASSERT_EQ(r.status, PlanStatus::kSolved) << tag << " " << r.final_attempt().message << " " << r.most_violated;
      EXPECT_EQ(r.trajectory.x.size(), expected.trajectory.x.size());
      const testing::EmbeddingDifferences e = testing::embedding_differences(r, expected);
      RecordProperty(tag, scientific(e.objective) + " " + scientific(e.states) + " " + scientific(e.ignition) + " " +
                              scientific(e.out_of_plane));
      EXPECT_LT(e.objective, 1e-8) << tag;
      EXPECT_LT(e.states, 1e-6) << tag;
      EXPECT_LT(e.ignition, 1e-6) << tag;
      EXPECT_EQ(e.out_of_plane, 0.0) << tag;
      EXPECT_GT(r.trajectory.ignition_time, 0.1) << tag;  // a coast is planned
    }
  }
}

PlanResult plan_from_ignition_guess(const PlanProblem& p) {
  const PlanResult r = solve_plan(p, ignition_guess(p));
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message << " " << r.most_violated;
  return r;
}

// Rotating a motor problem about the vertical by alpha rotates the plan: p, v, the tilt
// vector and the wind turn by alpha, the roll grows by alpha, the body rates, the gimbal
// inputs and the ignition time stay. Measured: 1.9e-9 (states), 5.8e-8 (inputs, N for dT),
// 1.2e-10 s (ignition) between the two solves.
TEST(SpatialMotorPlanner, RotatingAMotorProblemAboutTheVerticalRotatesThePlan) {
  const PlanProblem p = out_of_plane_solid(PlanObjective::kCentered, 30);
  const double alpha = 0.7;
  const PlanResult a = plan_from_ignition_guess(p), b = plan_from_ignition_guess(testing::rotated_problem(p, alpha));
  ASSERT_EQ(a.trajectory.plan_x.size(), b.trajectory.plan_x.size());
  const auto [states, inputs] = testing::rotation_differences(a.trajectory, b.trajectory, alpha);
  const double ignition = std::abs(a.trajectory.ignition_time - b.trajectory.ignition_time);
  RecordProperty("rotation_differences", scientific(states) + " " + scientific(inputs) + " " + scientific(ignition));
  EXPECT_LT(states, 1e-7);
  EXPECT_LT(inputs, 3e-7);
  EXPECT_LT(ignition, 1e-8);
  EXPECT_GT(a.trajectory.ignition_time, 0.1);
  EXPECT_GT(std::abs(a.trajectory.plan_x.back()[plan_state::kPy]), 0.0);
}

// A motor whose thrust falls linearly from 40 N to 34 N over 5 s, burning 0.1 kg: T, m and J
// are smooth over the powered phase (the curve's one interior knot lies past burnout -
// margin), so the collocation keeps its order there.
Motor ramp_motor() {
  ThrustCurve c;
  c.name = "RAMP";
  c.propellant_mass = 0.1;
  c.loaded_mass = 0.2;
  c.points = {{0.0, 40.0}, {5.0, 34.0}, {5.01, 0.0}};
  return Motor(c, 0.0, true);
}

PlanProblem ramp_problem(int segments) {
  unthrottled::Vehicle planar = unthrottled::paper_vehicle();
  planar.mass = 2.7;
  planar.inertia = 0.11;
  PlanProblem p;
  p.vehicle = axisymmetric(planar, testing::kRollInertia);
  p.motor = ramp_motor();
  p.vehicle.thrust = p.motor->total_impulse() / p.motor->burn_time();
  p.initial_state = upright_at_rest(Eigen::Vector3d(-3.0, 1.5, 30.0));
  p.initial_state.segment<3>(state::kVx) = Eigen::Vector3d(0.4, -0.3, -12.0);
  p.initial_state[state::kWz] = 0.2;
  p.settings.segments = segments;
  p.settings.objective = PlanObjective::kCentered;
  p.settings.tf_min = 0.5;
  p.settings.tf_max = 4.0;
  return p;
}

// The averaged model flown open loop on a motor plan's inputs, the motor lit at the planned
// ignition (sim's spatial::vehicle_at: T(t), m(t), Jx, Jy, Jz scaled with m).
struct LitPlan {
  using Vector = State;
  const PlannedTrajectory* plan;
  Motor motor;
  Vehicle loaded;
  Vector derivative(double t, const Vector& x) const {
    return averaged_dynamics<double>(x, plan->input_at(t), vehicle_at(motor, loaded, t));
  }
};

// Each powered segment of a motor plan re-integrated by RK4 (40 steps) with sim's spatial
// averaged dynamics at the motor's T(t), m(t), J(t), from the plan's state at its start,
// ends at the next node within the transcription's local error, falling at least as fast as
// a fourth-order method's with the segment length: measured 1.5e-4 (30 segments) and 3.7e-6
// (60), ratio 40. The coast, RK4 without thrust from the initial state (2000 steps), ends at
// the plan's first point within 1e-9 (measured 1.7e-12: the coast rows hold to the solver's
// 1e-10).
TEST(SpatialMotorPlanner, ReintegratedMotorSegmentsEndWithinTheTranscriptionError) {
  double errors[2];
  int k = 0;
  for (int segments : {30, 60}) {
    const PlanProblem p = ramp_problem(segments);
    const PlanResult r = plan_from_ignition_guess(p);
    const PlannedTrajectory& plan = r.trajectory;
    ASSERT_GT(plan.ignition_time, 0.1);
    const LitPlan flight{&plan, p.motor->with_ignition_time(plan.ignition_time), p.vehicle};
    const Unpowered coast{p.vehicle};
    State x = p.initial_state;
    const int coast_steps = 2000;
    const double coast_step = plan.ignition_time / coast_steps;
    for (int i = 0; i < coast_steps; ++i)
      x = rk4_step(coast, i * coast_step, x, coast_step, coast.derivative(i * coast_step, x));
    const double coast_error = (x - plan.x.front()).cwiseAbs().maxCoeff();
    const double h = plan.powered_duration() / segments;
    double worst = 0.0;
    for (int seg = 0; seg < segments; ++seg) {
      const int a = plan.transcription == TranscriptionMethod::kHermiteSimpson ? 2 * seg : seg;
      const int b = plan.transcription == TranscriptionMethod::kHermiteSimpson ? a + 2 : a + 1;
      State y = plan.x[a];
      const double step = h / 40.0;
      for (int i = 0; i < 40; ++i) {
        const double t = plan.ignition_time + seg * h + i * step;
        y = rk4_step(flight, t, y, step, flight.derivative(t, y));
      }
      worst = std::max(worst, (y - plan.x[b]).cwiseAbs().maxCoeff());
    }
    RecordProperty("segment_error_" + std::to_string(segments), scientific(worst) + " coast " + scientific(coast_error));
    EXPECT_LT(coast_error, 1e-9) << segments;
    errors[k++] = worst;
  }
  EXPECT_LT(errors[1], 5e-4);
  EXPECT_GT(errors[0] / errors[1], 8.0);  // 16 for a fourth-order local error
}

// A motor problem that cannot land (ignition no earlier than 0.3 s before the coast meets
// the ground, from 10 m/s down) is reported as not solved, with its worst row named; the
// motor's own rows and variables have names that say what they are.
TEST(SpatialMotorPlanner, InfeasibleMotorProblemNamesTheMostViolatedRow) {
  PlanProblem p = out_of_plane_solid(PlanObjective::kCentered, 20);
  const double contact = ignition_window(p).upper;
  p.settings.ignition_time_min = contact - 0.3;
  const PlanResult r = solve_plan(p, ignition_guess(p));
  EXPECT_NE(r.status, PlanStatus::kSolved);
  EXPECT_GT(r.max_violation, 1e-3);
  EXPECT_FALSE(r.most_violated.empty());
  RecordProperty("most_violated", r.most_violated + " " + scientific(r.max_violation));
  const Transcription tr(p, ignition_guess(p));
  EXPECT_EQ(tr.constraint_name(tr.constraints() - kPlanStateDim + plan_state::kPz, nullptr),
            "ignition state on pz = the coast from the initial state");
  EXPECT_NE(tr.variable_name(tr.ignition_index(), nullptr).find("ignition time"), std::string::npos);
  EXPECT_NE(tr.variable_name(tr.tf_index(), nullptr).find("powered duration"), std::string::npos);
}

}  // namespace
}  // namespace unthrottled::spatial
