// A forward-mode second-order scalar (value, gradient and Hessian over kJetDim seeds), just
// enough for sim's templated averaged_dynamics: +, -, *, / with doubles and jets, sin, cos.
// The planner uses it for the exact Hessian of the Lagrangian, so the dynamics are written
// once (in sim/) and differentiated here rather than re-derived by hand.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace unthrottled::planner_detail {

inline constexpr int kJetDim = 8;  ///< x (6) then u (2)

struct Jet2 {
  using Gradient = Eigen::Matrix<double, kJetDim, 1>;
  using Hessian = Eigen::Matrix<double, kJetDim, kJetDim>;
  double v = 0.0;
  Gradient g = Gradient::Zero();
  Hessian h = Hessian::Zero();

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  static Jet2 variable(double value, int index) {
    Jet2 j(value);
    j.g[index] = 1.0;
    return j;
  }
};

inline Jet2 operator+(const Jet2& a, const Jet2& b) {
  Jet2 r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
inline Jet2 operator-(const Jet2& a, const Jet2& b) {
  Jet2 r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
inline Jet2 operator-(const Jet2& a) {
  Jet2 r;
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
inline Jet2 operator*(const Jet2& a, const Jet2& b) {
  Jet2 r;
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  r.h = a.h * b.v + b.h * a.v + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
inline Jet2 operator*(const Jet2& a, double s) {
  Jet2 r;
  r.v = a.v * s;
  r.g = a.g * s;
  r.h = a.h * s;
  return r;
}
inline Jet2 operator*(double s, const Jet2& a) { return a * s; }
inline Jet2 operator/(const Jet2& a, double s) { return a * (1.0 / s); }
inline Jet2 operator+(const Jet2& a, double s) {
  Jet2 r = a;
  r.v += s;
  return r;
}
inline Jet2 operator+(double s, const Jet2& a) { return a + s; }
inline Jet2 operator-(const Jet2& a, double s) { return a + (-s); }
inline Jet2 operator-(double s, const Jet2& a) { return (-a) + s; }

/// Chain rule for a scalar function with value f0, slope f1 and curvature f2 at a.v.
inline Jet2 chain(const Jet2& a, double f0, double f1, double f2) {
  Jet2 r;
  r.v = f0;
  r.g = f1 * a.g;
  r.h = f1 * a.h + f2 * a.g * a.g.transpose();
  return r;
}
inline Jet2 sin(const Jet2& a) { return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
inline Jet2 cos(const Jet2& a) { return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }

}  // namespace unthrottled::planner_detail

namespace Eigen {
template <>
struct NumTraits<unthrottled::planner_detail::Jet2> : NumTraits<double> {
  using Real = unthrottled::planner_detail::Jet2;
  using NonInteger = unthrottled::planner_detail::Jet2;
  using Nested = unthrottled::planner_detail::Jet2;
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
