// Classical fixed-step fourth-order Runge-Kutta for any system with
//   `Vector derivative(double t, const Vector& x) const`.
#pragma once

namespace unthrottled {

/// One RK4 step from (t, x) with step h; `k1` may be supplied when already known (f(t, x)).
template <class System>
typename System::Vector rk4_step(const System& system, double t,
                                 const typename System::Vector& x, double h,
                                 const typename System::Vector& k1) {
  using Vector = typename System::Vector;
  const double half = 0.5 * h;
  const Vector k2 = system.derivative(t + half, x + half * k1);
  const Vector k3 = system.derivative(t + half, x + half * k2);
  const Vector k4 = system.derivative(t + h, x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

template <class System>
typename System::Vector rk4_step(const System& system, double t,
                                 const typename System::Vector& x, double h) {
  return rk4_step(system, t, x, h, system.derivative(t, x));
}

}  // namespace unthrottled
