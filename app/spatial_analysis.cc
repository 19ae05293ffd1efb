#include "app/spatial_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <vector>

#include "app/errors.h"
#include "app/floquet_record.h"
#include "app/output.h"
#include "unthrottled/analysis/spatial_controllability.h"
#include "unthrottled/analysis/spatial_floquet.h"
#include "unthrottled/mission/spatial_analysis_json.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

void print_complex_rows(const Eigen::VectorXcd& mu, double period) {
  std::printf("%14s %14s %12s %14s %14s\n", "re(mu)", "im(mu)", "|mu|", "re [1/s]", "im [1/s]");
  const Eigen::VectorXcd exponents = floquet_exponents(mu, period);
  for (Eigen::Index i = 0; i < mu.size(); ++i)
    std::printf("%14.8f %14.8f %12.8f %14.6f %14.6f\n", mu[i].real(), mu[i].imag(), std::abs(mu[i]),
                exponents[i].real(), exponents[i].imag());
}

void print_spatial_floquet(const Scenario& s, const spatial::FloquetResult& r, int steps) {
  const SpatialSettings& sp = *s.spatial;
  std::printf("Floquet analysis of %s (spatial, %s model) at nu = %g Hz: period %.6g s, %d RK4 steps per period\n",
              s.name.c_str(), to_string(r.model), r.nu_hz, r.period, steps);
  std::printf("hover setpoint: p = (%g, %g, %g) m, upright at rest; roll %s\n", sp.setpoint_position[0],
              sp.setpoint_position[1], sp.setpoint_position[2],
              sp.vehicle.roll_actuator ? "controlled by the roll actuator" : "free");
  if (!r.orbit_exists) {
    std::printf("no periodic orbit: %s (transient search, %d periods integrated, last residual %.3g)\n",
                to_string(r.status), r.periods_integrated, r.residual);
    return;
  }
  std::printf("periodic orbit found by integrating %d periods (the paper's way): change over the last "
              "period %.2e\n\n", r.periods_integrated, r.residual);
  std::printf("%-15s %16s %16s %16s\n", "coordinate", "x_Pi(0)", "peak-to-peak", "mean");
  for (Eigen::Index i = 0; i < r.orbit_point.size(); ++i)
    std::printf("%-15s %16.8g %16.8g %16.8g\n", spatial::state_coordinate_name(i).c_str(), r.orbit_point[i],
                r.peak_to_peak[i], r.orbit_mean[i]);
  std::printf("\nhover pz offset (mean pz over the orbit - setpoint): %+.6g m\n", r.hover_pz_offset);
  std::printf("\nFloquet multipliers of the controlled coordinates (monodromy by central differences in "
              "the chart p, v, rotation vector, w%s) and exponents ln(mu)/Pi:\n",
              r.model == PlantModel::kActuator ? ", actuator" : "");
  print_complex_rows(r.multipliers, r.period);
  if (r.neutral_multipliers > 0) {
    std::printf("\nneutral (roll free: the roll angle is a symmetry, the roll rate is conserved), "
                "not counted for stability:\n");
    print_complex_rows(r.neutral, r.period);
  }
  std::printf("\nmax |mu| = %.8f: %s\n", r.max_abs_multiplier,
              r.stable ? "stable (all multipliers of the controlled coordinates inside the unit circle)"
                       : "NOT stable");
}

}  // namespace

void run_spatial_floquet(Scenario s, const SpatialFloquetRequest& o) {
  PlantModel model;
  if (!parse_plant_model(o.model, &model))
    throw CliError("--model: '" + o.model + "' is not one of full, averaged, actuator");
  spatial::FloquetOptions options;
  options.steps_per_period = std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
  if (o.nu_hz > 0.0) s.controller.nu_hz = o.nu_hz;
  if (s.motor)  // a periodic hover orbit needs a constant thrust
    throw CliError(s.file + ": motor: floquet of the spatial hover orbit needs a constant thrust, not a motor's T(t)");
  const spatial::FlightSetup setup = scenario_spatial_hover(s, model);
  if (setup.integral)
    throw CliError(s.file + ": controller.integral: floquet of the spatial law has no integral action yet");
  if (o.sweep.empty()) {
    const spatial::FloquetResult r = spatial::floquet_analysis(setup, options);
    if (o.json) std::cout << json_text(spatial_floquet_json(r));
    else print_spatial_floquet(s, r, options.steps_per_period);
    std::cout.flush();
    if (!r.orbit_exists)
      throw CliError("no periodic orbit at nu = " + number_text(r.nu_hz) + " Hz (" + to_string(r.status) + ")", 3);
    return;
  }
  const std::vector<double> nu = parse_sweep(o.sweep);
  const SweepJob job{o.scenario_file, o.sweep, o.model, "central", "transient", o.threads};
  const std::optional<std::vector<spatial::FloquetResult>> swept = run_sweep<spatial::FloquetResult>(
      job, nu, [&](double f) { return spatial_floquet_record(spatial::floquet_at_frequency(setup, f, options)); },
      spatial_floquet_from_record);
  if (!swept) return;  // rank 0 reports
  const std::vector<spatial::FloquetResult>& results = *swept;
  const std::vector<FloquetResult> planar = planar_parts(results);
  if (!o.out.empty()) write_file_atomic(o.out, sweep_csv(planar));
  if (o.json) {
    std::cout << json_text(spatial_floquet_sweep_json(s, model, options.steps_per_period, results));
    return;
  }
  print_sweep(s.name, model, MonodromyMethod::kCentral, options.steps_per_period, planar, o.out);
}

namespace {

std::string coordinate_list(const std::vector<int>& coordinates) {
  if (coordinates.empty()) return "none";
  std::string out;
  for (int i : coordinates) out += (out.empty() ? "" : ", ") + std::string(spatial::kExtendedNames[i]);
  return out;
}

void print_spatial_point(const spatial::ControllabilityPoint& p) {
  namespace ex = spatial::extended;
  std::printf("%-36s T = %7.3f N  |v| = %.2f  q_v = (%+.3f, %+.3f, %+.3f)  |w| = %.2f  delta = (%+5.1f, %+5.1f) deg"
              "   Kalman rank %d, Lie rank %d\n",
              p.label.c_str(), p.thrust, p.s.segment<3>(ex::kVx).norm(), p.s[ex::kQx], p.s[ex::kQy], p.s[ex::kQz],
              p.s.segment<3>(ex::kWx).norm(), p.s[ex::kDelta1] * kRadToDeg, p.s[ex::kDelta2] * kRadToDeg,
              p.kalman_rank, p.lie_rank);
}

}  // namespace

void run_spatial_controllability(const Scenario& s, bool json) {
  const spatial::ControllabilityReport r = spatial::controllability_report(s.spatial->vehicle);
  if (json) {
    std::cout << json_text(spatial_controllability_json(s, r));
    return;
  }
  const spatial::ControllabilityPoint& hover = r.points.front();
  std::printf("Controllability of %s (spatial): extended state s = [vx, vy, vz, qx, qy, qz, wx, wy, wz, "
              "delta_1, delta_2] (q_v the quaternion's vector part), inputs delta_1', delta_2'%s\n",
              s.name.c_str(), r.roll_actuator ? ", roll torque" : " (roll free)");
  std::printf("Kalman matrix [B, AB, ..., A^10 B] of the linearization; Lie-bracket matrix [");
  const std::vector<std::string> labels = spatial::lie_bracket_labels(r.roll_actuator);
  for (std::size_t i = 0; i < labels.size(); ++i) std::printf("%s%s", i ? ", " : "", labels[i].c_str());
  std::printf("] (full rank %d = locally accessible)\n\n", r.state_dim);
  for (const auto& p : r.points) print_spatial_point(p);
  print_spatial_point(r.zero_thrust);
  std::printf("\nat hover: Kalman rank %d, not reached by the linearization: %s\n", hover.kalman_rank,
              coordinate_list(hover.kalman_unreached).c_str());
  std::printf("at hover: Lie rank %d, not reached by any bracket: %s%s\n", hover.lie_rank,
              coordinate_list(hover.lie_unreached).c_str(),
              !r.roll_actuator && r.axisymmetric
                  ? " (Jx = Jy and no roll moment: Jz wz' = 0, the roll rate is conserved)"
                  : "");
  std::printf("at T = 0: Lie rank %d: %s\n", r.zero_thrust.lie_rank,
              r.zero_thrust.lie_rank < hover.lie_rank ? "the rank drops, as the theory says (no thrust, no authority)"
                                                      : "no drop (unexpected)");
  std::printf("T/W = %.6g\n", r.thrust_to_weight);
}

}  // namespace unthrottled
