// Monte Carlo campaign of dispersed closed-loop landings: each run draws a truth vehicle,
// actuator, disturbances, sensor noise and delay from Dispersions (its random numbers depend
// only on (seed, run index)), flies the nominal law against it, and is judged by the
// touchdown criteria. Runs are spread over threads; results are in run order, so they do
// not depend on the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "unthrottled/campaign/dispersed_closed_loop.h"
#include "unthrottled/campaign/dispersions.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {

/// Everything nominal a campaign starts from.
struct CampaignSetup {
  Vehicle vehicle;                   ///< nominal vehicle (the law's)
  OscillatoryLaw law;                ///< law.motor set: the nominal motor, dispersed per run
  Reference reference;               ///< regulation setpoint with feed-forward
  std::shared_ptr<const Tracking> tracking;  ///< set: fly a planned reference
  std::optional<Actuator> actuator;  ///< nominal actuator (DispersedModel::kActuator)
  State initial_state = State::Zero();
  SimulationOptions options;         ///< step, t_max, stop_at_touchdown
  Dispersions dispersions;
  double target_px = 0.0;            ///< m, where the lander should touch down
  DiscreteLawSettings sampling;      ///< discrete(): the law at its control rate
};

/// The draws of one run.
struct RunDraw {
  double thrust_scale = 1.0;      ///< T_truth / T_nom
  double mass_scale = 1.0;
  double inertia_scale = 1.0;
  double lever_arm_scale = 1.0;
  State initial_state = State::Zero();
  double actuator_natural_frequency = 0.0;  ///< rad/s (0 without actuator)
  double actuator_damping = 0.0;
  double misalignment = 0.0;      ///< rad
  Eigen::Vector2d wind_force = Eigen::Vector2d::Zero();  ///< N
  double delay = 0.0;             ///< s, as flown (whole steps)
  int delay_steps = 0;
  MotorDispersion motor;          ///< drawn only when the law has a motor
};

struct RunOutcome {
  int run = 0;
  RunDraw draw;
  DispersedFlight flight;
  double position_error = 0.0;  ///< m, |px - target| at the end
  double speed = 0.0;           ///< m/s at the end
  double tilt = 0.0;            ///< rad, |theta| at the end
  bool success = false;         ///< touched down within every criterion
};

/// Draws and flies run `run` of the campaign with `seed`: draw_run, then fly_drawn.
RunOutcome fly_run(const CampaignSetup& setup, std::uint64_t seed, int run);

/// The draws of one run, taken from `random` in a fixed order (its sensor noise follows).
RunDraw draw_run(const CampaignSetup& setup, RunRandom* random);

/// The truth vehicle, actuator and disturbances of `draw` around the nominal law of `setup`.
DispersedClosedLoop dispersed_loop(const CampaignSetup& setup, const RunDraw& draw);

/// Flies `draw` (sensor noise from `random`, after the draws) and judges the touchdown;
/// `supervisor` and `trace` as in fly_dispersed.
RunOutcome fly_drawn(const CampaignSetup& setup, int run, const RunDraw& draw,
                     RunRandom* random, StepSupervisor* supervisor = nullptr,
                     std::vector<DispersedSample>* trace = nullptr);

/// Runs 0..runs-1 on `threads` threads (<= 0: hardware concurrency). `progress(done)` is
/// called from the calling thread after each of its own runs (may be empty).
std::vector<RunOutcome> run_campaign(const CampaignSetup& setup, std::uint64_t seed, int runs,
                                     int threads,
                                     const std::function<void(int done)>& progress = {});

/// Percentiles (linear interpolation between order statistics, numpy's default) of values.
double percentile(std::vector<double> values, double p);

struct CampaignSummary {
  int runs = 0;
  int touchdowns = 0;
  int successes = 0;
  int diverged = 0;
  double success_rate = 0.0;
  /// Over touched-down runs (NaN when none): p50, p95, p99.
  double position_error_p[3] = {0, 0, 0};
  double speed_p[3] = {0, 0, 0};
  double max_tilt = 0.0;        ///< rad, over all runs and all times
  double max_tilt_p99 = 0.0;    ///< rad, p99 over runs of each run's max tilt
};

/// A campaign's summary built one run at a time (a campaign too large to hold its outcomes):
/// add every run, in any order, then summary() equals summarize() of all of them.
class CampaignTally {
 public:
  void add(StopReason stop, double position_error, double speed, double max_tilt, bool success);
  /// A run's outcome, planar or spatial (spatial_monte_carlo.h): the same figures.
  template <class Outcome>
  void add(const Outcome& o) {
    add(o.flight.stop_reason, o.position_error, o.speed, o.flight.max_tilt, o.success);
  }
  CampaignSummary summary() const;

 private:
  CampaignSummary s_;
  std::vector<double> position_, speed_, tilt_;
};

/// The summary of a campaign's outcomes, planar or spatial.
template <class Outcome>
CampaignSummary summarize(const std::vector<Outcome>& outcomes) {
  CampaignTally tally;
  for (const Outcome& o : outcomes) tally.add(o);
  return tally.summary();
}

}  // namespace unthrottled
