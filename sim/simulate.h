// The fixed-step RK4 loop of every flight: until touchdown (pz crosses 0 going down, time
// found inside the step) or t_max. Works for any system that provides
//   static constexpr int kDim; using Vector; Vector derivative(double t, const Vector&) const;
// whose altitude is component System::kAltitude (state::kPz of sim/state.h when the system
// does not say), and optionally a sample-and-hold hook `begin_step(t, x)` called at each
// step start.
#pragma once

#include <cmath>
#include <type_traits>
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

/// d/ds of component i of hermite(x0, f0, x1, f1, h, s).
template <class Vector>
double hermite_slope(const Vector& x0, const Vector& f0, const Vector& x1, const Vector& f1,
                     double h, double s, int i) {
  const double s2 = s * s;
  return (6 * s2 - 6 * s) * x0[i] + (3 * s2 - 4 * s + 1) * h * f0[i] +
         (-6 * s2 + 6 * s) * x1[i] + (3 * s2 - 2 * s) * h * f1[i];
}

/// The state component a system's touchdown is found on: System::kAltitude, or the planar
/// layout's pz.
template <class System>
constexpr int altitude_index() {
  if constexpr (requires { System::kAltitude; }) return System::kAltitude;
  else return state::kPz;
}

/// The fraction s in (0, 1] where the step's cubic Hermite interpolant of the altitude
/// (component `pz`) crosses 0, given pz(0) > 0 >= pz(1): Newton on the cubic, kept inside
/// the bracket by bisection.
template <class Vector>
double touchdown_fraction(const Vector& x0, const Vector& f0, const Vector& x1,
                          const Vector& f1, double h, int pz) {
  double lo = 0.0, hi = 1.0;
  double s = x0[pz] / (x0[pz] - x1[pz]);
  for (int i = 0; i < 60; ++i) {
    const double value = hermite(x0, f0, x1, f1, h, s)[pz];
    if (value > 0.0) lo = s; else hi = s;
    const double slope = hermite_slope(x0, f0, x1, f1, h, s, pz);
    double s_new = (slope != 0.0) ? s - value / slope : 0.5 * (lo + hi);
    if (!(s_new > lo && s_new < hi)) s_new = 0.5 * (lo + hi);
    if (std::abs(s_new - s) < 1e-14) return s_new;
    s = s_new;
  }
  return s;
}

/// A system that samples and holds (a digital controller, a measurement, a reference
/// switch) provides `begin_step(t, x)`, called at the start of every step.
template <class System, class Vector>
concept SampledSystem = requires(System& system, double t, const Vector& x) {
  system.begin_step(t, x);
};

struct NoObserver {
  template <class Vector>
  void operator()(double, const Vector&) const {}
};
}  // namespace detail

/// The fixed-step loop every flight runs on. Integrates `system` from (t0, x0) with RK4 steps
/// of options.step (the last one ends at t_max exactly). Touchdown is the first step where
/// the altitude pz (detail::altitude_index) goes from > 0 to <= 0; its time is the root of the step's cubic Hermite interpolant of
/// pz (error O(h^4), consistent with RK4), and the state there is the interpolant's. A
/// non-finite state stops with kDiverged (the last finite state is kept).
///
/// A sampled system (detail::SampledSystem: `begin_step(t, x)`) is told the state at each
/// step start, before the step's first derivative; its held values then stay fixed over the
/// step, including the end derivative the touchdown interpolant uses. `observe(t, x)` sees
/// every state the flight passes: the start, each step's end, and the touchdown state.
template <class System, class Observer = detail::NoObserver>
SimulationResult<typename std::remove_cvref_t<System>::Vector> simulate(
    System&& system, double t0, const typename std::remove_cvref_t<System>::Vector& x0,
    const SimulationOptions& options, Observer&& observe = {}) {
  using Vector = typename std::remove_cvref_t<System>::Vector;
  constexpr bool kSampled = detail::SampledSystem<std::remove_cvref_t<System>, Vector>;
  constexpr int kPz = detail::altitude_index<std::remove_cvref_t<System>>();
  SimulationResult<Vector> result;
  const double h = options.step;
  const long n_max = static_cast<long>(std::ceil((options.t_max - t0) / h - 1e-9));
  if (options.keep_trajectory) {
    result.t.reserve(n_max + 2);
    result.x.reserve(n_max + 2);
  }
  auto record = [&](double t, const Vector& x) {
    observe(t, x);
    if (options.keep_trajectory) {
      result.t.push_back(t);
      result.x.push_back(x);
    }
  };
  Vector x = x0;
  double t = t0;
  record(t, x);
  Vector f;
  if constexpr (!kSampled) f = system.derivative(t, x);
  for (long k = 0; k < n_max; ++k) {
    const double t_next = t0 + (k + 1 == n_max ? options.t_max - t0 : (k + 1) * h);
    // Exact difference (Sterbenz), so the last stage is evaluated at t_next itself.
    const double step = t_next - t;
    Vector x_next, f_next;
    if constexpr (kSampled) {
      system.begin_step(t, x);
      f = system.derivative(t, x);
      x_next = rk4_step(system, t, x, step, f);  // f_next only when needed (touchdown)
    } else {
      x_next = rk4_step_with_end(system, t, x, step, f, &f_next);
    }
    ++result.steps;
    if (!x_next.allFinite()) {  // stop at the last finite state; never record NaNs
      result.stop_reason = StopReason::kDiverged;
      break;
    }
    if (options.stop_at_touchdown && x[kPz] > 0.0 && x_next[kPz] <= 0.0) {
      if constexpr (kSampled) f_next = system.derivative(t_next, x_next);
      const double s = detail::touchdown_fraction(x, f, x_next, f_next, step, kPz);
      t = t + s * step;
      x = detail::hermite(x, f, x_next, f_next, step, s);
      x[kPz] = 0.0;
      result.stop_reason = StopReason::kTouchdown;
      record(t, x);
      break;
    }
    t = t_next;
    x = x_next;
    if constexpr (!kSampled) f = f_next;
    record(t, x);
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
