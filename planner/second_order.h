// A forward-mode second-order scalar (value, gradient and Hessian over Dim seeds), just
// enough for sim's templated averaged_dynamics: +, -, *, / with doubles and jets, sin, cos,
// sqrt (the spatial model's quaternion normalization).
// The planner uses it for the exact Hessian of the Lagrangian, so the dynamics are written
// once (in sim/) and differentiated here rather than re-derived by hand. Jet2 seeds x and u;
// MotorJet adds the time since ignition, through which a motor's T, m, J vary.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace unthrottled::planner_detail {

inline constexpr int kJetDim = 8;  ///< x (6) then u (2)
inline constexpr int kMotorJetDim = kJetDim + 1;  ///< x, u, then tau (time since ignition)

template <int Dim>
struct Jet {
  using Gradient = Eigen::Matrix<double, Dim, 1>;
  using Hessian = Eigen::Matrix<double, Dim, Dim>;
  double v = 0.0;
  Gradient g = Gradient::Zero();
  Hessian h = Hessian::Zero();

  Jet() = default;
  Jet(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  static Jet variable(double value, int index) {
    Jet j(value);
    j.g[index] = 1.0;
    return j;
  }
  /// A function of seed `index` alone, with value f0, slope f1 and curvature f2.
  static Jet of_seed(int index, double f0, double f1, double f2) {
    Jet j(f0);
    j.g[index] = f1;
    j.h(index, index) = f2;
    return j;
  }
};

using Jet2 = Jet<kJetDim>;
using MotorJet = Jet<kMotorJetDim>;

template <int D>
inline Jet<D> operator+(const Jet<D>& a, const Jet<D>& b) {
  Jet<D> r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int D>
inline Jet<D> operator-(const Jet<D>& a, const Jet<D>& b) {
  Jet<D> r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int D>
inline Jet<D> operator-(const Jet<D>& a) {
  Jet<D> r;
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int D>
inline Jet<D> operator*(const Jet<D>& a, const Jet<D>& b) {
  Jet<D> r;
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  r.h = a.h * b.v + b.h * a.v + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int D>
inline Jet<D> operator*(const Jet<D>& a, double s) {
  Jet<D> r;
  r.v = a.v * s;
  r.g = a.g * s;
  r.h = a.h * s;
  return r;
}
template <int D>
inline Jet<D> operator*(double s, const Jet<D>& a) { return a * s; }
template <int D>
inline Jet<D> operator/(const Jet<D>& a, double s) { return a * (1.0 / s); }
template <int D>
inline Jet<D> operator+(const Jet<D>& a, double s) {
  Jet<D> r = a;
  r.v += s;
  return r;
}
template <int D>
inline Jet<D> operator+(double s, const Jet<D>& a) { return a + s; }
template <int D>
inline Jet<D> operator-(const Jet<D>& a, double s) { return a + (-s); }
template <int D>
inline Jet<D> operator-(double s, const Jet<D>& a) { return (-a) + s; }

/// Chain rule for a scalar function with value f0, slope f1 and curvature f2 at a.v.
template <int D>
inline Jet<D> chain(const Jet<D>& a, double f0, double f1, double f2) {
  Jet<D> r;
  r.v = f0;
  r.g = f1 * a.g;
  r.h = f1 * a.h + f2 * a.g * a.g.transpose();
  return r;
}
/// 1 / b, and quotients by a jet (the mass and inertia of a burning motor).
template <int D>
inline Jet<D> reciprocal(const Jet<D>& b) {
  const double r = 1.0 / b.v;
  return chain(b, r, -r * r, 2.0 * r * r * r);
}
template <int D>
inline Jet<D> operator/(const Jet<D>& a, const Jet<D>& b) { return a * reciprocal(b); }
template <int D>
inline Jet<D> operator/(double s, const Jet<D>& b) { return s * reciprocal(b); }

template <int D>
inline Jet<D> sin(const Jet<D>& a) { return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
template <int D>
inline Jet<D> cos(const Jet<D>& a) { return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }
template <int D>
inline Jet<D> sqrt(const Jet<D>& a) {
  const double r = std::sqrt(a.v);
  return chain(a, r, 0.5 / r, -0.25 / (r * a.v));
}

}  // namespace unthrottled::planner_detail

namespace Eigen {
template <int D>
struct NumTraits<unthrottled::planner_detail::Jet<D>> : NumTraits<double> {
  using Real = unthrottled::planner_detail::Jet<D>;
  using NonInteger = unthrottled::planner_detail::Jet<D>;
  using Nested = unthrottled::planner_detail::Jet<D>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 80,
    MulCost = 200
  };
};
}  // namespace Eigen
