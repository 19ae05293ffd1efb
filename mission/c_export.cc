#include "unthrottled/mission/c_export.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "unthrottled/mission/c_export_text.h"
#include "unthrottled/mission/mission.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/sim/dynamics.h"

namespace unthrottled {
namespace {

// A C literal that reads back as exactly `value` (double: 17 digits; float: the value
// rounded to float, 9 digits, suffix f).
class Literals {
 public:
  explicit Literals(CPrecision p) : single_(p == CPrecision::kFloat) {}
  std::string operator()(double value) const {
    if (!std::isfinite(value)) throw std::invalid_argument("export: a non-finite constant");
    char text[40];
    if (single_) std::snprintf(text, sizeof text, "%.9g", static_cast<double>(static_cast<float>(value)));
    else std::snprintf(text, sizeof text, "%.17g", value);
    std::string s = text;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return single_ ? s + "f" : s;
  }
  std::string scalar(const std::string& name, double value, const std::string& comment) const {
    return "static const ut_real " + name + " = " + (*this)(value) + ";  /* " + comment + " */\n";
  }
  /// `values` in row-major order as `name` with `dims`, braces nested by `inner`, the sizes
  /// of the inner dimensions (empty: one dimension).
  std::string array(const std::string& name, const std::string& dims,
                    const std::vector<double>& values, const std::string& comment,
                    const std::vector<std::size_t>& inner = {}) const {
    std::size_t row = 1;
    for (std::size_t n : inner) row *= n;
    std::string s = "/* " + comment + " */\nstatic const ut_real " + name + dims + " = {";
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::size_t block = row;  // open a brace at each inner block start
      std::string open, close;
      for (std::size_t n : inner) {
        if (i % block == 0) open += "{";
        if ((i + 1) % block == 0) close += "}";
        block /= n;
      }
      s += (i % 4 == 0 || (!inner.empty() && i % inner.back() == 0)) ? "\n    " : " ";
      s += open + (*this)(values[i]) + close;
      if (i + 1 < values.size()) s += ",";
    }
    return s + "\n};\n";
  }

 private:
  bool single_;
};

std::vector<double> flat(const std::vector<State>& rows) {
  std::vector<double> out;
  for (const State& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

std::string count(const char* name, std::size_t n) {
  return "#define " + std::string(name) + " " + std::to_string(n) + "\n";
}

// The nominal thrust T(t) and dT_min(t) (LawThrust of controller/oscillatory_law.h).
std::string thrust_part(const OscillatoryLaw& law, const Literals& lit) {
  std::string s;
  if (!law.motor) {
    s += lit.scalar("kThrust", law.vehicle.thrust, "T, N");
    s += lit.scalar("kThrustIncrementMin", law_thrust_increment_min(law), "dT_min = T (a(delta_max) - 1), N");
    return s + c_text::kConstantThrust;
  }
  const Motor& m = *law.motor;
  const CurveTable table(m.curve());
  s += count("UT_MOTOR_KNOTS", table.knot_time().size());
  s += lit.scalar("kIgnitionTime", m.ignition_time(), "flight time of ignition, s");
  s += lit.scalar("kFactorAtMax", thrust_factor(law.vehicle.delta_max, law.thrust_factor_model),
                  "a(delta_max)");
  s += lit.scalar("kBurnPerImpulse", m.curve().propellant_mass / m.total_impulse(),
                  "propellant burnt per impulse, kg/(N s)");
  s += lit.array("kKnotTime", "[UT_MOTOR_KNOTS]", table.knot_time(), "thrust-curve knots, s since ignition");
  s += lit.array("kKnotThrust", "[UT_MOTOR_KNOTS]", table.knot_thrust(), "thrust at the knots, N");
  s += lit.array("kKnotImpulse", "[UT_MOTOR_KNOTS]", table.knot_impulse(), "impulse delivered at the knots, N s");
  return s + c_text::kMotorThrust;
}

std::vector<double> gain_values(const GainMatrix& k) {
  std::vector<double> v;
  for (int r = 0; r < kInputDim; ++r)
    for (int c = 0; c < kStateDim; ++c) v.push_back(k(r, c));
  return v;
}

// What the law follows at t: a setpoint with constant gains, or the planned reference and
// its gain schedule (controller/reference_trajectory.h, controller/tvlqr.h).
std::string guidance_part(const FlightSetup& setup, const GainMatrix& regulation_gains,
                          const Literals& lit) {
  if (!setup.tracking) {
    const Reference& r = setup.reference;
    std::string s = lit.array("kSetpoint", "[UT_STATE_DIM]", {r.x.begin(), r.x.end()}, "x_ref");
    s += lit.array("kFeedForward", "[2]", {r.u.begin(), r.u.end()}, "u_ref = [delta_bar, dT]");
    s += lit.array("kGain", "[2][UT_STATE_DIM]", gain_values(regulation_gains), "K: rows delta_bar, dT", {kStateDim});
    return s + c_text::kRegulation;
  }
  const ReferenceTrajectory& ref = setup.tracking->reference;
  const GainSchedule& g = setup.tracking->gains;
  if (ref.motor && ref.motor != setup.law.motor)
    throw std::invalid_argument("export: the reference's motor is not the law's");
  std::string s = count("UT_REF_SAMPLES", ref.t.size());
  s += lit.array("kRefTime", "[UT_REF_SAMPLES]", ref.t, "reference sample times, s");
  s += lit.array("kRefX", "[UT_REF_SAMPLES][UT_STATE_DIM]", flat(ref.x), "reference states", {kStateDim});
  std::vector<double> u;
  for (const Input& ui : ref.u) u.insert(u.end(), ui.begin(), ui.end());
  s += lit.array("kRefU", "[UT_REF_SAMPLES][2]", u, "reference inputs [delta_bar, dT]", {kInputDim});
  s += lit.array("kRefXdot", "[UT_REF_SAMPLES][UT_STATE_DIM]", flat(ref.xdot),
                 "averaged dynamics at the samples (the Hermite slopes)", {kStateDim});
  s += lit.scalar("kRefMass", ref.vehicle.mass, "m of the reference's vehicle (loaded), kg");
  s += lit.scalar("kGravity", ref.vehicle.gravity, "g, m/s^2");
  if (!ref.motor) s += lit.scalar("kRefThrust", ref.vehicle.thrust, "T of the reference's vehicle, N");
  s += ref.motor ? c_text::kHoverAfterPlanMotor : c_text::kHoverAfterPlan;
  s += c_text::kTracking;
  if (g.t.size() == 1) {  // constant gains (gains_at returns K[0] at every time)
    s += lit.array("kGain", "[2][UT_STATE_DIM]", gain_values(g.K.front()), "K: rows delta_bar, dT", {kStateDim});
    return s + c_text::kConstantGains + c_text::kTrackingGuidance;
  }
  s += count("UT_GAIN_KNOTS", g.t.size());
  s += lit.array("kGainTime", "[UT_GAIN_KNOTS]", g.t, "gain-schedule knots, s");
  std::vector<double> k;
  for (const GainMatrix& m : g.K) {
    const auto v = gain_values(m);
    k.insert(k.end(), v.begin(), v.end());
  }
  s += lit.array("kGainK", "[UT_GAIN_KNOTS][2][UT_STATE_DIM]", k, "gains at the knots", {kInputDim, kStateDim});
  return s + c_text::kGainSchedule + c_text::kTrackingGuidance;
}

std::string source_text(const FlightSetup& setup, double rate_hz, const std::string& name,
                        const Literals& lit, bool single, bool integral) {
  const OscillatoryLaw& law = setup.law;
  std::string s = "/* unthrottled_law.c: the oscillatory-TVC law of scenario " + name +
                  ", generated by `unthrottled export`. */\n";
  s += single ? c_text::kFloatMath : c_text::kDoubleMath;
  s += lit.scalar("kDeltaMax", law.vehicle.delta_max, "gimbal limit, rad");
  s += lit.scalar("kCyclesPerSecond", law.omega / (2.0 * std::numbers::pi), "nu = w / (2 pi), Hz");
  s += lit.scalar("kTwoPi", 2.0 * std::numbers::pi, "2 pi");
  s += lit.scalar("kAmplitudeGain", law.thrust_factor_model.amplitude_gain,
                  "g: a(A) = (1 + cos(g A)) / 2");
  s += c_text::kHelpers;
  s += thrust_part(law, lit);
  const GainMatrix gains = integral ? setup.integral->state_gains : law.gains;
  s += guidance_part(setup, gains, lit);
  s += c_text::kCommand;
  if (integral) {
    const IntegralGainMatrix& ki = setup.integral->integral_gains;
    s += lit.array("kIntegralGain", "[2][2]", {ki(0, 0), ki(0, 1), ki(1, 0), ki(1, 1)},
                   "K_xi: rows delta_bar, dT; columns xi_px, xi_pz", {kIntegralDim});
    s += lit.scalar("kControlPeriod", 1.0 / rate_hz, "forward-Euler step of the integrators, s");
    s += c_text::kIntegralStep;
  } else {
    s += c_text::kPlainStep;
  }
  return s;
}

}  // namespace

CExport export_c_law(const FlightSetup& setup, double rate_hz, const std::string& name,
                     CPrecision precision) {
  if (setup.law.thrust_factor_model.shape != ThrustFactorShape::kPaper)
    throw std::invalid_argument("export: controller.thrust_factor bessel is not exportable "
                                "(the C holds the paper factor (1 + cos A)/2 only)");
  if (!setup.law.thrust_modulation)
    throw std::invalid_argument("export: a law without thrust modulation is not exportable");
  if (!(rate_hz > 0.0)) throw std::invalid_argument("export: the control rate must be > 0 Hz");
  const bool single = precision == CPrecision::kFloat;
  const bool integral = setup.integral && !setup.tracking && !setup.law.motor;
  const Literals lit(precision);
  CExport out;
  out.header = c_text::header(name, lit(rate_hz), single, integral);
  out.source = source_text(setup, rate_hz, name, lit, single, integral);
  std::vector<std::string> x0;
  for (double v : setup.initial_state) x0.push_back(lit(v));
  out.example = c_text::example(name, x0);
  out.readme = c_text::readme(name, rate_hz, single, integral, setup.tracking != nullptr,
                              setup.law.motor != nullptr);
  return out;
}

double export_rate_hz(const Scenario& s) {
  return s.controller.sampling.discrete() ? s.controller.sampling.rate_hz : 1.0 / s.step;
}

FlightSetup export_flight_setup(const Scenario& s, std::optional<ReferenceTrajectory> reference) {
  FlightSetup setup =
      reference ? tracking_setups(s, std::move(*reference), {PlantModel::kFull}).front()
                : scenario_flight(s, PlantModel::kFull, scenario_law(s, gain_matrix(scenario_lqr(s))));
  setup.sampling.rate_hz = export_rate_hz(s);
  return setup;
}

}  // namespace unthrottled
