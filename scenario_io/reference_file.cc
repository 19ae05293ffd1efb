#include "unthrottled/scenario/reference_file.h"

#include <algorithm>
#include <cmath>

#include "unthrottled/scenario/csv_table.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/yaml_reader.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {

namespace {

// Tolerances: the planner satisfies its bounds to ~1e-8; values are written with
// round-trip precision, so 1e-6 (N, rad) only lets through what solver tolerance explains.
constexpr double kTolerance = 1e-6;
// The planner enforces |delta_bar| + A <= delta_max at its collocation points only; its
// quadratic input interpolant can exceed it a little between them (plan
// paper_landing.yaml; docs/results.md), and the law clips delta anyway. 0.05 rad (~3 deg)
// still catches a reference planned with another gimbal limit.
constexpr double kCouplingSlack = 0.05;

// A row's thrust input against the vehicle: dT within [dT_min, 0] up to `slack`, A = A(dT),
// |delta_bar| + A within delta_max up to kCouplingSlack. Throws InputError `where...`.
void check_thrust_input(const std::string& where, double dT, double amplitude, double delta_bar,
                        double thrust, double delta_max, ThrustFactorModel model, double slack) {
  const double dT_min = thrust_increment_min(thrust, delta_max, model);
  if (dT < dT_min - slack || dT > slack)
    throw InputError(where + "dT = " + format_number(dT) + " N is outside [" +
                   format_number(dT_min) + ", 0] for this scenario's vehicle (T = " +
                   format_number(thrust) + " N)");
  const double expected = oscillation_amplitude(std::min(dT, 0.0), thrust, model);
  if (std::abs(amplitude - expected) > kTolerance)
    throw InputError(where + "A = " + format_number(amplitude) + " rad disagrees with A(dT = " +
                   format_number(dT) + " N) = " + format_number(expected) +
                   " rad for this scenario's thrust T = " + format_number(thrust) +
                   " N: the reference was planned for another vehicle or thrust-factor model");
  if (delta_bar + amplitude > delta_max + kCouplingSlack)
    throw InputError(where + "|delta_bar| + A = " + format_number(delta_bar + amplitude) +
                   " rad exceeds delta_max = " + format_number(delta_max) + " rad");
}

// A motor plan says when it lights the motor: tau = t - t_ign in every row. Null without a
// motor in the scenario.
std::shared_ptr<const Motor> planned_motor(const CsvTable& table, const Scenario& s) {
  if (!s.motor) return nullptr;
  if (!table.has("tau"))
    throw InputError(table.file + ":1: missing column 'tau' (time since ignition): the scenario has a "
                                  "motor, so the reference must come from a motor plan");
  const double ignition = table.column("t")[0] - table.column("tau")[0];
  for (std::size_t r = 0; r < table.rows(); ++r)
    if (std::abs(table.column("t")[r] - table.column("tau")[r] - ignition) > kTolerance)
      throw InputError(table.file + ":" + std::to_string(table.lines[r]) +
                       ": t - tau differs from the first row's ignition time " + format_number(ignition, 10) + " s");
  return std::make_shared<const Motor>(s.motor->with_ignition_time(ignition));
}

}  // namespace

ReferenceTrajectory load_reference(const std::string& file, const Scenario& s) {
  const CsvTable table = read_csv(file);
  const char* names[] = {"t", "px", "pz", "vx", "vz", "theta", "q", "delta_bar", "dT", "A"};
  std::vector<const std::vector<double>*> col;
  for (const char* name : names) col.push_back(&table.column(name));
  if (table.rows() < 2) throw InputError(file + ": needs at least 2 rows of samples, has " +
                                       std::to_string(table.rows()));
  const Vehicle& v = s.vehicle;
  const ThrustFactorModel model = s.controller.thrust_factor_model;
  const std::shared_ptr<const Motor> motor = planned_motor(table, s);
  // The nominal thrust at a row: the motor's T(t), or the constant thrust.
  auto thrust_at = [&](double time) { return motor ? motor->thrust(time) : v.thrust; };
  // dT's scale for the slack below: the largest range it has.
  const double dT_scale = std::abs(thrust_increment_min(
      motor ? peak_thrust(motor->curve()).thrust : v.thrust, v.delta_max, model));
  std::vector<double> t;
  std::vector<State> x;
  std::vector<Input> u;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::string where = file + ":" + std::to_string(table.lines[r]) + ": ";
    const double time = (*col[0])[r];
    if (r > 0 && !(time > t.back()))
      throw InputError(where + "t = " + format_number(time, 10) +
                     " is not after the previous row's t = " + format_number(t.back(), 10));
    State xs;
    for (int k = 0; k < kStateDim; ++k) xs[k] = (*col[1 + k])[r];
    const double delta_bar = (*col[7])[r], dT = (*col[8])[r], amplitude = (*col[9])[r];
    const double thrust = thrust_at(time);
    const double dT_min = thrust_increment_min(thrust, v.delta_max, model);
    // Like the coupling, the bounds on dT hold at the collocation points; between them the
    // quadratic interpolant can overshoot (plan divert.yaml; a motor plan is also optimized
    // on T(t) with rounded knots; docs/results.md). 5 % of the range still catches a
    // reference for a vehicle with another thrust.
    check_thrust_input(where, dT, amplitude, std::abs(delta_bar), thrust, v.delta_max, model,
                       kTolerance + 0.05 * dT_scale);
    t.push_back(time);
    x.push_back(xs);
    u.push_back(Input(delta_bar, std::clamp(dT, dT_min, 0.0)));
  }
  return make_reference_trajectory(std::move(t), std::move(x), std::move(u), v, motor);
}

spatial::ReferenceTrajectory load_spatial_reference(const std::string& file, const Scenario& s) {
  if (!s.spatial) throw InputError(s.file + ": the scenario has no 'spatial' section");
  const CsvTable table = read_csv(file);
  std::vector<const std::vector<double>*> state;
  for (const char* name : spatial::kStateNames) state.push_back(&table.column(name));
  const char* inputs[] = {"delta_bar_1", "delta_bar_2", "dT", "A"};
  std::vector<const std::vector<double>*> input;
  for (const char* name : inputs) input.push_back(&table.column(name));
  const std::vector<double>& times = table.column("t");
  if (table.rows() < 2) throw InputError(file + ": needs at least 2 rows of samples, has " +
                                       std::to_string(table.rows()));
  const spatial::Vehicle& v = s.spatial->vehicle;
  const ThrustFactorModel model = spatial::thrust_factor_of(s.spatial->oscillation, s.controller.thrust_factor_model);
  const std::shared_ptr<const Motor> motor = planned_motor(table, s);
  auto thrust_at = [&](double time) { return motor ? motor->thrust(time) : v.thrust; };
  // As the planar slack: 5 % of dT's largest range.
  const double slack = kTolerance + 0.05 * std::abs(thrust_increment_min(
                                               motor ? peak_thrust(motor->curve()).thrust : v.thrust, v.delta_max, model));
  std::vector<double> t;
  std::vector<spatial::State> x;
  std::vector<spatial::Input> u;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::string where = file + ":" + std::to_string(table.lines[r]) + ": ";
    if (r > 0 && !(times[r] > t.back()))
      throw InputError(where + "t = " + format_number(times[r], 10) +
                     " is not after the previous row's t = " + format_number(t.back(), 10));
    spatial::State xs;
    for (int k = 0; k < spatial::kStateDim; ++k) xs[k] = (*state[k])[r];
    const double norm = xs.segment<4>(spatial::state::kQw).norm();
    if (std::abs(norm - 1.0) > kTolerance)
      throw InputError(where + "the quaternion (qw, qx, qy, qz) has norm " + format_number(norm) +
                     ", not 1 (scalar first, body to inertial)");
    const double db1 = (*input[0])[r], db2 = (*input[1])[r], dT = (*input[2])[r];
    check_thrust_input(where, dT, (*input[3])[r], std::hypot(db1, db2), thrust_at(times[r]), v.delta_max, model,
                       slack);
    t.push_back(times[r]);
    x.push_back(xs);
    u.push_back(spatial::Input(db1, db2, std::min(dT, 0.0), 0.0));
  }
  return spatial::make_reference_trajectory(std::move(t), std::move(x), std::move(u), v, motor);
}

GuessTrajectory load_guess(const std::string& path) {
  const CsvTable table = read_csv(path);
  const char* names[] = {"t", "px", "pz", "vx", "vz", "theta", "q", "delta_bar", "dT"};
  std::vector<const std::vector<double>*> col;
  for (const char* name : names) col.push_back(&table.column(name));
  if (table.rows() < 2) throw InputError(path + ": needs at least two samples");
  GuessTrajectory g;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = (*col[0])[r];
    if (r == 0 && t != 0.0) throw InputError(path + ":" + std::to_string(table.lines[r]) + ": t must start at 0");
    if (r > 0 && !(t > g.t.back()))
      throw InputError(path + ":" + std::to_string(table.lines[r]) + ": t must increase");
    State x;
    for (int k = 0; k < kStateDim; ++k) x[k] = (*col[1 + k])[r];
    g.t.push_back(t);
    g.x.push_back(x);
    g.u.push_back(Input((*col[7])[r], (*col[8])[r]));
  }
  if (table.has("tau")) g.ignition_time = -table.column("tau").front();
  return g;
}

}  // namespace unthrottled
