#include "unthrottled/campaign/monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "unthrottled/parallel/worker_pool.h"

namespace unthrottled {

RunDraw draw_run(const CampaignSetup& setup, RunRandom* r) {
  const Dispersions& d = setup.dispersions;
  const double cut = d.truncation_sigma;
  auto relative = [&](double sigma) { return 1.0 + sigma * r->truncated_normal(cut); };
  RunDraw w;
  // Fixed draw order: every run consumes the same number of numbers before its noise.
  w.thrust_scale = relative(d.thrust_scale);
  w.mass_scale = relative(d.mass_scale);
  w.inertia_scale = relative(d.inertia_scale);
  w.lever_arm_scale = relative(d.lever_arm_scale);
  w.initial_state = setup.initial_state;
  for (int i = 0; i < kStateDim; ++i)
    w.initial_state[i] += d.initial_state[i] * r->truncated_normal(cut);
  const double wn_scale = relative(d.actuator_natural_frequency_scale);
  const double zeta_scale = relative(d.actuator_damping_scale);
  if (d.model == DispersedModel::kActuator && setup.actuator) {
    w.actuator_natural_frequency = setup.actuator->natural_frequency * wn_scale;
    w.actuator_damping = setup.actuator->damping * zeta_scale;
  }
  w.misalignment = d.misalignment * r->truncated_normal(cut);
  w.wind_force[0] = d.wind_force[0] * r->truncated_normal(cut);
  w.wind_force[1] = d.wind_force[1] * r->truncated_normal(cut);
  const double delay = r->uniform(0.0, d.delay_max);
  w.delay_steps = static_cast<int>(std::lround(delay / setup.options.step));
  w.delay = w.delay_steps * setup.options.step;
  // After every other draw, so campaigns without a motor are unchanged.
  if (setup.law.motor) w.motor = draw_motor_dispersion(motor_spreads(d), cut, r);
  return w;
}

DispersedClosedLoop dispersed_loop(const CampaignSetup& setup, const RunDraw& w) {
  DispersedClosedLoop loop;
  loop.plant = setup.vehicle;
  loop.plant.thrust *= w.thrust_scale;
  loop.plant.mass *= w.mass_scale;
  loop.plant.inertia *= w.inertia_scale;
  loop.plant.lever_arm *= w.lever_arm_scale;
  loop.plant.force_x = w.wind_force[0];
  loop.plant.force_z = w.wind_force[1];
  loop.law = setup.law;
  loop.reference = setup.reference;
  if (setup.law.motor) loop.plant_motor = dispersed_motor(*setup.law.motor, w.motor);
  loop.tracking = setup.tracking;
  if (setup.dispersions.model == DispersedModel::kActuator && setup.actuator)
    loop.actuator = Actuator{w.actuator_natural_frequency, w.actuator_damping};
  loop.misalignment = w.misalignment;
  loop.sampling = setup.sampling;
  return loop;
}

RunOutcome fly_drawn(const CampaignSetup& setup, int run, const RunDraw& draw,
                     RunRandom* random, StepSupervisor* supervisor,
                     std::vector<DispersedSample>* trace) {
  RunOutcome out;
  out.run = run;
  out.draw = draw;
  out.flight = fly_dispersed(dispersed_loop(setup, draw), draw.initial_state, setup.options,
                             setup.dispersions.sensor_noise, draw.delay_steps, random,
                             supervisor, trace);
  const TouchdownJudgement j =
      judge_touchdown(out.flight.final_state, setup.target_px, setup.dispersions.touchdown);
  out.position_error = j.position_error;
  out.speed = j.speed;
  out.tilt = j.tilt;
  out.success = out.flight.stop_reason == StopReason::kTouchdown && j.within;
  return out;
}

RunOutcome fly_run(const CampaignSetup& setup, std::uint64_t seed, int run) {
  RunRandom random(seed, static_cast<std::uint64_t>(run));
  const RunDraw draw = draw_run(setup, &random);
  return fly_drawn(setup, run, draw, &random);
}

std::vector<RunOutcome> run_campaign(const CampaignSetup& setup, std::uint64_t seed, int runs,
                                     int threads, const std::function<void(int done)>& progress) {
  std::vector<RunOutcome> outcomes(static_cast<std::size_t>(std::max(0, runs)));
  std::function<void(std::int64_t)> report;
  if (progress) report = [&](std::int64_t finished) { progress(static_cast<int>(finished)); };
  parallel::for_each_item(
      runs, threads,
      [&](std::int64_t i) { outcomes[static_cast<std::size_t>(i)] = fly_run(setup, seed, static_cast<int>(i)); },
      nullptr, report);
  if (progress) progress(std::max(0, runs));
  return outcomes;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double rank = p / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

void CampaignTally::add(StopReason stop, double position_error, double speed, double max_tilt,
                        bool success) {
  ++s_.runs;
  if (stop == StopReason::kTouchdown) {
    ++s_.touchdowns;
    position_.push_back(position_error);
    speed_.push_back(speed);
  }
  if (stop == StopReason::kDiverged) ++s_.diverged;
  s_.successes += success;
  s_.max_tilt = std::max(s_.max_tilt, max_tilt);
  tilt_.push_back(max_tilt);
}

CampaignSummary CampaignTally::summary() const {
  CampaignSummary s = s_;
  s.success_rate = s.runs > 0 ? static_cast<double>(s.successes) / s.runs : 0.0;
  const double levels[3] = {50.0, 95.0, 99.0};
  for (int i = 0; i < 3; ++i) {
    s.position_error_p[i] = percentile(position_, levels[i]);
    s.speed_p[i] = percentile(speed_, levels[i]);
  }
  s.max_tilt_p99 = percentile(tilt_, 99.0);
  return s;
}

}  // namespace unthrottled
