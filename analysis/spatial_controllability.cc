#include "unthrottled/analysis/spatial_controllability.h"

#include <cmath>

#include "unthrottled/analysis/lie_brackets.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/units.h"

namespace unthrottled::spatial {
namespace {

using detail::constant;
constexpr int kN = kExtendedDim;
// The dynamics do not depend on the velocity (no drag): brackets differentiate in the last
// kK coordinates only (test SpatialLieBrackets.MatchFiniteDifferencesOfTheLowerBrackets).
constexpr int kK = kExtendedDim - extended::kQx;

template <typename Scalar>
using Vec = lie::Vec<kN, Scalar>;

/// Thrust, mass and inertia as Scalar constants: full_dynamics then never makes a Scalar
/// from a number, which a thrice-nested AutoDiffScalar cannot be made from.
template <typename Scalar>
Propulsion<Scalar> propulsion(const Vehicle& v) {
  Propulsion<Scalar> p{constant<Scalar>(v.thrust), constant<Scalar>(v.mass), {}};
  for (int i = 0; i < 3; ++i) p.inertia[i] = constant<Scalar>(v.inertia[i]);
  return p;
}

/// The rows v, q_v, w of full_dynamics at the extended state s and roll torque tau.
template <typename Scalar>
Vec<Scalar> drift_rows(const Vec<Scalar>& s, const Scalar& tau, const Vehicle& v) {
  using std::sqrt;
  StateT<Scalar> x;
  for (int i = 0; i < 3; ++i) {
    x[state::kPx + i] = constant<Scalar>(0.0);
    x[state::kVx + i] = s[extended::kVx + i];
    x[state::kQx + i] = s[extended::kQx + i];
    x[state::kWx + i] = s[extended::kWx + i];
  }
  const Scalar qv2 = s[extended::kQx] * s[extended::kQx] + s[extended::kQy] * s[extended::kQy] +
                     s[extended::kQz] * s[extended::kQz];
  x[state::kQw] = sqrt(1.0 - qv2);
  const GimbalT<Scalar> delta(s[extended::kDelta1], s[extended::kDelta2]);
  const StateT<Scalar> dx = full_dynamics<Scalar, Scalar>(x, delta, tau, v, propulsion<Scalar>(v));
  Vec<Scalar> f;
  for (int i = 0; i < 3; ++i) {
    f[extended::kVx + i] = dx[state::kVx + i];
    f[extended::kQx + i] = dx[state::kQx + i];
    f[extended::kWx + i] = dx[state::kWx + i];
  }
  f[extended::kDelta1] = constant<Scalar>(0.0);
  f[extended::kDelta2] = constant<Scalar>(0.0);
  return f;
}

/// f(s): no roll torque input.
struct DriftField {
  Vehicle vehicle;
  template <typename Scalar>
  Vec<Scalar> operator()(const Vec<Scalar>& s) const {
    return drift_rows<Scalar>(s, constant<Scalar>(0.0), vehicle);
  }
};

/// g3(s) = df/dtau_roll at tau = 0 (one more level of forward AD).
struct RollTorqueField {
  Vehicle vehicle;
  template <typename Scalar>
  Vec<Scalar> operator()(const Vec<Scalar>& s) const {
    using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<Scalar, 1, 1>>;
    const Eigen::Matrix<Scalar, 1, 1> zero(constant<Scalar>(0.0)), one(constant<Scalar>(1.0));
    Vec<Dual> sd;
    for (int i = 0; i < kN; ++i) sd[i] = Dual(s[i], zero);
    const Vec<Dual> fd = drift_rows<Dual>(sd, Dual(constant<Scalar>(0.0), one), vehicle);
    Vec<Scalar> g;
    for (int i = 0; i < kN; ++i) g[i] = fd[i].derivatives()[0];
    return g;
  }
};

Eigen::Matrix<double, kN, 3> input_columns(const ExtendedState& s, const Vehicle& v) {
  Eigen::Matrix<double, kN, 3> b;
  b.col(0) = lie::UnitField<kN>{extended::kDelta1}(s);
  b.col(1) = lie::UnitField<kN>{extended::kDelta2}(s);
  b.col(2) = RollTorqueField{v}(s);
  return b;
}

}  // namespace

ExtendedState extended_state(const Eigen::Vector3d& v, const Eigen::Vector4d& q_wxyz,
                             const Eigen::Vector3d& w, const Eigen::Vector2d& delta) {
  const Eigen::Vector4d q = (q_wxyz[0] < 0.0 ? -1.0 : 1.0) * q_wxyz.normalized();
  ExtendedState s;
  s << v, q.tail<3>(), w, delta;
  return s;
}

ExtendedState extended_drift(const ExtendedState& s, const Vehicle& v) { return DriftField{v}(s); }

std::vector<std::string> lie_bracket_labels(bool roll_actuator) {
  std::vector<std::string> labels = {"g1", "g2", "[f,g1]", "[f,g2]", "[f,[f,g1]]", "[f,[f,g2]]",
                                     "[f,[f,[f,g1]]]", "[f,[f,[f,g2]]]", "[[f,g1],g1]", "[[f,g2],g2]",
                                     "[[f,[f,g1]],[f,[f,g2]]]", "[[f,g1],[f,[f,g2]]]"};
  if (roll_actuator) labels.insert(labels.end(), {"g3", "[f,g3]"});
  return labels;
}

Eigen::MatrixXd lie_bracket_matrix(const ExtendedState& s, const Vehicle& v) {
  const DriftField f{v};
  const lie::UnitField<kN> g1{extended::kDelta1}, g2{extended::kDelta2};
  const auto fg1 = lie::bracket<kN, kK>(f, g1);
  const auto fg2 = lie::bracket<kN, kK>(f, g2);
  const auto ffg1 = lie::bracket<kN, kK>(f, fg1);
  const auto ffg2 = lie::bracket<kN, kK>(f, fg2);
  const std::vector<ExtendedState> columns = {
      g1(s), g2(s), fg1(s), fg2(s), ffg1(s), ffg2(s),
      lie::bracket<kN, kK>(f, ffg1)(s), lie::bracket<kN, kK>(f, ffg2)(s),
      lie::bracket<kN, kK>(fg1, g1)(s), lie::bracket<kN, kK>(fg2, g2)(s),
      lie::bracket<kN, kK>(ffg1, ffg2)(s), lie::bracket<kN, kK>(fg1, ffg2)(s)};
  Eigen::MatrixXd m(kN, columns.size() + (v.roll_actuator ? 2 : 0));
  for (std::size_t j = 0; j < columns.size(); ++j) m.col(static_cast<Eigen::Index>(j)) = columns[j];
  if (v.roll_actuator) {
    const RollTorqueField g3{v};
    m.col(m.cols() - 2) = g3(s);
    m.col(m.cols() - 1) = lie::bracket<kN, kK>(f, g3)(s);
  }
  return m;
}

Eigen::MatrixXd kalman_matrix(const ExtendedState& s, const Vehicle& v) {
  ExtendedState value;
  lie::Mat<kN, double> a;
  lie::value_and_jacobian<kN, kK>(DriftField{v}, s, &value, &a);
  const Eigen::Matrix<double, kN, 3> b = input_columns(s, v);
  if (v.roll_actuator) return lie::kalman_matrix<kN, 3>(a, b);
  return lie::kalman_matrix<kN, 2>(a, b.leftCols<2>());
}

ControllabilityPoint controllability_at(const std::string& label, const ExtendedState& s,
                                        const Vehicle& v) {
  return rank_point<ControllabilityPoint>(label, s, v.thrust, kalman_matrix(s, v), lie_bracket_matrix(s, v));
}

ControllabilityReport controllability_report(const Vehicle& v) {
  ControllabilityReport r;
  r.roll_actuator = v.roll_actuator;
  r.input_dim = v.roll_actuator ? 3 : 2;
  r.axisymmetric = v.inertia[0] == v.inertia[1];
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const auto about = [](double angle, const Eigen::Vector3d& axis) {
    const Eigen::Vector3d u = axis.normalized();
    return Eigen::Vector4d(std::cos(angle / 2), std::sin(angle / 2) * u[0], std::sin(angle / 2) * u[1],
                           std::sin(angle / 2) * u[2]);
  };
  const Eigen::Vector4d upright(1, 0, 0, 0);
  r.points.push_back(controllability_at("hover", ExtendedState::Zero(), v));
  r.points.push_back(controllability_at(
      "tilted 10 deg, gimbal 5 deg, 2 deg",
      extended_state(zero, about(10 * kDeg, {1, 1, 0}), zero, {5 * kDeg, 2 * kDeg}), v));
  r.points.push_back(controllability_at(
      "moving, turning, rolled 30 deg",
      extended_state({1.0, 0.5, -0.5}, about(30 * kDeg, {0.1, -0.2, 1}), {0.5, -0.3, 0.2},
                     {-10 * kDeg, 4 * kDeg}),
      v));
  r.points.push_back(controllability_at("gimbal at its limit",
                                        extended_state(zero, upright, zero, {v.delta_max, 0.0}), v));
  Vehicle unpowered = v;
  unpowered.thrust = 0.0;
  r.zero_thrust = controllability_at("hover, T = 0", ExtendedState::Zero(), unpowered);
  r.thrust_to_weight = v.thrust / v.weight();
  return r;
}

}  // namespace unthrottled::spatial
