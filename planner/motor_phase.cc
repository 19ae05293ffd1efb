#include "unthrottled/planner/motor_phase.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {

PlanningMotor::PlanningMotor(const Motor& motor, const Vehicle& loaded, double smoothing)
    : loaded_mass_(loaded.mass), loaded_inertia_(loaded.inertia) {
  for (const ThrustPoint& p : curve_knots(motor.curve())) {
    knot_time_.push_back(p.time);
    knot_thrust_.push_back(p.thrust);
    peak_thrust_ = std::max(peak_thrust_, p.thrust);
  }
  const std::size_t n = knot_time_.size();
  slope_.assign(n, 0.0);  // slope_[k] on [t_k, t_k+1]
  for (std::size_t k = 0; k + 1 < n; ++k)
    slope_[k] = (knot_thrust_[k + 1] - knot_thrust_[k]) / (knot_time_[k + 1] - knot_time_[k]);
  half_width_.assign(n, 0.0);  // no blend at ignition (tau >= 0 only) nor at burnout
  for (std::size_t k = 1; k + 1 < n; ++k)
    half_width_[k] = std::min({smoothing, 0.45 * (knot_time_[k] - knot_time_[k - 1]),
                               0.45 * (knot_time_[k + 1] - knot_time_[k])});
  knot_impulse_.assign(n, 0.0);
  impulse_shift_.assign(n, 0.0);  // blended minus exact impulse after knot k's blend
  for (std::size_t k = 1; k < n; ++k) {
    const double dt = knot_time_[k] - knot_time_[k - 1];
    knot_impulse_[k] = knot_impulse_[k - 1] + 0.5 * dt * (knot_thrust_[k] + knot_thrust_[k - 1]);
    const double jump = k + 1 < n ? slope_[k] - slope_[k - 1] : 0.0;
    impulse_shift_[k] = impulse_shift_[k - 1] + jump * half_width_[k] * half_width_[k] / 6.0;
  }
  total_impulse_ = knot_impulse_.back();
  burn_per_impulse_ = motor.curve().propellant_mass / total_impulse_;
  inertia_per_mass_ = motor.scale_inertia() ? loaded.inertia / loaded.mass : 0.0;
}

PropulsionDerivatives PlanningMotor::at(double tau) const {
  const int n = static_cast<int>(knot_time_.size());
  const auto it = std::upper_bound(knot_time_.begin(), knot_time_.end(), tau);
  const int k = std::clamp(static_cast<int>(it - knot_time_.begin()) - 1, 0, n - 2);
  // The exact piecewise-linear curve and its impulse on piece k.
  const double s = tau - knot_time_[k];
  double thrust = knot_thrust_[k] + slope_[k] * s, rate = slope_[k], curvature = 0.0;
  double impulse = knot_impulse_[k] + s * (knot_thrust_[k] + 0.5 * slope_[k] * s);
  double shift = impulse_shift_[k];  // blends completed before piece k
  // Inside the blend of knot K (u = tau - t_K in [-e, e]): T' runs linearly from the slope
  // before to the slope after, T = T_K + s_before u + jump (u + e)^2 / (4 e).
  const auto blend = [&](int knot, double u) {
    const double e = half_width_[knot], jump = slope_[knot] - slope_[knot - 1];
    const double a = u + e;
    thrust = knot_thrust_[knot] + slope_[knot - 1] * u + jump * a * a / (4.0 * e);
    rate = slope_[knot - 1] + jump * a / (2.0 * e);
    curvature = jump / (2.0 * e);
    shift = impulse_shift_[knot - 1] + jump * a * a * a / (12.0 * e) -
            jump * std::max(u, 0.0) * std::max(u, 0.0) / 2.0;
  };
  if (k >= 1 && half_width_[k] > 0.0 && s < half_width_[k]) {
    blend(k, s);
  } else if (k + 1 <= n - 2 && half_width_[k + 1] > 0.0 && knot_time_[k + 1] - tau < half_width_[k + 1]) {
    blend(k + 1, tau - knot_time_[k + 1]);
  }
  PropulsionDerivatives p;
  p.thrust = thrust;
  p.thrust_rate = rate;
  p.thrust_curvature = curvature;
  p.mass = loaded_mass_ - burn_per_impulse_ * (impulse + shift);
  p.mass_rate = -burn_per_impulse_ * thrust;
  p.mass_curvature = -burn_per_impulse_ * rate;
  if (inertia_per_mass_ > 0.0) {
    p.inertia = inertia_per_mass_ * p.mass;
    p.inertia_rate = inertia_per_mass_ * p.mass_rate;
    p.inertia_curvature = inertia_per_mass_ * p.mass_curvature;
  } else {
    p.inertia = loaded_inertia_;
  }
  return p;
}

PropulsionDerivatives constant_propulsion(const Vehicle& vehicle) {
  PropulsionDerivatives p;
  p.thrust = vehicle.thrust;
  p.mass = vehicle.mass;
  p.inertia = vehicle.inertia;
  return p;
}

State ballistic_state(const State& x, double dt, double gravity) {
  State y = x;
  y[state::kPx] += x[state::kVx] * dt;
  y[state::kPz] += x[state::kVz] * dt - 0.5 * gravity * dt * dt;
  y[state::kVz] -= gravity * dt;
  y[state::kTheta] += x[state::kQ] * dt;
  return y;
}

State ballistic_rate(const State& x, double dt, double gravity) {
  State r = State::Zero();
  r[state::kPx] = x[state::kVx];
  r[state::kPz] = x[state::kVz] - gravity * dt;
  r[state::kVz] = -gravity;
  r[state::kTheta] = x[state::kQ];
  return r;
}

double ground_contact_time(const State& x, double gravity) {
  const double vz = x[state::kVz], pz = std::max(x[state::kPz], 0.0);
  return (vz + std::sqrt(vz * vz + 2.0 * gravity * pz)) / gravity;
}

IgnitionWindow ignition_window(const PlanProblem& problem) {
  const PlannerSettings& s = problem.settings;
  return {s.ignition_time_min,
          std::min(s.ignition_time_max,
                   ground_contact_time(problem.initial_state, problem.vehicle.gravity))};
}

double powered_duration_max(const PlanProblem& problem) {
  const PlannerSettings& s = problem.settings;
  return std::min(s.tf_max, problem.motor->burn_time() - s.burnout_margin);
}

namespace {

// Vertical powered descent at mid-range thrust: the averaged dynamics with the motor's
// T(tau), m(tau), J(tau), delta_bar = 0 and dT = -k T(tau) / 2 (dT_min = -k T).
struct MidRangeDescent {
  using Vector = State;
  const PlanningMotor* motor;
  const Vehicle* loaded;
  double range_fraction;
  Vector derivative(double tau, const Vector& x) const {
    const PropulsionDerivatives m = motor->at(tau);
    const Input u(0.0, -0.5 * range_fraction * m.thrust);
    return averaged_dynamics<double, double>(x, u, *loaded,
                                             InstantPropulsion<double>{m.thrust, m.mass, m.inertia});
  }
};

struct Descent {
  std::vector<double> tau;
  std::vector<State> x;
  double stop_altitude = 0.0;  ///< pz where vz reaches the target (or at the end)
  bool reached = false;        ///< vz reached the target before the duration limit
};

Descent descend(const MidRangeDescent& system, State x, double target_vz, double tau_max) {
  constexpr double kStep = 0.002;  // s; the guess needs ~cm accuracy at most
  x[state::kTheta] = x[state::kQ] = 0.0;
  Descent d;
  d.tau.push_back(0.0);
  d.x.push_back(x);
  if (x[state::kVz] >= target_vz) {
    d.stop_altitude = x[state::kPz];
    d.reached = true;
    return d;
  }
  double tau = 0.0;
  while (tau < tau_max) {
    const double h = std::min(kStep, tau_max - tau);
    const State next = rk4_step(system, tau, x, h, system.derivative(tau, x));
    if (next[state::kVz] >= target_vz) {
      const double f = (target_vz - x[state::kVz]) / (next[state::kVz] - x[state::kVz]);
      const State stop = x + f * (next - x);
      d.tau.push_back(tau + f * h);
      d.x.push_back(stop);
      d.stop_altitude = stop[state::kPz];
      d.reached = true;
      return d;
    }
    tau += h;
    x = next;
    d.tau.push_back(tau);
    d.x.push_back(x);
  }
  d.stop_altitude = x[state::kPz];
  return d;
}

}  // namespace

GuessTrajectory ignition_guess(const PlanProblem& problem) {
  if (!problem.motor) throw std::invalid_argument("ignition_guess needs a motor problem");
  const PlannerSettings& s = problem.settings;
  const Vehicle& v = problem.vehicle;
  const PlanningMotor motor(*problem.motor, v, s.thrust_smoothing);
  const double k = -thrust_increment_min(1.0, v.delta_max, problem.thrust_factor_model);
  const MidRangeDescent system{&motor, &v, k};
  const double target_vz = 0.5 * (s.touchdown_vz_min + s.touchdown_vz_max);
  const double tau_max = std::max(powered_duration_max(problem), s.tf_min);
  const State& x0 = problem.initial_state;
  const IgnitionWindow window = ignition_window(problem);
  const double lower = window.lower, upper = std::max(window.lower, window.upper);

  // Stop altitude decreases with the ignition time (later: lower and faster); a descent that
  // never slows to the target counts as too late.
  const auto miss = [&](double t_ign) {
    const Descent d = descend(system, ballistic_state(x0, t_ign, v.gravity), target_vz, tau_max);
    return d.reached ? d.stop_altitude : -1e6;
  };
  double t_ign = lower;
  if (miss(lower) > 0.0) {
    if (miss(upper) >= 0.0) {
      t_ign = upper;
    } else {
      double a = lower, b = upper;
      for (int i = 0; i < 60 && b - a > 1e-9; ++i) {
        const double c = 0.5 * (a + b);
        (miss(c) > 0.0 ? a : b) = c;
      }
      t_ign = 0.5 * (a + b);
    }
  }
  const State ignition = ballistic_state(x0, t_ign, v.gravity);
  const Descent d = descend(system, ignition, target_vz, tau_max);
  const double tp = std::clamp(d.tau.back(), s.tf_min, tau_max);

  GuessTrajectory g;
  g.ignition_time = t_ign;
  constexpr int kCoastSamples = 20;
  if (t_ign > 0.0) {
    for (int i = 0; i < kCoastSamples; ++i) {
      const double t = t_ign * i / kCoastSamples;
      g.t.push_back(t);
      g.x.push_back(ballistic_state(x0, t, v.gravity));
      g.u.push_back(Input::Zero());
    }
  }
  // px: cubic from (px, vx) at ignition to (target, 0) at touchdown; attitude from the
  // ignition value linearly to 0; the simulated vertical motion, stretched to tp.
  const double px0 = ignition[state::kPx], vx0 = ignition[state::kVx];
  const double theta0 = ignition[state::kTheta];
  const double stretch = d.tau.back() > 0.0 ? tp / d.tau.back() : 1.0;
  for (std::size_t i = 0; i < d.tau.size(); ++i) {
    if (i > 0 && !(d.tau[i] > d.tau[i - 1])) continue;
    const double tau = d.tau[i] * stretch;
    const double r = tp > 0.0 ? tau / tp : 1.0;
    State x = d.x[i];
    // Hermite basis on [0, tp]: position px0 -> target, slope vx0 -> 0.
    const double h00 = 2 * r * r * r - 3 * r * r + 1, h10 = r * r * r - 2 * r * r + r;
    const double h01 = -2 * r * r * r + 3 * r * r;
    const double d00 = (6 * r * r - 6 * r) / tp, d10 = (3 * r * r - 4 * r + 1) / tp;
    const double d01 = (-6 * r * r + 6 * r) / tp;
    x[state::kPx] = h00 * px0 + h10 * tp * vx0 + h01 * s.target_px;
    x[state::kVx] = d00 * px0 + d10 * tp * vx0 + d01 * s.target_px;
    x[state::kTheta] = theta0 * (1.0 - r);
    x[state::kQ] = -theta0 / tp;
    g.t.push_back(t_ign + tau);
    g.x.push_back(x);
    g.u.push_back(Input(0.0, -0.5 * k * motor.at(tau).thrust));
  }
  if (g.t.size() < 2) {  // a degenerate descent: add the touchdown
    State x = ignition;
    x[state::kPx] = s.target_px;
    x[state::kPz] = 0.0;
    g.t.push_back(t_ign + tp);
    g.x.push_back(x);
    g.u.push_back(Input::Zero());
  }
  return g;
}

}  // namespace unthrottled
