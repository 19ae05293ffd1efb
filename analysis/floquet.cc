#include "unthrottled/analysis/floquet.h"

#include <numbers>
#include <stdexcept>

#include "unthrottled/analysis/discrete_floquet.h"
#include "unthrottled/controller/closed_loop.h"
#include "unthrottled/parallel/worker_pool.h"

namespace unthrottled {

const char* to_string(MonodromyMethod method) {
  switch (method) {
    case MonodromyMethod::kPaper: return "paper";
    case MonodromyMethod::kCentral: return "central";
    case MonodromyMethod::kVariational: return "variational";
  }
  return "unknown";
}

bool parse_monodromy_method(const std::string& word, MonodromyMethod* method) {
  if (word == "paper") *method = MonodromyMethod::kPaper;
  else if (word == "central") *method = MonodromyMethod::kCentral;
  else if (word == "variational") *method = MonodromyMethod::kVariational;
  else return false;
  return true;
}

const char* to_string(OrbitSearch search) {
  return search == OrbitSearch::kTransient ? "transient" : "newton";
}

bool parse_orbit_search(const std::string& word, OrbitSearch* search) {
  if (word == "newton") *search = OrbitSearch::kNewton;
  else if (word == "transient") *search = OrbitSearch::kTransient;
  else return false;
  return true;
}

Eigen::VectorXcd floquet_multipliers(const Eigen::MatrixXd& monodromy) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(monodromy, false);
  std::vector<std::complex<double>> mu(solver.eigenvalues().begin(), solver.eigenvalues().end());
  std::sort(mu.begin(), mu.end(), [](const auto& a, const auto& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    return a.imag() > b.imag();
  });
  Eigen::VectorXcd out(mu.size());
  for (std::size_t i = 0; i < mu.size(); ++i) out[i] = mu[i];
  return out;
}

Eigen::VectorXcd floquet_exponents(const Eigen::VectorXcd& multipliers, double period) {
  Eigen::VectorXcd out(multipliers.size());
  for (Eigen::Index i = 0; i < multipliers.size(); ++i) out[i] = std::log(multipliers[i]) / period;
  return out;
}

State hover_setpoint(const State& setpoint) {
  State x = setpoint;
  x[state::kVx] = 0.0;
  x[state::kVz] = 0.0;
  x[state::kQ] = 0.0;
  return x;
}

FullClosedLoop full_closed_loop(const FlightSetup& setup) {
  FullClosedLoop loop;
  loop.plant = setup.plant;
  loop.law = setup.law;
  loop.reference = setup.reference;
  return loop;
}

namespace {

template <class System>
FloquetResult analyze(const System& system, const typename System::Vector& start,
                      const FlightSetup& setup, const FloquetOptions& options) {
  using Vector = typename System::Vector;
  FloquetResult r;
  r.model = setup.model;
  r.method = options.method;
  const PeriodGrid grid{2.0 * std::numbers::pi / setup.law.omega, options.steps_per_period};
  r.period = grid.period;
  r.nu_hz = 1.0 / grid.period;
  const State& setpoint = setup.reference.x;
  r.orbit_search = options.orbit_search;
  const PeriodicOrbit<Vector> orbit =
      options.orbit_search == OrbitSearch::kTransient
          ? transient_orbit(system, grid, start, setpoint, options.orbit)
          : newton_orbit(system, grid, start, setpoint, options.orbit);
  r.status = orbit.status;
  if (options.orbit_search == OrbitSearch::kTransient) {
    r.periods_integrated = orbit.iterations;
  } else {
    r.newton_iterations = orbit.iterations;
    r.periods_integrated = orbit.warmup_periods;
  }
  r.residual = orbit.residual;
  if (orbit.status != OrbitStatus::kFound) return r;
  r.orbit_exists = true;
  r.orbit_point = orbit.point;
  const Vector p2p = peak_to_peak(orbit.samples);
  r.peak_to_peak = p2p;
  Vector mean = Vector::Zero();
  for (const Vector& s : orbit.samples) mean += s;
  mean /= static_cast<double>(orbit.samples.size());  // rectangle rule: exact-order for periodic
  r.orbit_mean = mean;
  r.hover_pz_offset = mean[state::kPz] - setpoint[state::kPz];
  r.monodromy = monodromy_matrix(system, grid, orbit.point, p2p, options.method);
  r.multipliers = floquet_multipliers(r.monodromy);
  r.exponents = floquet_exponents(r.multipliers, grid.period);
  r.max_abs_multiplier = r.multipliers.cwiseAbs().maxCoeff();
  r.stable = r.max_abs_multiplier < 1.0;
  return r;
}

}  // namespace

FloquetResult floquet_analysis(const FlightSetup& setup, const FloquetOptions& options) {
  if (options.steps_per_period < 1)
    throw std::invalid_argument("floquet_analysis: steps_per_period must be >= 1");
  if (!(setup.law.omega > 0.0))
    throw std::invalid_argument("floquet_analysis: omega must be > 0");
  if (setup.sampling.discrete()) return discrete_floquet_analysis(setup, options);
  const State& sp = setup.reference.x;
  switch (setup.model) {
    case PlantModel::kFull:
      if (setup.integral) {  // the augmented orbit [x, xi_px, xi_pz]
        IntegralClosedLoop::Vector start = IntegralClosedLoop::Vector::Zero();
        start.head<kStateDim>() = sp;
        return analyze(IntegralClosedLoop{setup.plant, setup.law, setup.reference, *setup.integral}, start, setup, options);
      }
      return analyze(full_closed_loop(setup), sp, setup, options);
    case PlantModel::kAveraged: {
      AveragedClosedLoop loop;
      loop.plant = setup.plant;
      loop.law = setup.law;
      loop.reference = setup.reference;
      return analyze(loop, sp, setup, options);
    }
    case PlantModel::kActuator: {
      if (!setup.actuator)
        throw std::invalid_argument("floquet_analysis: the actuator model needs an actuator");
      ActuatorClosedLoop loop;
      loop.plant = setup.plant;
      loop.law = setup.law;
      loop.reference = setup.reference;
      loop.actuator = *setup.actuator;
      ActuatorClosedLoop::Vector start = ActuatorClosedLoop::Vector::Zero();
      start.head<kStateDim>() = sp;
      start[state::kDeltaAct] = oscillatory_tvc(setup.law, 0.0, sp, setup.reference).delta;
      return analyze(loop, start, setup, options);
    }
  }
  throw std::invalid_argument("floquet_analysis: unknown plant model");
}

FloquetResult floquet_at_frequency(const FlightSetup& setup, double nu_hz,
                                   const FloquetOptions& options) {
  FlightSetup at = setup;
  at.law.omega = 2.0 * std::numbers::pi * nu_hz;
  FloquetResult r = floquet_analysis(at, options);
  r.nu_hz = nu_hz;
  return r;
}

std::vector<FloquetResult> floquet_sweep(const FlightSetup& setup,
                                         const std::vector<double>& frequencies_hz,
                                         const FloquetOptions& options, int threads) {
  for (double nu : frequencies_hz)
    if (!(nu > 0.0)) throw std::invalid_argument("floquet_sweep: frequencies must be > 0");
  if (setup.model == PlantModel::kActuator && !setup.actuator)
    throw std::invalid_argument("floquet_sweep: the actuator model needs an actuator");
  if (options.steps_per_period < 1)
    throw std::invalid_argument("floquet_sweep: steps_per_period must be >= 1");
  std::vector<FloquetResult> results(frequencies_hz.size());
  parallel::for_each_item(static_cast<std::int64_t>(frequencies_hz.size()), threads,
                          [&](std::int64_t i) {
                            results[i] = floquet_at_frequency(setup, frequencies_hz[i], options);
                          });
  return results;
}

}  // namespace unthrottled
