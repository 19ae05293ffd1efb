// `thrust-factor`: the mean-thrust factor of the gimbal oscillation as tables (paper
// Sec. 2.3.1, eqs. 22-27; the numbers of Fig. 2-4).
//   amplitude table (default): for A = 0 .. A_max, the period mean of cos(A sin wt) by the
//     rectangle rule over `samples` points (the "full integral" of eq. 22), the library's
//     exact factor J0(A) and the paper's approximation (1 + cos A)/2 (eq. 25), the relative
//     error of the approximation (Fig. 4) and the mean thrust T a(A) with the scenario's T
//     (Fig. 3).
//   --waveform: over one period tau = w t in [-pi, pi], cos(A sin tau) against
//     a + b cos 2 tau (eq. 23) and sin(A sin tau) against c sin tau (eq. 24) at one A
//     (Fig. 2; default A = delta_max).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/thrust_factor.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

struct ThrustFactorOptions {
  std::string scenario;
  double max_deg = 0.0;  // 0: the scenario's delta_max
  double step_deg = 0.25;
  int samples = 64;
  bool waveform = false;
  double amplitude_deg = 0.0;  // 0: the scenario's delta_max
  int points = 361;
  std::string out;
};

/// (1/N) sum_k cos(A sin(2 pi k / N)): the rectangle rule for the period mean of eq. (22).
/// For a periodic integrand it equals J0(A) + 2 sum_{m >= 1, N | 2m} J_2m(A) exactly, so
/// it reaches J0(A) to rounding once J_N(A) is negligible (N >= 16 for A <= 90 deg).
double period_mean_of_cos(double amplitude, int samples) {
  double sum = 0.0;
  for (int k = 0; k < samples; ++k)
    sum += std::cos(amplitude * std::sin(2.0 * std::numbers::pi * k / samples));
  return sum / samples;
}

struct AmplitudeRow {
  double amplitude_deg;
  double integral;  ///< the rectangle-rule mean of eq. (22)
  double bessel;    ///< J0(A), the library's exact factor
  double paper;     ///< (1 + cos A) / 2, eq. (25)

  /// Relative error of the approximation against the full integral (Fig. 4).
  double relative_error() const { return (paper - integral) / integral; }
};

// Amplitudes 0, step, 2 step, ... and A_max itself as the last one.
std::vector<double> amplitudes_deg(double max_deg, double step_deg) {
  std::vector<double> deg;
  const long count = static_cast<long>(std::floor(max_deg / step_deg + 1e-9));
  for (long k = 0; k <= count; ++k) deg.push_back(k * step_deg);
  if (deg.back() < max_deg * (1.0 - 1e-12)) deg.push_back(max_deg);
  else deg.back() = max_deg;
  return deg;
}

std::string amplitude_csv(const ThrustFactorOptions& o, double thrust, double max_deg,
                          std::vector<AmplitudeRow>* rows) {
  std::string csv =
      "A_deg,A_rad,a_integral,a_bessel,a_paper,relative_error,thrust_mean_integral_n,"
      "thrust_mean_paper_n,dT_paper_n\n";
  for (double deg : amplitudes_deg(max_deg, o.step_deg)) {
    const double a = deg * kDeg;
    const AmplitudeRow r{deg, period_mean_of_cos(a, o.samples),
                         thrust_factor(a, ThrustFactorModel::kBessel),
                         thrust_factor(a, ThrustFactorModel::kPaper)};
    rows->push_back(r);
    csv += number_text(deg) + "," + number_text(a) + "," + number_text(r.integral) + "," +
           number_text(r.bessel) + "," + number_text(r.paper) + "," +
           number_text(r.relative_error()) + "," + number_text(thrust * r.integral) + "," +
           number_text(thrust * r.paper) + "," + number_text(thrust * (r.paper - 1.0)) + "\n";
  }
  return csv;
}

std::string waveform_csv(double amplitude, int points) {
  const double a = thrust_factor(amplitude, ThrustFactorModel::kPaper);  // (1 + cos A)/2
  const double b = 1.0 - a;                                              // (1 - cos A)/2
  const double c = std::sin(amplitude);
  std::string csv = "tau,cos_exact,cos_approx,sin_exact,sin_approx\n";
  for (int k = 0; k < points; ++k) {
    const double tau = -std::numbers::pi + 2.0 * std::numbers::pi * k / (points - 1);
    csv += number_text(tau) + "," + number_text(std::cos(amplitude * std::sin(tau))) + "," +
           number_text(a + b * std::cos(2.0 * tau)) + "," +
           number_text(std::sin(amplitude * std::sin(tau))) + "," +
           number_text(c * std::sin(tau)) + "\n";
  }
  return csv;
}

void emit(const ThrustFactorOptions& o, const std::string& csv) {
  if (o.out.empty()) {
    std::cout << csv;
    return;
  }
  write_file_atomic(o.out, csv);
}

void run_thrust_factor(const ThrustFactorOptions& o) {
  const Scenario s = load_planar_scenario(o.scenario, "thrust-factor");
  // delta_max in degrees as the file gives it (30, not 29.999999999999996).
  const double delta_max_deg = std::round(s.vehicle.delta_max / kDeg * 1e9) / 1e9;
  if (o.waveform) {
    const double amplitude_deg = o.amplitude_deg > 0.0 ? o.amplitude_deg : delta_max_deg;
    if (!(amplitude_deg > 0.0 && amplitude_deg <= 90.0))
      throw CliError("--amplitude-deg: = " + number_text(amplitude_deg) + " is outside (0, 90]");
    if (!(o.points >= 3 && o.points <= 100000))
      throw CliError("--points: = " + std::to_string(o.points) + " must be in [3, 100000]");
    emit(o, waveform_csv(amplitude_deg * kDeg, o.points));
    if (!o.out.empty())
      std::printf("cos(A sin tau) and sin(A sin tau) against eqs. (23), (24) at A = %g deg, %d points -> %s\n",
                  amplitude_deg, o.points, o.out.c_str());
    return;
  }
  const double max_deg = o.max_deg > 0.0 ? o.max_deg : delta_max_deg;
  if (!(max_deg > 0.0 && max_deg <= 90.0))
    throw CliError("--max-deg: = " + number_text(max_deg) + " is outside (0, 90]");
  if (!(o.step_deg > 0.0 && o.step_deg <= max_deg))
    throw CliError("--step-deg: = " + number_text(o.step_deg) + " is outside (0, --max-deg]");
  if (!(o.samples >= 2 && o.samples <= 1000000))
    throw CliError("--samples: = " + std::to_string(o.samples) + " must be in [2, 1000000]");
  std::vector<AmplitudeRow> rows;
  const std::string csv = amplitude_csv(o, s.vehicle.thrust, max_deg, &rows);
  emit(o, csv);
  if (o.out.empty()) return;
  const AmplitudeRow* worst = &rows.front();
  for (const AmplitudeRow& r : rows)
    if (std::abs(r.relative_error()) > std::abs(worst->relative_error())) worst = &r;
  const AmplitudeRow& last = rows.back();
  std::printf("thrust factor of %s over A = 0..%g deg (%zu amplitudes, mean of eq. 22 over %d samples) -> %s\n",
              s.name.c_str(), max_deg, rows.size(), o.samples, o.out.c_str());
  std::printf("largest relative error of (1 + cos A)/2: %.3e at A = %g deg\n",
              std::abs(worst->relative_error()), worst->amplitude_deg);
  std::printf("at A = %g deg: integral %.9f, J0 %.9f, (1 + cos A)/2 %.9f; T = %.6g N, least mean thrust "
              "T a = %.6g N (dT_min = %.6g N, eq. 27)\n",
              last.amplitude_deg, last.integral, last.bessel, last.paper, s.vehicle.thrust,
              s.vehicle.thrust * last.paper, s.vehicle.thrust * (last.paper - 1.0));
}

const CommandRegistration kThrustFactor(45, [](CLI::App& app) {
  auto o = std::make_shared<ThrustFactorOptions>();
  CLI::App* cmd = app.add_subcommand(
      "thrust-factor",
      "Mean-thrust factor of the oscillation against amplitude, or one period's waveforms (CSV)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file (its thrust and delta_max)")->required();
  cmd->add_option("--max-deg", o->max_deg, "Largest amplitude A, deg (default: delta_max)");
  cmd->add_option("--step-deg", o->step_deg, "Amplitude step, deg (default 0.25)");
  cmd->add_option("--samples", o->samples,
                  "Samples per period of the rectangle-rule mean of cos(A sin wt) (default 64)");
  cmd->add_flag("--waveform", o->waveform,
                "One period of cos(A sin tau), sin(A sin tau) and their approximations (eqs. 23, 24)");
  cmd->add_option("--amplitude-deg", o->amplitude_deg, "With --waveform: A, deg (default: delta_max)");
  cmd->add_option("--points", o->points, "With --waveform: samples of tau in [-pi, pi] (default 361)");
  cmd->add_option("--out", o->out, "Write the CSV to FILE and print a summary (default: CSV on stdout)");
  cmd->callback([o] { run_thrust_factor(*o); });
});

}  // namespace
}  // namespace unthrottled
