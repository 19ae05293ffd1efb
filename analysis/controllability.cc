#include "unthrottled/analysis/controllability.h"

#include <Eigen/SVD>

#include "unthrottled/analysis/lie_brackets.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

using detail::constant;

template <typename Scalar>
using Vec = lie::Vec<kExtendedDim, Scalar>;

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
lie::UnitField<kExtendedDim> input_field() { return {extended::kDelta}; }

}  // namespace

ExtendedState extended_drift(const ExtendedState& s, const Vehicle& v) {
  return DriftField{v}(s);
}

ExtendedMatrix lie_bracket_matrix(const ExtendedState& s, const Vehicle& v) {
  constexpr int kN = kExtendedDim;
  const DriftField f{v};
  const auto g = input_field();
  const auto fg = lie::bracket<kN>(f, g);
  const auto ffg = lie::bracket<kN>(f, fg);
  const auto fffg = lie::bracket<kN>(f, ffg);
  const auto fgg = lie::bracket<kN>(fg, g);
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
  lie::value_and_jacobian<kExtendedDim>(DriftField{v}, s, &value, &a);
  return lie::kalman_matrix<kExtendedDim, 1>(a, input_field()(s));
}

namespace {

Eigen::MatrixXd column_normalized(const Eigen::MatrixXd& m) {
  Eigen::MatrixXd scaled = m;
  for (Eigen::Index j = 0; j < scaled.cols(); ++j) {
    const double n = scaled.col(j).norm();
    if (n > 0.0) scaled.col(j) /= n;
  }
  return scaled;
}

}  // namespace

Eigen::VectorXd normalized_singular_values(const Eigen::MatrixXd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(column_normalized(m)).singularValues();
}

std::vector<int> unreached_coordinates(const Eigen::MatrixXd& m, double tolerance) {
  const Eigen::MatrixXd scaled = column_normalized(m);
  std::vector<int> rows;
  for (Eigen::Index i = 0; i < scaled.rows(); ++i)
    if (scaled.row(i).cwiseAbs().maxCoeff() <= tolerance) rows.push_back(static_cast<int>(i));
  return rows;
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
  return rank_point<ControllabilityPoint>(label, s, v.thrust, kalman_matrix(s, v), lie_bracket_matrix(s, v));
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
