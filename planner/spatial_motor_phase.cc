#include "unthrottled/planner/spatial_motor_phase.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "unthrottled/planner/spatial_transcription_detail.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled::spatial {

Eigen::Vector3d coast_acceleration(const Vehicle& vehicle) {
  return vehicle.force / vehicle.mass - vehicle.gravity * Eigen::Vector3d::UnitZ();
}

State coast_state(const State& x, double dt, const Eigen::Vector3d& acceleration) {
  State y = turned_in_body(x, dt * Eigen::Vector3d(x.segment<3>(state::kWx)));
  y.segment<3>(state::kPx) += dt * x.segment<3>(state::kVx) + 0.5 * dt * dt * acceleration;
  y.segment<3>(state::kVx) += dt * acceleration;
  return y;
}

std::string coast_problem(const PlanProblem& problem) {
  // Ignition fixed at t = 0 (a re-plan of the rest of a burn): no coast to model.
  if (problem.settings.ignition_time_max <= 0.0) return {};
  const Vehicle& v = problem.vehicle;
  if (v.roll_torque != 0.0) return "the coast before ignition is planned without a roll-torque disturbance";
  const Eigen::Vector3d w = problem.initial_state.segment<3>(state::kWx);
  const Eigen::Vector3d jw = v.inertia.cwiseProduct(w);
  // Relative to |w| |J w|: rounding of the products alone stays below 1e-15 of it.
  if (w.cross(jw).norm() > 1e-12 * w.norm() * jw.norm()) {
    char buffer[200];
    std::snprintf(buffer, sizeof buffer,
                  "the coast before ignition needs the initial body rates along a principal axis "
                  "(|w x J w| = %.3g N m must be 0)",
                  w.cross(jw).norm());
    return buffer;
  }
  return {};
}

CoastPoint coast_point(const PlanProblem& problem, double t) {
  using planner_detail::AttitudeJet;
  using planner_detail::kAttitudeJetCount;
  const Eigen::Vector3d a = coast_acceleration(problem.vehicle);
  const State& x0 = problem.initial_state;
  const PlanState start = plan_state_of(x0);
  CoastPoint c;
  c.x = plan_state_of(coast_state(x0, t, a), start[plan_state::kRoll] + x0[state::kWz] * t);
  // s' and psi' from the planner's kinematics at the coast's state, and their time
  // derivatives through it (w constant): d/dt (s', psi') = d(s', psi')/d(s, psi) (s', psi').
  PlanStateT<AttitudeJet> seeded;
  for (int i = 0; i < kPlanStateDim; ++i)
    seeded[i] = i < plan_state::kSx ? AttitudeJet(c.x[i]) : AttitudeJet::variable(c.x[i], i - plan_state::kSx);
  const planner_detail::AttitudePart<AttitudeJet> part = planner_detail::attitude_part(seeded);
  const AttitudeJet* rates[3] = {&part.sx_rate, &part.sy_rate, &part.roll_rate};
  c.rate.setZero();
  c.curvature.setZero();
  c.rate.segment<3>(plan_state::kPx) = c.x.segment<3>(plan_state::kVx);
  c.rate.segment<3>(plan_state::kVx) = a;
  c.curvature.segment<3>(plan_state::kPx) = a;
  for (int k = 0; k < 3; ++k) c.rate[plan_state::kSx + k] = rates[k]->v;
  for (int k = 0; k < 3; ++k)
    for (int m = 0; m < 3; ++m) c.curvature[plan_state::kSx + k] += rates[k]->g[m] * c.rate[plan_state::kSx + m];
  static_assert(kAttitudeJetCount == 6, "the jets seed s, psi, then w");
  return c;
}

PlanningMotor planning_motor(const PlanProblem& problem) {
  unthrottled::Vehicle loaded;  // the planar motor's J is the scale: J_loaded = 1
  loaded.mass = problem.vehicle.mass;
  loaded.inertia = 1.0;
  return PlanningMotor(*problem.motor, loaded, problem.settings.thrust_smoothing);
}

IgnitionWindow ignition_window(const PlanProblem& problem) {
  const PlannerSettings& s = problem.settings;
  const double az = coast_acceleration(problem.vehicle)[2];
  double contact = std::numeric_limits<double>::infinity();
  if (az < 0.0) {  // pz0 + vz0 t + az t^2 / 2 = 0: the planar coast's root with g = -az
    unthrottled::State vertical = unthrottled::State::Zero();
    vertical[unthrottled::state::kPz] = problem.initial_state[state::kPz];
    vertical[unthrottled::state::kVz] = problem.initial_state[state::kVz];
    contact = ground_contact_time(vertical, -az);
  }
  return {s.ignition_time_min, std::min(s.ignition_time_max, contact)};
}

double powered_duration_max(const PlanProblem& problem) {
  return std::min(problem.settings.tf_max, problem.motor->burn_time() - problem.settings.burnout_margin);
}

namespace {

// The planar problem of the vertical channel: the loaded vehicle at x = 0 with the initial
// height and vertical speed, upright.
unthrottled::PlanProblem vertical_problem(const PlanProblem& problem) {
  unthrottled::PlanProblem p;
  const Vehicle& v = problem.vehicle;
  p.vehicle.mass = v.mass;
  p.vehicle.inertia = v.inertia[1];
  p.vehicle.lever_arm = v.lever_arm;
  p.vehicle.thrust = v.thrust;
  p.vehicle.gravity = v.gravity;
  p.vehicle.delta_max = v.delta_max;
  p.motor = problem.motor;
  p.thrust_factor_model = problem.factor_model();
  p.nu_hz = problem.nu_hz;
  p.initial_state = unthrottled::State::Zero();
  p.initial_state[unthrottled::state::kPz] = problem.initial_state[state::kPz];
  p.initial_state[unthrottled::state::kVz] = problem.initial_state[state::kVz];
  p.settings = problem.settings;
  p.settings.target_px = 0.0;
  return p;
}

}  // namespace

GuessTrajectory ignition_guess(const PlanProblem& problem) {
  if (!problem.motor) throw std::invalid_argument("ignition_guess needs a motor problem");
  const unthrottled::GuessTrajectory vertical = unthrottled::ignition_guess(vertical_problem(problem));
  const PlannerSettings& s = problem.settings;
  const Eigen::Vector3d a = coast_acceleration(problem.vehicle);
  const double t_ign = vertical.ignition_time, tp = vertical.t.back() - t_ign;
  const State ignition = coast_state(problem.initial_state, t_ign, a);
  const PlanState at_ignition = plan_state_of(ignition);
  const Eigen::Vector2d p0 = ignition.segment<2>(state::kPx), v0 = ignition.segment<2>(state::kVx);
  const Eigen::Vector2d target(s.target_px, s.target_py);
  GuessTrajectory g;
  g.ignition_time = t_ign;
  for (std::size_t i = 0; i < vertical.t.size(); ++i) {
    const double t = vertical.t[i];
    const unthrottled::State& xv = vertical.x[i];
    const double dT = vertical.u[i][unthrottled::input::kThrustIncrement];
    g.t.push_back(t);
    g.u.push_back(Input(0.0, 0.0, dT, 0.0));
    if (t < t_ign) {
      g.x.push_back(coast_state(problem.initial_state, t, a));
      continue;
    }
    // Hermite basis on [0, tp]: position p0 -> target, slope v0 -> 0.
    const double r = tp > 0.0 ? (t - t_ign) / tp : 1.0;
    const double h00 = 2 * r * r * r - 3 * r * r + 1, h10 = r * r * r - 2 * r * r + r;
    const double h01 = -2 * r * r * r + 3 * r * r;
    const double d00 = tp > 0.0 ? (6 * r * r - 6 * r) / tp : 0.0, d10 = tp > 0.0 ? (3 * r * r - 4 * r + 1) / tp : 0.0;
    const double d01 = -d00;
    PlanState x = PlanState::Zero();
    x.segment<2>(plan_state::kPx) = h00 * p0 + h10 * tp * v0 + h01 * target;
    x.segment<2>(plan_state::kVx) = d00 * p0 + d10 * tp * v0 + d01 * target;
    x[plan_state::kPz] = xv[unthrottled::state::kPz];
    x[plan_state::kVz] = xv[unthrottled::state::kVz];
    x.segment<2>(plan_state::kSx) = (1.0 - r) * at_ignition.segment<2>(plan_state::kSx);
    x[plan_state::kRoll] = at_ignition[plan_state::kRoll];
    g.x.push_back(spatial_state_of(x));
  }
  return g;
}

}  // namespace unthrottled::spatial
