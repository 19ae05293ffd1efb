#include "unthrottled/scenario/scenario_planner.h"

#include <cmath>
#include <limits>
#include <optional>
#include <numbers>
#include <stdexcept>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/sim/units.h"

namespace unthrottled {
namespace {


// An input-rate bound: a positive number (times `unit`), `none` for no bound (infinity,
// the transcription then has no rate rows for this input), or absent (the default).
std::optional<double> read_rate_limit(YamlReader& reader, const std::string& key, double unit) {
  if (!reader.has(key)) return std::nullopt;
  if (reader.is_none(key)) return std::numeric_limits<double>::infinity();
  return reader.number(key) * unit;
}

void read_objective(YamlReader& reader, const Scenario& s, PlannerSettings* p) {
  const std::string transcription = reader.text("transcription");
  p->transcription = transcription == "trapezoidal" ? TranscriptionMethod::kTrapezoidal
                                                    : TranscriptionMethod::kHermiteSimpson;
  if (transcription == "hermite_simpson_separated") {
    p->hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  } else if (transcription == "hermite_simpson_compressed") {
    if (s.motor)
      reader.fail("transcription", "the compressed form has no motor phase: use hermite_simpson "
                                   "or hermite_simpson_separated with a motor: section");
    p->hermite_simpson_form = HermiteSimpsonForm::kCompressed;
  } else if (transcription != "hermite_simpson" && transcription != "trapezoidal") {
    throw std::logic_error("planner.transcription: unhandled word " + transcription);
  }
  p->segments = reader.integer("segments");

  const std::string objective = reader.text("objective");
  if (objective == "min_time") p->objective = PlanObjective::kMinTime;
  else if (objective == "min_effort") p->objective = PlanObjective::kMinEffort;
  else if (objective == "weighted_sum") p->objective = PlanObjective::kWeightedSum;
  else if (objective == "centered") p->objective = PlanObjective::kCentered;
  else throw std::logic_error("planner.objective: unhandled word " + objective);
  for (const char* key : {"time_weight", "effort_weight"})
    if (reader.has(key) && p->objective != PlanObjective::kWeightedSum)
      reader.fail(key, "is only used with objective: weighted_sum");
  if (reader.has("regularization") && p->objective != PlanObjective::kMinTime)
    reader.fail("regularization", "is only used with objective: min_time");
  if (reader.has("centering_weight") && p->objective != PlanObjective::kCentered)
    reader.fail("centering_weight", "is only used with objective: centered");
  p->time_weight = reader.number("time_weight");
  p->effort_weight = reader.number("effort_weight");
  if (p->objective == PlanObjective::kWeightedSum && p->time_weight == 0.0 && p->effort_weight == 0.0)
    reader.fail("time_weight", "time_weight and effort_weight cannot both be 0");
  p->regularization = reader.number("regularization");
  p->centering_weight = reader.number("centering_weight");
  const auto w = reader.numbers("effort_weights");
  if (!(w[0] + w[1] > 0.0)) reader.fail("effort_weights", "weights must be >= 0 and not both 0");
  p->effort_weights = Input(w[0], w[1]);
  p->attitude_weight = reader.number("attitude_weight");
}

void read_times(YamlReader& reader, const Scenario& s, PlannerSettings* p) {
  if (reader.has("final_time_s") && (reader.has("tf_min_s") || reader.has("tf_max_s")))
    reader.fail("final_time_s", "give either final_time_s (fixed) or tf_min_s/tf_max_s (free)");
  if (reader.has("final_time_s")) {
    p->tf_min = p->tf_max = reader.number("final_time_s");
  } else {
    p->tf_min = reader.number("tf_min_s");
    p->tf_max = reader.number("tf_max_s");
    if (!(p->tf_min <= p->tf_max))
      reader.fail(reader.has("tf_max_s") ? "tf_max_s" : "tf_min_s",
                  "tf_min_s = " + format_number(p->tf_min) + " exceeds tf_max_s = " +
                      format_number(p->tf_max));
  }
  for (const char* key :
       {"ignition_time_min_s", "ignition_time_max_s", "burnout_margin_s", "thrust_smoothing_s"})
    if (reader.has(key) && !s.motor) reader.fail(key, "is only used with a motor: section");
  if (s.motor) {
    const double burn = s.motor->burn_time();
    p->ignition_time_min = reader.number("ignition_time_min_s");
    if (reader.has("ignition_time_max_s")) {
      p->ignition_time_max = reader.number("ignition_time_max_s");
      if (!(p->ignition_time_max >= p->ignition_time_min))
        reader.fail("ignition_time_max_s", "= " + format_number(p->ignition_time_max) +
                                               " is below ignition_time_min_s = " +
                                               format_number(p->ignition_time_min));
    }
    p->burnout_margin = reader.number("burnout_margin_s");
    if (!(p->tf_min <= burn - p->burnout_margin))
      reader.fail(reader.has("burnout_margin_s") ? "burnout_margin_s" : "tf_min_s",
                  "the motor burns " + format_number(burn) + " s: a powered phase of at least " +
                      format_number(p->tf_min) + " s cannot end burnout_margin_s = " +
                      format_number(p->burnout_margin) + " s before burnout");
    p->thrust_smoothing = reader.number("thrust_smoothing_s");
  }
  p->tf_guess = reader.number("tf_guess_s");
}

void read_touchdown_and_path(YamlReader& reader, const Scenario& s, PlannerSettings* p) {
  p->target_px = reader.number("target_px_m");
  const auto vz = reader.numbers("touchdown_vz_m_s");
  if (!(vz[0] <= vz[1] && vz[1] <= 0.0))
    reader.fail("touchdown_vz_m_s", "needs [min, max] with min <= max <= 0 (descending), got [" +
                                        format_number(vz[0]) + ", " + format_number(vz[1]) + "]");
  p->touchdown_vz_min = vz[0];
  p->touchdown_vz_max = vz[1];
  p->px_tolerance = reader.number("px_tolerance_m");
  p->vx_tolerance = reader.number("vx_tolerance_m_s");
  p->theta_tolerance = reader.number("theta_tolerance_deg") * kDeg;
  p->q_tolerance = reader.number("q_tolerance_deg_s") * kDeg;
  p->theta_max = reader.number("theta_max_deg") * kDeg;
  if (std::abs(s.initial_state[state::kTheta]) > p->theta_max)
    reader.fail("theta_max_deg", "the initial pitch " +
                                     format_number(s.initial_state[state::kTheta] / kDeg) +
                                     " deg is outside +/- theta_max_deg");
  if (reader.has("glide_slope_deg")) {
    p->glide_slope = reader.number("glide_slope_deg") * kDeg;
    const double need = std::tan(*p->glide_slope) *
                        std::abs(s.initial_state[state::kPx] - p->target_px);
    if (s.initial_state[state::kPz] < need)
      reader.fail("glide_slope_deg", "the initial state lies outside the cone (pz = " +
                                         format_number(s.initial_state[state::kPz]) + " m < " +
                                         format_number(need) + " m)");
  }
  p->delta_bar_rate_max = read_rate_limit(reader, "delta_bar_rate_max_deg_s", kDeg);
  p->thrust_increment_rate_max = read_rate_limit(reader, "thrust_increment_rate_max_n_s", 1.0);
}

void read_solver(YamlReader& reader, PlannerSettings* p) {
  const std::string guess = reader.text("initial_guess");
  if (guess == "lqr") p->initial_guess = InitialGuessKind::kLqrFlight;
  else if (guess == "straight_line") p->initial_guess = InitialGuessKind::kStraightLine;
  else if (guess == "file") p->initial_guess = InitialGuessKind::kFile;
  else throw std::logic_error("planner.initial_guess: unhandled word " + guess);
  p->initial_guess_file = reader.text("initial_guess_file");
  if (p->initial_guess == InitialGuessKind::kFile && p->initial_guess_file.empty())
    reader.fail("initial_guess", "'file' needs initial_guess_file (a reference.csv of a plan)");
  if (p->initial_guess != InitialGuessKind::kFile && !p->initial_guess_file.empty())
    reader.fail("initial_guess_file", "is only used with initial_guess: file");
  p->max_iterations = reader.integer("max_iterations");
  p->tolerance = reader.number("tolerance");
  const std::string hessian = reader.text("hessian");
  if (hessian == "exact") p->limited_memory_hessian = false;
  else if (hessian == "limited_memory") p->limited_memory_hessian = true;
  else throw std::logic_error("planner.hessian: unhandled word " + hessian);
  p->samples_per_segment = reader.integer("samples_per_segment");
  // The key table's choices (scenario_key_rows_planner.cc) refused any other word.
  const std::string linear_solver = reader.text("linear_solver");
  const std::string nlp_solver = reader.text("nlp_solver");
  const auto linear = linear_solver_named(linear_solver);
  const auto nlp = nlp_solver_named(nlp_solver);
  if (!linear) throw std::logic_error("planner.linear_solver: unhandled word " + linear_solver);
  if (!nlp) throw std::logic_error("planner.nlp_solver: unhandled word " + nlp_solver);
  p->linear_solver = *linear;
  p->nlp_solver = *nlp;
}

}  // namespace

PlannerSettings read_planner_settings(YamlReader reader, const Scenario& s) {
  PlannerSettings p;
  read_objective(reader, s, &p);
  read_times(reader, s, &p);
  read_touchdown_and_path(reader, s, &p);
  read_solver(reader, &p);
  reader.finish();
  return p;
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
