#include "unthrottled/scenario/scenario_planner.h"

#include <cmath>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {

void check_objective(YamlReader& reader, const Scenario& s, const PlannerSettings& p) {
  if (s.motor && p.hermite_simpson_form == HermiteSimpsonForm::kCompressed &&
      p.transcription == TranscriptionMethod::kHermiteSimpson)
    reader.fail("transcription", "the compressed form has no motor phase: use hermite_simpson "
                                 "or hermite_simpson_separated with a motor: section");
  for (const char* key : {"time_weight", "effort_weight"})
    if (reader.has(key) && p.objective != PlanObjective::kWeightedSum)
      reader.fail(key, "is only used with objective: weighted_sum");
  if (reader.has("regularization") && p.objective != PlanObjective::kMinTime)
    reader.fail("regularization", "is only used with objective: min_time");
  if (reader.has("centering_weight") && p.objective != PlanObjective::kCentered)
    reader.fail("centering_weight", "is only used with objective: centered");
  if (p.objective == PlanObjective::kWeightedSum && p.time_weight == 0.0 && p.effort_weight == 0.0)
    reader.fail("time_weight", "time_weight and effort_weight cannot both be 0");
  if (!(p.effort_weights[0] + p.effort_weights[1] > 0.0))
    reader.fail("effort_weights", "weights must be >= 0 and not both 0");
}

// final_time_s fixes tf_min = tf_max; the motor keys bound the ignition and the burnout.
void read_times(YamlReader& reader, const Scenario& s, PlannerSettings* p) {
  if (reader.has("final_time_s") && (reader.has("tf_min_s") || reader.has("tf_max_s")))
    reader.fail("final_time_s", "give either final_time_s (fixed) or tf_min_s/tf_max_s (free)");
  if (reader.has("final_time_s")) {
    p->tf_min = p->tf_max = reader.number("final_time_s");
  } else if (!(p->tf_min <= p->tf_max)) {
    reader.fail(reader.has("tf_max_s") ? "tf_max_s" : "tf_min_s",
                "tf_min_s = " + format_number(p->tf_min) + " exceeds tf_max_s = " + format_number(p->tf_max));
  }
  for (const char* key :
       {"ignition_time_min_s", "ignition_time_max_s", "burnout_margin_s", "thrust_smoothing_s"})
    if (reader.has(key) && !s.motor) reader.fail(key, "is only used with a motor: section");
  if (!s.motor) return;
  if (reader.has("ignition_time_max_s") && !(p->ignition_time_max >= p->ignition_time_min))
    reader.fail("ignition_time_max_s", "= " + format_number(p->ignition_time_max) +
                                           " is below ignition_time_min_s = " +
                                           format_number(p->ignition_time_min));
  const double burn = s.motor->burn_time();
  if (!(p->tf_min <= burn - p->burnout_margin))
    reader.fail(reader.has("burnout_margin_s") ? "burnout_margin_s" : "tf_min_s",
                "the motor burns " + format_number(burn) + " s: a powered phase of at least " +
                    format_number(p->tf_min) + " s cannot end burnout_margin_s = " +
                    format_number(p->burnout_margin) + " s before burnout");
}

// The touchdown window and the path bounds against the scenario's initial state.
void check_touchdown_and_path(YamlReader& reader, const Scenario& s, const PlannerSettings& p) {
  if (!(p.touchdown_vz_min <= p.touchdown_vz_max && p.touchdown_vz_max <= 0.0))
    reader.fail("touchdown_vz_m_s", "needs [min, max] with min <= max <= 0 (descending), got [" +
                                        format_number(p.touchdown_vz_min) + ", " +
                                        format_number(p.touchdown_vz_max) + "]");
  if (std::abs(s.initial_state[state::kTheta]) > p.theta_max)
    reader.fail("theta_max_deg", "the initial pitch " +
                                     format_number(s.initial_state[state::kTheta] / kDeg) +
                                     " deg is outside +/- theta_max_deg");
  if (p.glide_slope) {
    const double need = std::tan(*p.glide_slope) * std::abs(s.initial_state[state::kPx] - p.target_px);
    if (s.initial_state[state::kPz] < need)
      reader.fail("glide_slope_deg", "the initial state lies outside the cone (pz = " +
                                         format_number(s.initial_state[state::kPz]) + " m < " +
                                         format_number(need) + " m)");
  }
  if (p.initial_guess == InitialGuessKind::kFile && p.initial_guess_file.empty())
    reader.fail("initial_guess", "'file' needs initial_guess_file (a reference.csv of a plan)");
  if (p.initial_guess != InitialGuessKind::kFile && !p.initial_guess_file.empty())
    reader.fail("initial_guess_file", "is only used with initial_guess: file");
}

// What the spatial planner has and has not (planner/spatial_transcription.h).
void check_spatial(YamlReader& reader, const Scenario& s, const PlannerSettings& p) {
  if (!s.spatial) {
    if (reader.has("target_py_m")) reader.fail("target_py_m", "is only used with a spatial section");
    return;
  }
  if (p.glide_slope) reader.fail("glide_slope_deg", "the spatial planner has no glide slope");
  if (p.initial_guess == InitialGuessKind::kFile)
    reader.fail("initial_guess", "file: a spatial plan starts from lqr or straight_line");
  const double tilt = spatial::tilt_angle(s.spatial->initial_state);
  if (tilt > p.theta_max)
    reader.fail("theta_max_deg", "the initial tilt " + format_number(tilt / kDeg) + " deg exceeds theta_max_deg");
}

}  // namespace

void check_planner_settings(YamlReader& reader, const Scenario& s, PlannerSettings* p) {
  check_objective(reader, s, *p);
  read_times(reader, s, p);
  check_touchdown_and_path(reader, s, *p);
  check_spatial(reader, s, *p);
}

spatial::PlanProblem scenario_spatial_plan_problem(const Scenario& s) {
  if (!s.planner) throw InputError(s.file + ": the scenario has no 'planner' section");
  if (!s.spatial) throw InputError(s.file + ": the scenario has no 'spatial' section");
  spatial::PlanProblem p;
  p.vehicle = s.spatial->vehicle;
  p.motor = s.motor;
  p.thrust_factor_model = s.controller.thrust_factor_model;
  p.oscillation = s.spatial->oscillation;
  p.nu_hz = s.controller.nu_hz;
  p.initial_state = s.spatial->initial_state;
  p.settings = *s.planner;
  return p;
}

spatial::GuessTrajectory scenario_spatial_lqr_guess(const Scenario& s) {
  const spatial::FlightRecord flight = spatial::fly(scenario_spatial_flight(s, PlantModel::kAveraged));
  spatial::GuessTrajectory g;
  for (std::size_t i = 0; i < flight.t.size(); ++i) {
    if (!g.t.empty() && !(flight.t[i] - flight.t.front() > g.t.back())) continue;
    g.t.push_back(flight.t[i] - flight.t.front());
    g.x.push_back(flight.x[i]);
    const spatial::ControlSample& c = flight.control[i];
    g.u.push_back(spatial::Input(c.delta_bar[0], c.delta_bar[1], c.thrust_increment, c.roll_torque));
  }
  return g;
}

PlanProblem scenario_plan_problem(const Scenario& s) {
  if (!s.planner) throw InputError(s.file + ": the scenario has no 'planner' section");
  PlanProblem p;
  p.vehicle = s.vehicle;
  p.motor = s.motor;
  p.thrust_factor_model = s.controller.thrust_factor_model;
  p.nu_hz = s.controller.nu_hz;
  p.initial_state = s.initial_state;
  p.settings = *s.planner;
  return p;
}

GuessTrajectory scenario_lqr_guess(const Scenario& s) {
  const OscillatoryLaw law = scenario_law(s, gain_matrix(scenario_lqr(s)));
  const FlightRecord flight = fly(scenario_flight(s, PlantModel::kAveraged, law));
  GuessTrajectory g;
  for (std::size_t i = 0; i < flight.t.size(); ++i) {
    if (!g.t.empty() && !(flight.t[i] - flight.t.front() > g.t.back())) continue;
    g.t.push_back(flight.t[i] - flight.t.front());
    g.x.push_back(flight.x[i]);
    g.u.push_back(Input(flight.control[i].delta_bar, flight.control[i].thrust_increment));
  }
  return g;
}

}  // namespace unthrottled
