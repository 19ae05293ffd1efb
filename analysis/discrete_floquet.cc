#include "unthrottled/analysis/discrete_floquet.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "unthrottled/analysis/monodromy.h"
#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/sampled_loop.h"
#include "unthrottled/sim/simulate.h"

namespace unthrottled {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// The plant state the map acts on: the body, and the actuator's angle and rate behind it.
int map_dimension(PlantModel model) { return model == PlantModel::kActuator ? 8 : kStateDim; }

// One oscillation period of the sampled loop from the sample instant t = 0 (the law's
// state, its held command and its servo start afresh from x); `samples` (may be null)
// receives x(0), x(h), ..., x(Pi - h).
Eigen::VectorXd period_map(const FlightSetup& setup, const PeriodGrid& grid,
                           const Eigen::VectorXd& x, std::vector<Eigen::VectorXd>* samples) {
  LawComputer computer(setup.law, setup.reference, nullptr, nullptr,
                       setup.sampling.control_period());
  SampledLoop loop({setup.model, setup.plant, setup.plant_motor, setup.actuator,
                    setup.law.vehicle.delta_max},
                   &computer, setup.sampling, sample_clock(setup.sampling, grid.step()));
  SampledLoop::Vector start = loop.initial_state(x.head<kStateDim>());
  start.head(x.size()) = x;  // the actuator where x has it
  SimulationOptions o;
  o.step = grid.step();
  o.t_max = grid.period;
  o.stop_at_touchdown = false;
  o.keep_trajectory = samples != nullptr;
  const auto result = simulate(loop, 0.0, start, o);
  if (samples) {
    samples->clear();
    for (std::size_t k = 0; k + 1 < result.x.size(); ++k) samples->push_back(result.x[k].head(x.size()));
  }
  return result.final_state.head(x.size());
}

// Central differences of period_map (monodromy_central's step, eps = 1e-5).
Eigen::MatrixXd central_monodromy(const FlightSetup& setup, const PeriodGrid& grid,
                                  const Eigen::VectorXd& x0) {
  const Eigen::Index n = x0.size();
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = 1e-5 * (1.0 + std::abs(x0[i]));
    Eigen::VectorXd xp = x0, xm = x0;
    xp[i] += d;
    xm[i] -= d;
    m.col(i) = (period_map(setup, grid, xp, nullptr) - period_map(setup, grid, xm, nullptr)) / (2.0 * d);
  }
  return m;
}

}  // namespace

std::string discrete_floquet_problem(const FlightSetup& setup, int steps_per_period) {
  const DiscreteLawSettings& d = setup.sampling;
  const double period = 2.0 * std::numbers::pi / setup.law.omega;
  const double h = period / steps_per_period;
  const int per_period = whole_steps_per_period(1.0 / period, d.control_period());
  const int per_sample = whole_steps_per_period(d.rate_hz, h);
  if (per_period == 0 || per_sample == 0)
    return "floquet needs the oscillation period 1/nu = " + number(period) +
           " s to be a whole number of control periods 1/rate_hz = " + number(d.control_period()) +
           " s (it is " + number(period * d.rate_hz) + ") and the control period a whole number "
           "of RK4 steps Pi/steps_per_period = " + number(h) + " s (it is " +
           number(d.control_period() / h) + ")";
  if (d.servo_rate_hz > 0.0 && whole_steps_per_period(d.servo_rate_hz, h) == 0)
    return "floquet needs the servo period 1/servo_rate_hz = " + number(1.0 / d.servo_rate_hz) +
           " s to be a whole number of RK4 steps " + number(h) + " s";
  if (d.servo_step > 0.0 || d.sensor_step.cwiseAbs().maxCoeff() > 0.0)
    return "floquet needs no sensor or servo quantization (it makes the period map piecewise constant)";
  return "";
}

FloquetResult discrete_floquet_analysis(const FlightSetup& setup, const FloquetOptions& options) {
  if (const std::string problem = discrete_floquet_problem(setup, options.steps_per_period);
      !problem.empty())
    throw std::invalid_argument(problem);
  if (setup.integral) throw std::invalid_argument("floquet of the discrete law has no integral action");
  if (setup.model == PlantModel::kActuator && !setup.actuator)
    throw std::invalid_argument("floquet_analysis: the actuator model needs an actuator");
  const PeriodGrid grid{2.0 * std::numbers::pi / setup.law.omega, options.steps_per_period};
  FloquetResult r;
  r.model = setup.model;
  r.method = MonodromyMethod::kCentral;
  r.orbit_search = OrbitSearch::kTransient;
  r.period = grid.period;
  r.nu_hz = 1.0 / grid.period;
  const State& setpoint = setup.reference.x;
  const int n = map_dimension(setup.model);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  x.head<kStateDim>() = setpoint;
  const int max_periods = std::max(1, static_cast<int>(std::ceil(options.orbit.max_transient_time / grid.period)));
  r.status = OrbitStatus::kNoConvergence;
  for (int k = 1; k <= max_periods; ++k) {
    const Eigen::VectorXd next = period_map(setup, grid, x, nullptr);
    r.periods_integrated = k;
    if (!detail::within_limits(next, setpoint, options.orbit)) {
      r.status = OrbitStatus::kDiverged;
      return r;
    }
    r.residual = (next - x).cwiseAbs().maxCoeff();
    x = next;
    if (r.residual < options.orbit.transient_tolerance) {
      r.status = OrbitStatus::kFound;
      break;
    }
  }
  if (r.status != OrbitStatus::kFound) return r;
  r.orbit_exists = true;
  r.orbit_point = x;
  std::vector<Eigen::VectorXd> samples;
  period_map(setup, grid, x, &samples);
  r.peak_to_peak = peak_to_peak(samples);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(n);
  for (const Eigen::VectorXd& s : samples) mean += s;
  r.orbit_mean = mean / static_cast<double>(samples.size());
  r.hover_pz_offset = r.orbit_mean[state::kPz] - setpoint[state::kPz];
  r.monodromy = central_monodromy(setup, grid, x);
  r.multipliers = floquet_multipliers(r.monodromy);
  r.exponents = floquet_exponents(r.multipliers, grid.period);
  r.max_abs_multiplier = r.multipliers.cwiseAbs().maxCoeff();
  r.stable = r.max_abs_multiplier < 1.0;
  return r;
}

}  // namespace unthrottled
