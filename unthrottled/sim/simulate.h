// Fixed-step RK4 simulation of a closed-loop system until touchdown (pz crosses 0 going
// down, time found inside the step) or t_max. Works for any system that provides
//   static constexpr int kDim; using Vector; Vector derivative(double t, const Vector&) const;
// whose state starts with the layout of sim/state.h.
#pragma once

#include <cmath>
#include <vector>

#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/state.h"

namespace unthrottled {

struct SimulationOptions {
  double step = 1.0 / 600.0;   ///< h, s
  double t_max = 20.0;         ///< s
  bool stop_at_touchdown = true;
  bool keep_trajectory = true;  ///< store every step (otherwise only the end)
};

enum class StopReason { kTouchdown, kTMax, kDiverged };

const char* to_string(StopReason reason);

template <class Vector>
struct SimulationResult {
  std::vector<double> t;        ///< sample times, s (t[0] = t0, last = stop time)
  std::vector<Vector> x;        ///< states at t; the last is the touchdown state if any
  StopReason stop_reason = StopReason::kTMax;
  double stop_time = 0.0;       ///< s
  Vector final_state;
  long steps = 0;               ///< RK4 steps taken
};

namespace detail {
/// Cubic Hermite interpolation on [0, h] at fraction s, from end values and derivatives.
template <class Vector>
Vector hermite(const Vector& x0, const Vector& f0, const Vector& x1, const Vector& f1, double h,
               double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * f0 + (-2 * s3 + 3 * s2) * x1 +
         (s3 - s2) * h * f1;
}
}  // namespace detail

/// Integrates `system` from (t0, x0) with RK4 steps of options.step. Touchdown is the first
/// step where pz goes from > 0 to <= 0; its time is the root of the step's cubic Hermite
/// interpolant of pz (error O(h^4), consistent with RK4), and the state there is the
/// interpolant's. A non-finite state stops with kDiverged.
template <class System>
SimulationResult<typename System::Vector> simulate(const System& system, double t0,
                                                   const typename System::Vector& x0,
                                                   const SimulationOptions& options) {
  using Vector = typename System::Vector;
  SimulationResult<Vector> result;
  const double h = options.step;
  const long n_max = static_cast<long>(std::ceil((options.t_max - t0) / h - 1e-9));
  if (options.keep_trajectory) {
    result.t.reserve(n_max + 2);
    result.x.reserve(n_max + 2);
  }
  Vector x = x0;
  double t = t0;
  if (options.keep_trajectory) {
    result.t.push_back(t);
    result.x.push_back(x);
  }
  Vector f = system.derivative(t, x);
  for (long k = 0; k < n_max; ++k) {
    const double t_next = t0 + (k + 1 == n_max ? options.t_max - t0 : (k + 1) * h);
    // Exact difference (Sterbenz), so the last stage is evaluated at t_next itself.
    const double step = t_next - t;
    Vector f_next;
    const Vector x_next = rk4_step_with_end(system, t, x, step, f, &f_next);
    ++result.steps;
    if (!x_next.allFinite()) {  // stop at the last finite state; never record NaNs
      result.stop_reason = StopReason::kDiverged;
      break;
    }
    if (options.stop_at_touchdown && x[state::kPz] > 0.0 && x_next[state::kPz] <= 0.0) {
      // Root of the cubic pz(s) on [0, 1] by safeguarded Newton (bisection fallback).
      double lo = 0.0, hi = 1.0, s = x[state::kPz] / (x[state::kPz] - x_next[state::kPz]);
      for (int i = 0; i < 60; ++i) {
        const Vector p = detail::hermite(x, f, x_next, f_next, step, s);
        const double value = p[state::kPz];
        if (value > 0.0) lo = s; else hi = s;
        const double eps = 1e-7;
        const double d = (detail::hermite(x, f, x_next, f_next, step, s + eps)[state::kPz] -
                          detail::hermite(x, f, x_next, f_next, step, s - eps)[state::kPz]) /
                         (2 * eps);
        double s_new = (d != 0.0) ? s - value / d : 0.5 * (lo + hi);
        if (!(s_new > lo && s_new < hi)) s_new = 0.5 * (lo + hi);
        if (std::abs(s_new - s) < 1e-14) { s = s_new; break; }
        s = s_new;
      }
      t = t + s * step;
      x = detail::hermite(x, f, x_next, f_next, step, s);
      x[state::kPz] = 0.0;
      result.stop_reason = StopReason::kTouchdown;
      break;
    }
    t = t_next;
    x = x_next;
    f = f_next;
    if (options.keep_trajectory) {
      result.t.push_back(t);
      result.x.push_back(x);
    }
  }
  if (result.stop_reason == StopReason::kTouchdown && options.keep_trajectory) {
    result.t.push_back(t);
    result.x.push_back(x);
  }
  result.stop_time = t;
  result.final_state = x;
  return result;
}

inline const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::kTouchdown: return "touchdown";
    case StopReason::kTMax: return "t_max";
    case StopReason::kDiverged: return "diverged";
  }
  return "unknown";
}

}  // namespace unthrottled
