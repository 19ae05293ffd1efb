// The law as a flight computer runs it: sampled at controller.rate_hz, its gimbal command
// held between samples, on quantized (and, in a campaign, noisy) measurements, through a
// servo that takes a new angle at its own update rate in whole angle steps. The continuous
// law (rate 0) evaluates eqs. 41-46 at every RK4 stage instead. Sampling instants are RK4
// step starts: every period here must be a whole number of RK4 steps (sample_clock).
#pragma once

#include <memory>

#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/controller/integral_action.h"
#include "unthrottled/controller/oscillatory_law.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

/// `controller.rate_hz` and the sensor and servo it reads and drives. Defaults: continuous.
struct DiscreteLawSettings {
  double rate_hz = 0.0;        ///< control rate, Hz; 0: the continuous law
  double servo_rate_hz = 0.0;  ///< servo update rate, Hz; 0: the control rate
  double servo_step = 0.0;     ///< rad, servo angle quantum; 0: none
  State sensor_step = State::Zero();  ///< quantum per state channel (SI, rad); 0: none

  bool discrete() const { return rate_hz > 0.0; }
  double control_period() const { return 1.0 / rate_hz; }  ///< s
};

/// Whole RK4 steps of `step` (s) per period 1 / rate_hz, or 0 when that ratio is not whole
/// (within 1e-9 relative).
int whole_steps_per_period(double rate_hz, double step);

/// When the flight computer and the servo act, counted in RK4 steps from t = 0.
struct SampleClock {
  int control_steps = 1;  ///< RK4 steps per control period
  int servo_steps = 1;    ///< RK4 steps per servo update
  bool control_at(long step) const { return step % control_steps == 0; }
  bool servo_at(long step) const { return step % servo_steps == 0; }
};

/// The clock of `settings` on the RK4 grid `step`. Throws std::invalid_argument (one line
/// with the periods) when a period is not a whole number of steps.
SampleClock sample_clock(const DiscreteLawSettings& settings, double step);

/// `value` rounded to the nearest multiple of `quantum` (halves up); quantum 0: value.
/// floor(v / q + 0.5) q, the rounding the exported C repeats.
double quantize(double value, double quantum);

/// Each channel of x quantized by its own quantum.
State quantize_state(const State& x, const State& quantum);

/// What runs on board at each control sample: the sensed state in, the command out.
class FlightComputer {
 public:
  virtual ~FlightComputer() = default;
  /// The command at sample time t (s) from the measurement y; called once per sample, in
  /// time order (it may integrate).
  virtual GimbalCommand step(double t, const State& y) = 0;
};

/// The C++ law sampled: at each sample the law of eqs. 41-46 at (t_k, y_k) (the reference
/// and gains of `tracking` at t_k when set), with integral action integrating the position
/// errors by forward Euler over the control period (the conditional integration of
/// controller/integral_action.h, judged on the sample's command).
class LawComputer final : public FlightComputer {
 public:
  LawComputer(OscillatoryLaw law, Reference reference, std::shared_ptr<const Tracking> tracking,
              std::shared_ptr<const IntegralAction> integral, double control_period);
  GimbalCommand step(double t, const State& y) override;
  const Eigen::Vector2d& integral_state() const { return xi_; }  ///< [xi_px, xi_pz]

 private:
  OscillatoryLaw law_;
  Reference reference_;
  std::shared_ptr<const Tracking> tracking_;
  std::shared_ptr<const IntegralAction> integral_;
  double period_;
  Eigen::Vector2d xi_ = Eigen::Vector2d::Zero();
};

/// The angle the servo takes from a command: delta rounded to the servo step, then clipped
/// to +/- delta_max.
double servo_angle(const DiscreteLawSettings& settings, double delta_max, double delta);

}  // namespace unthrottled
