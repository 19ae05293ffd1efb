#include "unthrottled/campaign/spatial_monte_carlo.h"

#include <cmath>

#include "unthrottled/parallel/worker_pool.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled::spatial {

Dispersions matched(const unthrottled::Dispersions& p) {
  namespace ps = unthrottled::state;
  Dispersions d;
  d.thrust_scale = p.thrust_scale;
  d.mass_scale = p.mass_scale;
  d.inertia_scale = d.roll_inertia_scale = p.inertia_scale;
  d.lever_arm_scale = p.lever_arm_scale;
  const unthrottled::State& planar_noise = p.sensor_noise;
  const auto& x = p.initial_state;
  d.position = {x[ps::kPx], x[ps::kPx], x[ps::kPz]};
  d.velocity = {x[ps::kVx], x[ps::kVx], x[ps::kVz]};
  d.attitude = {x[ps::kTheta], x[ps::kTheta], 0.0};
  d.rate = {x[ps::kQ], x[ps::kQ], 0.0};
  d.actuator_natural_frequency_scale = p.actuator_natural_frequency_scale;
  d.actuator_damping_scale = p.actuator_damping_scale;
  d.misalignment = {p.misalignment, p.misalignment};
  d.wind_force = {p.wind_force[0], p.wind_force[0], p.wind_force[1]};
  d.sensor_noise.position = {planar_noise[ps::kPx], planar_noise[ps::kPx], planar_noise[ps::kPz]};
  d.sensor_noise.velocity = {planar_noise[ps::kVx], planar_noise[ps::kVx], planar_noise[ps::kVz]};
  d.sensor_noise.attitude = {planar_noise[ps::kTheta], planar_noise[ps::kTheta], 0.0};
  d.sensor_noise.rate = {planar_noise[ps::kQ], planar_noise[ps::kQ], 0.0};
  d.delay_max = p.delay_max;
  d.truncation_sigma = p.truncation_sigma;
  d.motor = motor_spreads(p);
  d.model = p.model;
  d.touchdown = p.touchdown;
  return d;
}

RunDraw draw_run(const CampaignSetup& setup, RunRandom* r) {
  const Dispersions& d = setup.dispersions;
  const double cut = d.truncation_sigma;
  auto normal = [&](double sigma) { return sigma * r->truncated_normal(cut); };
  auto relative = [&](double sigma) { return 1.0 + normal(sigma); };
  auto vector3 = [&](const Eigen::Vector3d& sigma) {
    return Eigen::Vector3d(normal(sigma[0]), normal(sigma[1]), normal(sigma[2]));
  };
  RunDraw w;
  // Fixed draw order: every run consumes the same number of numbers before its noise.
  w.thrust_scale = relative(d.thrust_scale);
  w.mass_scale = relative(d.mass_scale);
  w.inertia_scale = relative(d.inertia_scale);
  w.roll_inertia_scale = relative(d.roll_inertia_scale);
  w.lever_arm_scale = relative(d.lever_arm_scale);
  w.initial_state = setup.initial_state;
  w.initial_state.segment<3>(state::kPx) += vector3(d.position);
  w.initial_state.segment<3>(state::kVx) += vector3(d.velocity);
  w.initial_state = turned_in_body(w.initial_state, vector3(d.attitude));
  w.initial_state.segment<3>(state::kWx) += vector3(d.rate);
  const double wn_scale = relative(d.actuator_natural_frequency_scale);
  const double zeta_scale = relative(d.actuator_damping_scale);
  if (d.model == DispersedModel::kActuator && setup.actuator) {
    w.actuator_natural_frequency = setup.actuator->natural_frequency * wn_scale;
    w.actuator_damping = setup.actuator->damping * zeta_scale;
  }
  w.misalignment = {normal(d.misalignment[0]), normal(d.misalignment[1])};
  w.wind_force = vector3(d.wind_force);
  w.roll_torque = normal(d.roll_torque);
  const double delay = r->uniform(0.0, d.delay_max);
  w.delay_steps = static_cast<int>(std::lround(delay / setup.options.step));
  w.delay = w.delay_steps * setup.options.step;
  if (setup.law.motor) w.motor = draw_motor_dispersion(d.motor, cut, r);
  return w;
}

Vehicle truth_vehicle(const CampaignSetup& setup, const RunDraw& w) {
  Vehicle v = setup.vehicle;
  v.thrust *= w.thrust_scale;
  v.mass *= w.mass_scale;
  v.inertia.head<2>() *= w.inertia_scale;
  v.inertia[2] *= w.roll_inertia_scale;
  v.lever_arm *= w.lever_arm_scale;
  v.force += w.wind_force;
  return v;
}

DispersedClosedLoop dispersed_loop(const CampaignSetup& setup, const RunDraw& w) {
  DispersedClosedLoop loop;
  loop.plant = truth_vehicle(setup, w);
  loop.plant.misalignment += w.misalignment;
  loop.plant.roll_torque += w.roll_torque;
  if (setup.law.motor) loop.plant_motor = dispersed_motor(*setup.law.motor, w.motor);
  loop.law = setup.law;
  loop.reference = setup.reference;
  loop.integral = setup.integral;
  loop.tracking = setup.tracking;
  loop.control_period = setup.options.step;
  if (setup.dispersions.model == DispersedModel::kActuator && setup.actuator)
    loop.actuator = Actuator{w.actuator_natural_frequency, w.actuator_damping};
  return loop;
}

TouchdownJudgement judge_touchdown(const State& xf, const Eigen::Vector2d& target, const TouchdownCriteria& c) {
  TouchdownJudgement j;
  j.position_error = (xf.segment<2>(state::kPx) - target).norm();
  j.speed = xf.segment<3>(state::kVx).norm();
  j.tilt = tilt_angle(xf);
  j.within = j.position_error <= c.position_error_max && j.speed <= c.speed_max && j.tilt <= c.tilt_max;
  return j;
}

RunOutcome fly_run(const CampaignSetup& setup, std::uint64_t seed, int run) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  return fly_drawn(setup, run, draw, &random);
}

RunOutcome fly_drawn(const CampaignSetup& setup, int run, const RunDraw& draw, RunRandom* random,
                     StepSupervisor* supervisor, std::vector<DispersedSample>* trace) {
  RunOutcome out;
  out.run = run;
  out.draw = draw;
  out.flight = fly_dispersed(dispersed_loop(setup, draw), draw.initial_state, setup.options,
                             setup.dispersions.sensor_noise, draw.delay_steps, random, supervisor,
                             trace);
  const TouchdownJudgement j = judge_touchdown(out.flight.final_state, setup.target, setup.dispersions.touchdown);
  out.position_error = j.position_error;
  out.speed = j.speed;
  out.tilt = j.tilt;
  out.success = out.flight.stop_reason == StopReason::kTouchdown && j.within;
  return out;
}

std::vector<RunOutcome> run_campaign(const CampaignSetup& setup, std::uint64_t seed, int runs,
                                     int threads) {
  std::vector<RunOutcome> outcomes(static_cast<std::size_t>(std::max(0, runs)));
  parallel::for_each_item(runs, threads, [&](std::int64_t i) {
    outcomes[static_cast<std::size_t>(i)] = fly_run(setup, seed, static_cast<int>(i));
  });
  return outcomes;
}

}  // namespace unthrottled::spatial
