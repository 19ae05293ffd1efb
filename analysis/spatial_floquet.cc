#include "unthrottled/analysis/spatial_floquet.h"

#include <complex>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "unthrottled/analysis/monodromy.h"
#include "unthrottled/sim/spatial_dynamics.h"

namespace unthrottled::spatial {
namespace {

constexpr int kRotation = 6;  // chart index of the rotation vector's first component

Eigen::Quaterniond attitude(const Eigen::VectorXd& x) {
  return Eigen::Quaterniond(x[state::kQw], x[state::kQx], x[state::kQy], x[state::kQz]).normalized();
}

// The chart about x0: d = x (-) x0 with the attitude as the body rotation vector of
// q0^-1 q; plus is its inverse, q = q0 exp(phi / 2).
template <class Vector>
Eigen::VectorXd chart_minus(const Vector& x, const Vector& x0) {
  const int n = static_cast<int>(x.size()) - 1;
  Eigen::VectorXd d(n);
  d.head<6>() = (x - x0).template head<6>();
  const Eigen::AngleAxisd rotation(attitude(x0).conjugate() * attitude(x));
  d.segment<3>(kRotation) = rotation.angle() * rotation.axis();
  d.tail(n - 9) = (x - x0).tail(n - 9);
  return d;
}

template <class Vector>
Vector chart_plus(const Vector& x0, const Eigen::VectorXd& d) {
  Vector x = x0;
  x.template head<6>() += d.head<6>();
  const Eigen::Vector3d phi = d.segment<3>(kRotation);
  const double angle = phi.norm();
  Eigen::Quaterniond q = attitude(x0);
  if (angle > 0.0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
  x.template segment<4>(state::kQw) << q.w(), q.x(), q.y(), q.z();
  x.tail(x.size() - 10) += d.tail(d.size() - 9);
  return x;
}

// The multipliers of the whole chart monodromy left when each controlled one takes its
// nearest: the roll pair (the roll direction at a tilted orbit point mixes the chart's
// rotation components, so it is not the roll row and column alone).
Eigen::VectorXcd neutral_multipliers(const Eigen::VectorXcd& all, const Eigen::VectorXcd& controlled) {
  std::vector<bool> taken(all.size(), false);
  for (Eigen::Index i = 0; i < controlled.size(); ++i) {
    Eigen::Index nearest = -1;
    for (Eigen::Index j = 0; j < all.size(); ++j)
      if (!taken[j] && (nearest < 0 || std::abs(all[j] - controlled[i]) < std::abs(all[nearest] - controlled[i])))
        nearest = j;
    if (nearest >= 0) taken[nearest] = true;
  }
  std::vector<std::complex<double>> left;
  for (Eigen::Index j = 0; j < all.size(); ++j)
    if (!taken[j]) left.push_back(all[j]);
  return Eigen::Map<const Eigen::VectorXcd>(left.data(), static_cast<Eigen::Index>(left.size()));
}

template <class System>
FloquetResult analyze(const System& system, const typename System::Vector& start,
                      const FlightSetup& setup, const FloquetOptions& options) {
  using Vector = typename System::Vector;
  FloquetResult r;
  r.model = setup.model;
  r.method = MonodromyMethod::kCentral;
  r.orbit_search = OrbitSearch::kTransient;
  r.period = 2.0 * 3.141592653589793 / setup.law.omega;
  r.nu_hz = 1.0 / r.period;
  const PeriodGrid grid{r.period, options.steps_per_period};
  const PeriodicOrbit<Vector> orbit = transient_orbit(system, grid, start, setup.reference.r, options.orbit);
  r.status = orbit.status;
  r.periods_integrated = orbit.iterations;
  r.residual = orbit.residual;
  if (orbit.status != OrbitStatus::kFound) return r;
  r.orbit_exists = true;
  r.orbit_point = orbit.point;
  const int n = System::kDim - 1;
  r.monodromy.resize(n, n);
  const double eps = options.difference_step;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    d[j] = eps;
    const Vector up = stroboscopic_map(system, grid, chart_plus(orbit.point, d));
    const Vector down = stroboscopic_map(system, grid, chart_plus(orbit.point, Eigen::VectorXd(-d)));
    r.monodromy.col(j) = (chart_minus(up, orbit.point) - chart_minus(down, orbit.point)) / (2.0 * eps);
  }
  // The controlled coordinates: all but the roll angle (rotation about z_b) and the roll
  // rate when the vehicle has no roll actuator.
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (setup.law.vehicle.roll_actuator || (i != kRotation + 2 && i != state::kWz - 1)) kept.push_back(i);
  r.neutral_multipliers = n - static_cast<int>(kept.size());
  r.multipliers = floquet_multipliers(r.monodromy(kept, kept));
  r.neutral = neutral_multipliers(floquet_multipliers(r.monodromy), r.multipliers);
  r.exponents = floquet_exponents(r.multipliers, r.period);
  r.max_abs_multiplier = r.multipliers.cwiseAbs().maxCoeff();
  r.stable = r.max_abs_multiplier < 1.0;
  Vector low = orbit.samples.front(), high = low, sum = Vector::Zero();
  for (const Vector& s : orbit.samples) {
    low = low.cwiseMin(s);
    high = high.cwiseMax(s);
    sum += s;
  }
  r.peak_to_peak = high - low;
  r.orbit_mean = sum / static_cast<double>(orbit.samples.size());
  r.hover_pz_offset = r.orbit_mean[state::kPz] - setup.reference.r[error::kPx + 2];
  return r;
}

}  // namespace

FloquetResult floquet_analysis(const FlightSetup& setup, const FloquetOptions& options) {
  if (options.steps_per_period < 1) throw std::invalid_argument("spatial floquet: steps_per_period < 1");
  if (setup.integral) throw std::invalid_argument("spatial floquet: the law with integral action is not analysed");
  const LoopParts parts{setup.plant, setup.law, setup.reference};
  State start = upright_at_rest(setup.reference.r.segment<3>(error::kPx));
  switch (setup.model) {
    case PlantModel::kFull: return analyze(FullClosedLoop{parts, {}}, start, setup, options);
    case PlantModel::kAveraged: return analyze(AveragedClosedLoop{parts}, start, setup, options);
    case PlantModel::kActuator: {
      if (!setup.actuator) throw std::invalid_argument("spatial floquet: the actuator model needs an actuator");
      const ActuatorClosedLoop system{parts, {}, *setup.actuator};
      ActuatorClosedLoop::Vector x0 = ActuatorClosedLoop::Vector::Zero();
      x0.head<kStateDim>() = start;
      const Command c = oscillatory_tvc_at_phase(setup.law, setup.law.gains, oscillation_phase(setup.law, 0.0),
                                                 start, setup.reference, law_thrust_at(setup.law, 0.0));
      x0[state::kDelta1Act] = c.delta[0];
      x0[state::kDelta2Act] = c.delta[1];
      return analyze(system, x0, setup, options);
    }
  }
  throw std::invalid_argument("spatial floquet: unknown plant model");
}

FloquetResult floquet_at_frequency(const FlightSetup& setup, double nu_hz, const FloquetOptions& options) {
  FlightSetup at = setup;
  at.law.omega = 2.0 * 3.141592653589793 * nu_hz;
  FloquetResult r = floquet_analysis(at, options);
  r.nu_hz = nu_hz;
  return r;
}

std::string chart_coordinate_name(Eigen::Index i) {
  static const char* const names[] = {"px", "py", "pz", "vx", "vy", "vz", "rx", "ry", "rz", "wx", "wy", "wz",
                                      "delta_1_act", "delta_2_act", "delta_1_act_rate", "delta_2_act_rate"};
  return i >= 0 && i < 16 ? names[i] : "x" + std::to_string(i);
}

std::string state_coordinate_name(Eigen::Index i) {
  if (i >= 0 && i < kStateDim) return kStateNames[i];
  return chart_coordinate_name(i - 1);
}

}  // namespace unthrottled::spatial
