// The one-period (stroboscopic) map of a T-periodic closed loop under fixed-step RK4, its
// exact Jacobian (variational equations of the discrete map), and the hover periodic orbit
// as a fixed point of that map, found two ways: the paper's (integrate until the transient
// has gone, Sec. 3.3) and Newton shooting. Works for any system of sim/rk4.h that also has
//   using Matrix; Matrix jacobian(double t, const Vector& x) const;
// and whose state starts with the layout of sim/state.h (6 or 8 components).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/spatial_state.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

/// The discretization of one period: `steps` RK4 steps of h = period / steps, starting at a
/// phase t0 = 0 (mod period) of the law's oscillation.
struct PeriodGrid {
  double period = 1.0 / 3.0;  ///< Pi = 1/nu, s
  int steps = 200;            ///< RK4 steps per period (>= 1)

  double step() const { return period / steps; }
};

/// x(Pi) from x(0) = x by the RK4 steps of `grid`. When `samples` is given it receives the
/// `grid.steps` states x(0), x(h), ..., x(Pi - h) (one period, end point excluded).
template <class System>
typename System::Vector stroboscopic_map(const System& system, const PeriodGrid& grid,
                                         const typename System::Vector& x,
                                         std::vector<typename System::Vector>* samples = nullptr) {
  using Vector = typename System::Vector;
  const double h = grid.step();
  if (samples) samples->clear();
  Vector y = x;
  for (int k = 0; k < grid.steps; ++k) {
    if (samples) samples->push_back(y);
    y = rk4_step(system, k * h, y, h);
  }
  return y;
}

/// The exact Jacobian d x(Pi) / d x(0) of stroboscopic_map (the monodromy matrix of the
/// discrete map): each RK4 stage's Jacobian is propagated with system.jacobian,
///   K1 = J(t, x) Phi,  K2 = J(t + h/2, x + h/2 k1) (Phi + h/2 K1),  ...,
///   Phi <- Phi + h/6 (K1 + 2 K2 + 2 K3 + K4).
/// Returns x(Pi) and stores the Jacobian in `*monodromy`. Exact wherever the law is
/// differentiable (its clips contribute zero derivative, as in system.jacobian).
template <class System>
typename System::Vector variational_map(const System& system, const PeriodGrid& grid,
                                        const typename System::Vector& x,
                                        typename System::Matrix* monodromy) {
  using Vector = typename System::Vector;
  using Matrix = typename System::Matrix;
  const double h = grid.step();
  const double half = 0.5 * h;
  Vector y = x;
  Matrix phi = Matrix::Identity();
  for (int k = 0; k < grid.steps; ++k) {
    const double t = k * h;
    const Vector k1 = system.derivative(t, y);
    const Matrix p1 = system.jacobian(t, y) * phi;
    const Vector y2 = y + half * k1;
    const Vector k2 = system.derivative(t + half, y2);
    const Matrix p2 = system.jacobian(t + half, y2) * (phi + half * p1);
    const Vector y3 = y + half * k2;
    const Vector k3 = system.derivative(t + half, y3);
    const Matrix p3 = system.jacobian(t + half, y3) * (phi + half * p2);
    const Vector y4 = y + h * k3;
    const Vector k4 = system.derivative(t + h, y4);
    const Matrix p4 = system.jacobian(t + h, y4) * (phi + h * p3);
    y += (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
    phi += (h / 6.0) * (p1 + 2.0 * (p2 + p3) + p4);
  }
  *monodromy = phi;
  return y;
}

/// Outcome of a periodic-orbit search.
enum class OrbitStatus {
  kFound,          ///< fixed point of the one-period map within tolerance
  kDiverged,       ///< the state blew up (non-finite or far from the setpoint)
  kNoConvergence,  ///< bounded, but no fixed point within the iteration budget
};

const char* to_string(OrbitStatus status);

/// Settings of the orbit search. Limits are on the deviation from the setpoint: beyond them
/// the motion counts as blown up (a lander falling away, tumbling, or spinning up).
struct OrbitOptions {
  double warmup_time = 5.0;         ///< s of plain integration before Newton shooting
  int min_warmup_periods = 2;
  double retry_interval = 20.0;     ///< s of further integration after a failed attempt
  double max_search_time = 600.0;   ///< s of integration in all before giving up
  double tolerance = 1e-10;         ///< fixed-point residual max|P(x) - x| (state units)
  int max_newton_iterations = 20;  ///< per attempt
  double transient_tolerance = 1e-9;  ///< paper's way: stop when max|P(x) - x| is below
  double max_transient_time = 2000.0;  ///< s, paper's way
  double position_limit = 100.0;    ///< m, |px - px_sp|, |pz - pz_sp|
  double velocity_limit = 100.0;    ///< m/s, |vx|, |vz|
  double rate_limit = 1000.0;       ///< rad/s, |q|
};

template <class Vector>
struct PeriodicOrbit {
  OrbitStatus status = OrbitStatus::kNoConvergence;
  Vector point = Vector::Zero();  ///< x_Pi(0), state at phase 0 (valid when kFound)
  std::vector<Vector> samples;  ///< x_Pi(k h), k = 0..steps-1 (valid when kFound)
  double residual = 0.0;        ///< max |P(point) - point|
  int iterations = 0;           ///< Newton iterations, or periods for the paper's way
  int warmup_periods = 0;       ///< periods integrated before the last Newton attempt
};

namespace detail {
/// True when x is finite and within the limits of `options` around `setpoint`.
template <class Vector>
bool within_limits(const Vector& x, const State& setpoint, const OrbitOptions& o) {
  if (!x.allFinite()) return false;
  return std::abs(x[state::kPx] - setpoint[state::kPx]) <= o.position_limit &&
         std::abs(x[state::kPz] - setpoint[state::kPz]) <= o.position_limit &&
         std::abs(x[state::kVx] - setpoint[state::kVx]) <= o.velocity_limit &&
         std::abs(x[state::kVz] - setpoint[state::kVz]) <= o.velocity_limit &&
         std::abs(x[state::kQ] - setpoint[state::kQ]) <= o.rate_limit;
}

/// The same for a spatial state (its first 13 components) around a spatial setpoint in the
/// law's error coordinates: position, velocity and body rates.
template <class Vector>
bool within_spatial_limits(const Vector& x, const spatial::Error& setpoint, const OrbitOptions& o) {
  namespace st = spatial::state;
  if (!x.allFinite()) return false;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(x[st::kPx + i] - setpoint[spatial::error::kPx + i]) > o.position_limit) return false;
    if (std::abs(x[st::kVx + i] - setpoint[spatial::error::kVx + i]) > o.velocity_limit) return false;
    if (std::abs(x[st::kWx + i]) > o.rate_limit) return false;
  }
  return true;
}

/// within_limits or within_spatial_limits, by the setpoint's size.
template <class Vector, class Setpoint>
bool within_setpoint_limits(const Vector& x, const Setpoint& setpoint, const OrbitOptions& o) {
  if constexpr (Setpoint::RowsAtCompileTime == spatial::kErrorDim)
    return within_spatial_limits(x, spatial::Error(setpoint), o);
  else
    return within_limits(x, State(setpoint), o);
}

template <class System, class Setpoint>
bool period_within_limits(const System& system, const PeriodGrid& grid,
                          const typename System::Vector& x, const Setpoint& setpoint,
                          const OrbitOptions& o, typename System::Vector* end) {
  std::vector<typename System::Vector> samples;
  *end = stroboscopic_map(system, grid, x, &samples);
  if (!within_setpoint_limits(*end, setpoint, o)) return false;
  for (const auto& s : samples)
    if (!within_setpoint_limits(s, setpoint, o)) return false;
  return true;
}
}  // namespace detail

/// The paper's way (Sec. 3.3), for planar (setpoint a State) and spatial (setpoint in the
/// law's error coordinates) loops: from x_start at phase 0, integrate whole periods until the
/// change over one period max|P(x) - x| is below options.transient_tolerance (kFound), the
/// motion leaves the limits (kDiverged), or options.max_transient_time passes
/// (kNoConvergence). `iterations` counts the periods.
template <class System, class Setpoint>
PeriodicOrbit<typename System::Vector> transient_orbit(const System& system,
                                                       const PeriodGrid& grid,
                                                       const typename System::Vector& x_start,
                                                       const Setpoint& setpoint,
                                                       const OrbitOptions& options) {
  using Vector = typename System::Vector;
  PeriodicOrbit<Vector> orbit;
  Vector x = x_start;
  const int max_periods =
      std::max(1, static_cast<int>(std::ceil(options.max_transient_time / grid.period)));
  for (int n = 1; n <= max_periods; ++n) {
    Vector next;
    if (!detail::period_within_limits(system, grid, x, setpoint, options, &next)) {
      orbit.status = OrbitStatus::kDiverged;
      orbit.iterations = n;
      return orbit;
    }
    orbit.residual = (next - x).cwiseAbs().maxCoeff();
    orbit.iterations = n;
    x = next;
    if (orbit.residual < options.transient_tolerance) {
      orbit.status = OrbitStatus::kFound;
      orbit.point = x;
      stroboscopic_map(system, grid, x, &orbit.samples);
      return orbit;
    }
  }
  orbit.status = OrbitStatus::kNoConvergence;
  return orbit;
}

namespace detail {
/// One Newton-shooting attempt from x (see newton_orbit); kDiverged is not used here.
template <class System>
PeriodicOrbit<typename System::Vector> newton_shooting(const System& system,
                                                       const PeriodGrid& grid,
                                                       typename System::Vector x,
                                                       const State& setpoint,
                                                       const OrbitOptions& options) {
  using Vector = typename System::Vector;
  using Matrix = typename System::Matrix;
  PeriodicOrbit<Vector> orbit;
  Matrix jac;
  Vector fx = variational_map(system, grid, x, &jac) - x;
  double r = fx.cwiseAbs().maxCoeff();
  for (int it = 0;; ++it) {
    orbit.iterations = it;
    orbit.residual = r;
    if (!std::isfinite(r)) break;
    if (r < options.tolerance) {
      Vector end;
      if (!period_within_limits(system, grid, x, setpoint, options, &end)) break;
      orbit.status = OrbitStatus::kFound;
      orbit.point = x;
      stroboscopic_map(system, grid, x, &orbit.samples);
      return orbit;
    }
    if (it == options.max_newton_iterations) break;
    const Eigen::FullPivLU<Matrix> lu(jac - Matrix::Identity());
    if (!lu.isInvertible()) break;
    const Vector dx = lu.solve(-fx);
    if (!dx.allFinite()) break;
    bool accepted = false;
    for (double alpha = 1.0; alpha > 1.0 / 100.0; alpha *= 0.5) {
      const Vector trial = x + alpha * dx;
      if (!within_limits(trial, setpoint, options)) continue;
      Matrix trial_jac;
      const Vector trial_f = variational_map(system, grid, trial, &trial_jac) - trial;
      const double trial_r = trial_f.cwiseAbs().maxCoeff();
      if (std::isfinite(trial_r) && trial_r < r) {
        x = trial;
        fx = trial_f;
        jac = trial_jac;
        r = trial_r;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  orbit.status = OrbitStatus::kNoConvergence;
  return orbit;
}
}  // namespace detail

/// Newton shooting on F(x) = P(x) - x with the exact Jacobian of the RK4 map
/// (variational_map), started after plain integration from x_start (at phase 0): first
/// options.warmup_time (at least min_warmup_periods periods), then, while Newton fails,
/// another options.retry_interval of integration before the next attempt, up to
/// options.max_search_time in all. Each Newton step solves (dP/dx - I) dx = -F and
/// backtracks until max|F| decreases.
///   kFound: max|F| < options.tolerance, every sample of the period within the limits;
///   kDiverged: the integrated motion left the limits (no orbit: the lander flies away,
///     falls, tumbles or spins up);
///   kNoConvergence: bounded, but no attempt converged within max_search_time.
/// `iterations` are those of the last attempt, `warmup_periods` the periods integrated.
template <class System>
PeriodicOrbit<typename System::Vector> newton_orbit(const System& system, const PeriodGrid& grid,
                                                    const typename System::Vector& x_start,
                                                    const State& setpoint,
                                                    const OrbitOptions& options) {
  using Vector = typename System::Vector;
  Vector x = x_start;
  int periods = 0;
  int segment = std::max(options.min_warmup_periods,
                         static_cast<int>(std::ceil(options.warmup_time / grid.period - 1e-9)));
  const int retry = std::max(1, static_cast<int>(std::ceil(options.retry_interval / grid.period - 1e-9)));
  const int budget = std::max(segment, static_cast<int>(std::ceil(options.max_search_time / grid.period - 1e-9)));
  while (true) {
    for (int k = 0; k < segment; ++k) {
      x = stroboscopic_map(system, grid, x);
      ++periods;
      if (!detail::within_limits(x, setpoint, options)) {
        PeriodicOrbit<Vector> orbit;
        orbit.status = OrbitStatus::kDiverged;
        orbit.warmup_periods = periods;
        return orbit;
      }
    }
    PeriodicOrbit<Vector> orbit = detail::newton_shooting(system, grid, x, setpoint, options);
    orbit.warmup_periods = periods;
    if (orbit.status == OrbitStatus::kFound || periods >= budget) return orbit;
    segment = std::min(retry, budget - periods);
  }
}

inline const char* to_string(OrbitStatus status) {
  switch (status) {
    case OrbitStatus::kFound: return "found";
    case OrbitStatus::kDiverged: return "diverged";
    case OrbitStatus::kNoConvergence: return "no_convergence";
  }
  return "unknown";
}

}  // namespace unthrottled
