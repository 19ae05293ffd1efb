#include "unthrottled/analysis/controllability.h"

#include <Eigen/SVD>
#include <unsupported/Eigen/AutoDiff>

#include <type_traits>

namespace unthrottled::detail {

/// The constant c as Scalar: a double, or a (nested) AutoDiffScalar with zero derivatives
/// (nested AutoDiffScalar has no converting constructor from double beyond one level).
template <typename Scalar>
struct Constant {
  static Scalar make(double c) { return Scalar(c); }
};
template <typename Derivatives>
struct Constant<Eigen::AutoDiffScalar<Derivatives>> {
  static Eigen::AutoDiffScalar<Derivatives> make(double c) {
    using Inner = typename Derivatives::Scalar;
    Derivatives d;
    for (Eigen::Index j = 0; j < d.size(); ++j) d[j] = Constant<Inner>::make(0.0);
    return Eigen::AutoDiffScalar<Derivatives>(Constant<Inner>::make(c), d);
  }
};
template <typename Scalar>
Scalar constant(double c) {
  return Constant<Scalar>::make(c);
}

/// An AutoDiffScalar nested three or more deep: its Real type is itself an AutoDiffScalar
/// that a double does not convert to, so Eigen's double * x overloads do not apply.
template <typename DerType>
using PlainAutoDiff =
    Eigen::AutoDiffScalar<typename Eigen::internal::remove_all<DerType>::type::PlainObject>;
template <typename DerType>
inline constexpr bool kDeepAutoDiff = !std::is_convertible_v<
    double, typename Eigen::NumTraits<typename PlainAutoDiff<DerType>::Scalar>::Real>;

}  // namespace unthrottled::detail

namespace Eigen {
// double (op) x and x (op) double for deeply nested x (third derivatives of full_dynamics, whose constant
// coefficients are doubles): lift the double to a constant of x's type. Found by ADL.
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator*(double a, const AutoDiffScalar<DerType>& b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return unthrottled::detail::constant<Plain>(a) * Plain(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator*(const AutoDiffScalar<DerType>& a, double b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return Plain(a) * unthrottled::detail::constant<Plain>(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator+(double a, const AutoDiffScalar<DerType>& b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return unthrottled::detail::constant<Plain>(a) + Plain(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator+(const AutoDiffScalar<DerType>& a, double b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return Plain(a) + unthrottled::detail::constant<Plain>(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator-(double a, const AutoDiffScalar<DerType>& b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return unthrottled::detail::constant<Plain>(a) - Plain(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator-(const AutoDiffScalar<DerType>& a, double b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return Plain(a) - unthrottled::detail::constant<Plain>(b);
}
}  // namespace Eigen

#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

using detail::constant;

template <typename Scalar>
using Vec = Eigen::Matrix<Scalar, kExtendedDim, 1>;
template <typename Scalar>
using Mat = Eigen::Matrix<Scalar, kExtendedDim, kExtendedDim>;

/// f(s): the rows vx, vz, theta, q of sim's full_dynamics, and 0 for delta.
struct DriftField {
  Vehicle vehicle;
  template <typename Scalar>
  Vec<Scalar> operator()(const Vec<Scalar>& s) const {
    StateT<Scalar> x;
    x[state::kPx] = constant<Scalar>(0.0);
    x[state::kPz] = constant<Scalar>(0.0);
    x[state::kVx] = s[extended::kVx];
    x[state::kVz] = s[extended::kVz];
    x[state::kTheta] = s[extended::kTheta];
    x[state::kQ] = s[extended::kQ];
    const StateT<Scalar> dx = full_dynamics<Scalar>(x, s[extended::kDelta], vehicle);
    Vec<Scalar> f;
    f[extended::kVx] = dx[state::kVx];
    f[extended::kVz] = dx[state::kVz];
    f[extended::kTheta] = dx[state::kTheta];
    f[extended::kQ] = dx[state::kQ];
    f[extended::kDelta] = constant<Scalar>(0.0);
    return f;
  }
};

/// g(s) = e_5: the input delta' drives delta.
struct InputField {
  template <typename Scalar>
  Vec<Scalar> operator()(const Vec<Scalar>& /*s*/) const {
    Vec<Scalar> g;
    for (int i = 0; i < kExtendedDim; ++i) g[i] = constant<Scalar>(i == extended::kDelta ? 1.0 : 0.0);
    return g;
  }
};

/// Value and Jacobian of a field at s by one level of forward AD over Scalar.
template <class Field, typename Scalar>
void value_and_jacobian(const Field& field, const Vec<Scalar>& s, Vec<Scalar>* value,
                        Mat<Scalar>* jacobian) {
  using Dual = Eigen::AutoDiffScalar<Vec<Scalar>>;
  Vec<Dual> sd;
  for (int i = 0; i < kExtendedDim; ++i) {
    Vec<Scalar> seed;
    for (int j = 0; j < kExtendedDim; ++j) seed[j] = constant<Scalar>(i == j ? 1.0 : 0.0);
    sd[i] = Dual(s[i], seed);
  }
  const Vec<Dual> fd = field(sd);
  for (int i = 0; i < kExtendedDim; ++i) {
    (*value)[i] = fd[i].value();
    for (int j = 0; j < kExtendedDim; ++j) (*jacobian)(i, j) = fd[i].derivatives()[j];
  }
}

/// [a, b](s) = Db(s) a(s) - Da(s) b(s); itself a field, so brackets nest (each level adds
/// one level of AD to the fields inside it).
template <class A, class B>
struct Bracket {
  A a;
  B b;
  template <typename Scalar>
  Vec<Scalar> operator()(const Vec<Scalar>& s) const {
    Vec<Scalar> va, vb;
    Mat<Scalar> ja, jb;
    value_and_jacobian(a, s, &va, &ja);
    value_and_jacobian(b, s, &vb, &jb);
    return jb * va - ja * vb;
  }
};

template <class A, class B>
Bracket<A, B> bracket(const A& a, const B& b) {
  return Bracket<A, B>{a, b};
}

}  // namespace

ExtendedState extended_drift(const ExtendedState& s, const Vehicle& v) {
  return DriftField{v}(s);
}

ExtendedMatrix lie_bracket_matrix(const ExtendedState& s, const Vehicle& v) {
  const DriftField f{v};
  const InputField g;
  const auto fg = bracket(f, g);
  const auto ffg = bracket(f, fg);
  const auto fffg = bracket(f, ffg);
  const auto fgg = bracket(fg, g);
  ExtendedMatrix m;
  m.col(0) = g(s);
  m.col(1) = fg(s);
  m.col(2) = ffg(s);
  m.col(3) = fffg(s);
  m.col(4) = fgg(s);
  return m;
}

ExtendedMatrix kalman_matrix(const ExtendedState& s, const Vehicle& v) {
  ExtendedState value;
  ExtendedMatrix a;
  value_and_jacobian(DriftField{v}, s, &value, &a);
  ExtendedMatrix k;
  ExtendedState column = InputField{}(s);
  for (int i = 0; i < kExtendedDim; ++i) {
    k.col(i) = column;
    column = a * column;
  }
  return k;
}

Eigen::VectorXd normalized_singular_values(const Eigen::MatrixXd& m) {
  Eigen::MatrixXd scaled = m;
  for (Eigen::Index j = 0; j < scaled.cols(); ++j) {
    const double n = scaled.col(j).norm();
    if (n > 0.0) scaled.col(j) /= n;
  }
  return Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
}

int numerical_rank(const Eigen::MatrixXd& m, double tolerance) {
  const Eigen::VectorXd sv = normalized_singular_values(m);
  if (sv.size() == 0 || sv[0] == 0.0) return 0;
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > tolerance * sv[0]) ++rank;
  return rank;
}

ControllabilityPoint controllability_at(const std::string& label, const ExtendedState& s,
                                        const Vehicle& v) {
  ControllabilityPoint p;
  p.label = label;
  p.s = s;
  p.thrust = v.thrust;
  const ExtendedMatrix k = kalman_matrix(s, v);
  p.lie_matrix = lie_bracket_matrix(s, v);
  p.kalman_rank = numerical_rank(k);
  p.lie_rank = numerical_rank(p.lie_matrix);
  p.kalman_singular_values = normalized_singular_values(k);
  p.lie_singular_values = normalized_singular_values(p.lie_matrix);
  return p;
}

ControllabilityReport controllability_report(const Vehicle& v, ThrustFactorModel model) {
  ControllabilityReport r;
  auto state = [](double vx, double vz, double theta, double q, double delta) {
    ExtendedState s;
    s[extended::kVx] = vx;
    s[extended::kVz] = vz;
    s[extended::kTheta] = theta;
    s[extended::kQ] = q;
    s[extended::kDelta] = delta;
    return s;
  };
  r.points.push_back(controllability_at("hover", ExtendedState::Zero(), v));
  r.points.push_back(controllability_at("tilted 10 deg, gimbal 5 deg",
                                        state(0, 0, 10 * kDeg, 0, 5 * kDeg), v));
  r.points.push_back(controllability_at("moving, pitching",
                                        state(1.0, -0.5, -5 * kDeg, 0.5, -10 * kDeg), v));
  r.points.push_back(controllability_at("gimbal at its limit",
                                        state(0, 0, 0, 0, v.delta_max), v));
  Vehicle unpowered = v;
  unpowered.thrust = 0.0;
  r.zero_thrust = controllability_at("hover, T = 0", ExtendedState::Zero(), unpowered);
  r.thrust_to_weight = v.thrust_to_weight();
  r.min_thrust_to_weight = 1.0;
  r.max_thrust_to_weight = max_thrust_to_weight(v.delta_max, model);
  r.hover_capable =
      r.thrust_to_weight > r.min_thrust_to_weight && r.thrust_to_weight < r.max_thrust_to_weight;
  return r;
}

}  // namespace unthrottled
