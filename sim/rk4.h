// Classical fixed-step fourth-order Runge-Kutta for any system with
//   `Vector derivative(double t, const Vector& x) const`.
#pragma once

namespace unthrottled {

/// The RK4 combination from k1 = f(t, x), with `f_mid` evaluating f at t + h/2 and `f_end`
/// at t + h (so a system can share what the two middle stages have in common).
template <class Vector, class Mid, class End>
Vector rk4_combine(const Vector& x, double h, const Vector& k1, const Mid& f_mid,
                   const End& f_end) {
  const double half = 0.5 * h;
  const Vector k2 = f_mid(Vector(x + half * k1));
  const Vector k3 = f_mid(Vector(x + half * k2));
  const Vector k4 = f_end(Vector(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

/// One RK4 step from (t, x) with step h; `k1` = f(t, x) is supplied when already known.
/// A system with a member `rk4_step(t, x, h, k1)` (same contract) is stepped by it.
template <class System>
typename System::Vector rk4_step(const System& system, double t,
                                 const typename System::Vector& x, double h,
                                 const typename System::Vector& k1) {
  using Vector = typename System::Vector;
  if constexpr (requires { system.rk4_step(t, x, h, k1); }) {
    return system.rk4_step(t, x, h, k1);
  } else {
    return rk4_combine(
        x, h, k1, [&](const Vector& y) { return system.derivative(t + 0.5 * h, y); },
        [&](const Vector& y) { return system.derivative(t + h, y); });
  }
}

/// An RK4 step that also returns f(t + h, x_next) in `f_end` (the next step's k1). A
/// system with a member `rk4_step(t, x, h, k1, &f_end)` shares what that evaluation has in
/// common with the step's last stage (e.g. the oscillation phase).
template <class System>
typename System::Vector rk4_step_with_end(const System& system, double t,
                                          const typename System::Vector& x, double h,
                                          const typename System::Vector& k1,
                                          typename System::Vector* f_end) {
  if constexpr (requires { system.rk4_step(t, x, h, k1, f_end); }) {
    return system.rk4_step(t, x, h, k1, f_end);
  } else {
    typename System::Vector x_next = rk4_step(system, t, x, h, k1);
    *f_end = system.derivative(t + h, x_next);
    return x_next;
  }
}

template <class System>
typename System::Vector rk4_step(const System& system, double t,
                                 const typename System::Vector& x, double h) {
  return rk4_step(system, t, x, h, system.derivative(t, x));
}

}  // namespace unthrottled
