// Monte Carlo campaigns of the spatial lander: each run draws a truth vehicle, actuator,
// disturbances (wind 3-vector, two-axis misalignment, roll torque), initial state (position,
// velocity, attitude as a small body rotation, body rates with the roll rate apart), sensor
// noise and delay, flies the nominal spatial law against it (spatial_dispersed_loop.h) and
// is judged at touchdown: horizontal distance to the target, speed |v|, and the tilt of z_b
// from vertical. The draws depend only on (seed, run) and are taken in a fixed order; a
// solid motor's (campaign/motor_dispersion.h) after all the others, as the planar ones.
// `matched` gives the spreads of a planar campaign applied to each axis alike, so the two
// campaigns can be set beside each other.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/campaign/spatial_dispersed_loop.h"

namespace unthrottled::spatial {

struct Dispersions {
  double thrust_scale = 0.01;     ///< relative 1-sigma of T
  double mass_scale = 0.01;       ///< relative 1-sigma of m
  double inertia_scale = 0.05;    ///< relative 1-sigma of Jx = Jy (pitch and yaw alike)
  double roll_inertia_scale = 0.05;  ///< relative 1-sigma of Jz
  double lever_arm_scale = 0.02;  ///< relative 1-sigma of l
  Eigen::Vector3d position{0.1, 0.1, 0.1};     ///< m, 1-sigma of p(0) per inertial axis
  Eigen::Vector3d velocity{0.05, 0.05, 0.05};  ///< m/s, of v(0)
  /// rad, 1-sigma of the initial attitude's rotation about body x, y (tilt) and z (roll).
  Eigen::Vector3d attitude{0.017453292519943295, 0.017453292519943295, 0.0};
  /// rad/s, 1-sigma of the initial body rates (wz: the initial roll rate).
  Eigen::Vector3d rate{0.017453292519943295, 0.017453292519943295, 0.0};
  double actuator_natural_frequency_scale = 0.1;  ///< relative 1-sigma of wn (both axes)
  double actuator_damping_scale = 0.1;            ///< relative 1-sigma of zeta
  Eigen::Vector2d misalignment{0.0034906585039886592, 0.0034906585039886592};  ///< rad per axis
  Eigen::Vector3d wind_force{0.1, 0.1, 0.05};  ///< N, 1-sigma constant force per inertial axis
  double roll_torque = 0.0;        ///< N m, 1-sigma of the constant roll-torque disturbance
  SensorNoise sensor_noise;        ///< 1-sigma per component, every control sample
  double delay_max = 0.01;         ///< s, control delay uniform in [0, delay_max]
  double truncation_sigma = 3.0;   ///< normal draws clipped to +/- this many sigma
  /// A solid motor's (drawn only when the law has a motor, campaign/motor_dispersion.h).
  MotorSpreads motor{0.02, 0.02, 0.02};
  DispersedModel model = DispersedModel::kFull;
  TouchdownCriteria touchdown;     ///< position error: the horizontal distance to the target
};

/// The planar campaign's spreads on every axis alike: px's for px and py, vx's for vx and
/// vy, theta's and q's for both tilt axes and rates, its misalignment on both gimbal axes,
/// its x wind for x and y, its sensor noise likewise; no roll spreads, Jz as J; its motor's.
Dispersions matched(const unthrottled::Dispersions& planar);

struct CampaignSetup {
  Vehicle vehicle;                   ///< nominal (the law's; loaded with a motor)
  Law law;                           ///< law.motor set: the nominal motor, dispersed per run
  Reference reference;
  std::shared_ptr<const IntegralAction> integral;  ///< set: the law with integral action
  std::shared_ptr<const Tracking> tracking;  ///< set: every run tracks this plan
  std::optional<Actuator> actuator;  ///< nominal actuator (DispersedModel::kActuator)
  State initial_state = State::Zero();
  SimulationOptions options;
  Dispersions dispersions;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  ///< m, touchdown point (px, py)
};

struct RunDraw {
  double thrust_scale = 1.0, mass_scale = 1.0, inertia_scale = 1.0, roll_inertia_scale = 1.0;
  double lever_arm_scale = 1.0;
  State initial_state = State::Zero();
  double actuator_natural_frequency = 0.0;  ///< rad/s (0 without actuator)
  double actuator_damping = 0.0;
  Eigen::Vector2d misalignment = Eigen::Vector2d::Zero();  ///< rad
  Eigen::Vector3d wind_force = Eigen::Vector3d::Zero();    ///< N
  double roll_torque = 0.0;  ///< N m
  double delay = 0.0;        ///< s, as flown (whole steps)
  int delay_steps = 0;
  MotorDispersion motor;     ///< drawn only when the law has a motor
};

struct RunOutcome {
  int run = 0;
  RunDraw draw;
  DispersedFlight flight;
  double position_error = 0.0;  ///< m, horizontal distance to the target at the end
  double speed = 0.0;           ///< m/s, |v| at the end
  double tilt = 0.0;            ///< rad, z_b from vertical at the end
  bool success = false;         ///< touched down within every criterion
};

/// A final state against the criteria: the horizontal distance to `target`, |v|, the tilt
/// of z_b from vertical and whether all three are within their bounds (a success when the
/// flight also stopped at touchdown); the runs' and the landing window's cells' judgement.
TouchdownJudgement judge_touchdown(const State& xf, const Eigen::Vector2d& target, const TouchdownCriteria& c);

/// The draws of one run, from `random` in a fixed order (its sensor noise follows).
RunDraw draw_run(const CampaignSetup& setup, RunRandom* random);

/// The vehicle of a run's draws an oracle knows: the nominal one with the drawn thrust,
/// mass, inertia and lever-arm scales and the drawn wind force (no misalignment or roll
/// torque: dispersed_loop's plant adds them).
Vehicle truth_vehicle(const CampaignSetup& setup, const RunDraw& draw);

/// The truth vehicle, actuator and disturbances of `draw` around the nominal law.
DispersedClosedLoop dispersed_loop(const CampaignSetup& setup, const RunDraw& draw);

/// Draws and flies run `run` with `seed` and judges its touchdown: draw_run, then fly_drawn.
RunOutcome fly_run(const CampaignSetup& setup, std::uint64_t seed, int run);

/// Flies `draw` (sensor noise from `random`, positioned after the draws) with `supervisor`
/// at every control sample (may be null) and judges the touchdown; `trace` as in
/// fly_dispersed (may be null).
RunOutcome fly_drawn(const CampaignSetup& setup, int run, const RunDraw& draw, RunRandom* random,
                     StepSupervisor* supervisor = nullptr,
                     std::vector<DispersedSample>* trace = nullptr);

/// Runs 0..runs-1 on `threads` threads; results in run order (independent of threads).
std::vector<RunOutcome> run_campaign(const CampaignSetup& setup, std::uint64_t seed, int runs,
                                     int threads);


}  // namespace unthrottled::spatial
