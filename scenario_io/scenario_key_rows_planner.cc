#include "unthrottled/scenario/scenario_key_rows_detail.h"

#include "unthrottled/planner/plan_problem.h"
#include "unthrottled/scenario/scenario.h"

// Each row names only the fields it sets (designated initializers); the others keep the
// defaults of ScenarioKey, which is what -Wmissing-field-initializers would flag.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace unthrottled::key_rows {
namespace {

using K = KeyType;
using P = PlannerSettings;

// The transcription word sets the method and, for Hermite-Simpson, the form of its midpoints.
using Transcription = std::pair<TranscriptionMethod, HermiteSimpsonForm>;
void set_transcription(P& p, const Transcription& t) {
  p.transcription = t.first;
  p.hermite_simpson_form = t.second;
}
WordMap<Transcription> transcriptions(const P& defaults) {
  const HermiteSimpsonForm form = defaults.hermite_simpson_form;  // of the plain words
  return {{"hermite_simpson", {TranscriptionMethod::kHermiteSimpson, form}},
          {"hermite_simpson_separated", {TranscriptionMethod::kHermiteSimpson, HermiteSimpsonForm::kSeparated}},
          {"hermite_simpson_compressed", {TranscriptionMethod::kHermiteSimpson, HermiteSimpsonForm::kCompressed}},
          {"trapezoidal", {TranscriptionMethod::kTrapezoidal, form}}};
}
const WordMap<PlanObjective> kObjectives = {{"min_time", PlanObjective::kMinTime},
                                            {"min_effort", PlanObjective::kMinEffort},
                                            {"weighted_sum", PlanObjective::kWeightedSum},
                                            {"centered", PlanObjective::kCentered}};
const WordMap<InitialGuessKind> kGuesses = {{"lqr", InitialGuessKind::kLqrFlight},
                                            {"straight_line", InitialGuessKind::kStraightLine},
                                            {"file", InitialGuessKind::kFile}};
const WordMap<bool> kHessians = {{"exact", false}, {"limited_memory", true}};
const WordMap<LinearSolver> kLinearSolvers = {{"ldl", LinearSolver::kLdl}, {"mumps", LinearSolver::kMumps}};
const WordMap<NlpSolver> kNlpSolvers = {{"interior_point", NlpSolver::kInteriorPoint}, {"ipopt", NlpSolver::kIpopt}};

void add_planner_objective(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.name = "planner", .type = K::kSection,
               .meaning = "the landing plan: direct collocation on the averaged dynamics (eq. 35), Ipopt",
               .field = section(&Scenario::planner)});
  t.push_back({.section = s, .name = "transcription", .type = K::kWord,
               .value = std::string(to_string(p.transcription)),
               .constraint = "hermite_simpson_compressed: not with a motor: section",
               .meaning = "the collocation scheme; Hermite-Simpson's midpoint states are variables "
                          "(separated) or eliminated (compressed: the same problem, fewer "
                          "variables); hermite_simpson: the separated form",
               .field = choice(&set_transcription, transcriptions(p))});
  t.push_back({.section = s, .name = "segments", .type = K::kInteger,
               .value = static_cast<double>(p.segments), .bound = closed(2, 2000),
               .meaning = "N, collocation segments",
               .field = field(&P::segments)});
  t.push_back({.section = s, .name = "objective", .type = K::kWord,
               .value = std::string(to_string(p.objective)),
               .meaning = "what the plan minimizes (planner/plan_problem.h)",
               .field = choice(&P::objective, kObjectives)});
  t.push_back({.section = s, .name = "time_weight", .type = K::kNumber, .unit = "1/s",
               .value = p.time_weight, .bound = at_least(0.0),
               .constraint = "objective weighted_sum only; not 0 together with effort_weight",
               .meaning = "weight of tf",
               .field = field(&P::time_weight)});
  t.push_back({.section = s, .name = "effort_weight", .type = K::kNumber, .value = p.effort_weight,
               .bound = at_least(0.0), .constraint = "objective weighted_sum only",
               .meaning = "weight of the effort integral",
               .field = field(&P::effort_weight)});
  t.push_back({.section = s, .name = "regularization", .type = K::kNumber,
               .value = p.regularization, .bound = at_least(0.0),
               .constraint = "objective min_time only", .meaning = "effort weight added to min_time",
               .field = field(&P::regularization)});
  t.push_back({.section = s, .name = "centering_weight", .type = K::kNumber,
               .value = p.centering_weight, .bound = above(0.0),
               .constraint = "objective centered only",
               .meaning = "weight of dT's distance from mid-range, in half-ranges",
               .field = field(&P::centering_weight)});
  t.push_back({.section = s, .name = "effort_weights", .type = K::kNumbers, .unit = "1/rad^2, 1/N^2",
               .value = std::vector<double>{p.effort_weights[0], p.effort_weights[1]},
               .bound = at_least(0.0), .count = kInputDim, .constraint = "not both 0",
               .meaning = "effort weights on delta_bar^2 and on (dT - (m g - T))^2",
               .field = field(&P::effort_weights)});
  t.push_back({.section = s, .name = "attitude_weight", .type = K::kNumber, .unit = "1/rad^2",
               .value = p.attitude_weight, .bound = at_least(0.0),
               .meaning = "effort weight on theta^2",
               .field = field(&P::attitude_weight)});
}

void add_planner_times_and_touchdown(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  // No field: it fixes tf_min = tf_max (read_times, scenario_planner.cc).
  t.push_back({.section = s, .name = "final_time_s", .type = K::kNumber, .unit = "s",
               .default_note = "free in [tf_min_s, tf_max_s]", .bound = open(0.0, 1e4),
               .constraint = "not with tf_min_s, tf_max_s", .meaning = "fixes the final time"});
  t.push_back({.section = s, .name = "tf_min_s", .type = K::kNumber, .unit = "s", .value = p.tf_min,
               .bound = open(0.0, 1e4), .constraint = "<= tf_max_s",
               .meaning = "least final time (with a motor: of the powered phase)",
               .field = field(&P::tf_min)});
  t.push_back({.section = s, .name = "tf_max_s", .type = K::kNumber, .unit = "s", .value = p.tf_max,
               .bound = open(0.0, 1e4), .meaning = "largest final time (with a motor: of the powered phase)",
               .field = field(&P::tf_max)});
  t.push_back({.section = s, .name = "ignition_time_min_s", .type = K::kNumber, .unit = "s",
               .value = p.ignition_time_min, .bound = at_least(0.0), .constraint = "motor only",
               .meaning = "earliest ignition (flight time)",
               .field = field(&P::ignition_time_min)});
  t.push_back({.section = s, .name = "ignition_time_max_s", .type = K::kNumber, .unit = "s",
               .default_note = "the coast's ground contact",
               .constraint = "motor only; >= ignition_time_min_s", .meaning = "latest ignition",
               .field = field(&P::ignition_time_max)});
  t.push_back({.section = s, .name = "burnout_margin_s", .type = K::kNumber, .unit = "s",
               .value = p.burnout_margin, .bound = at_least(0.0),
               .constraint = "motor only; tf_min_s must fit before burnout minus the margin",
               .meaning = "touch down at least this long before burnout",
               .field = field(&P::burnout_margin)});
  t.push_back({.section = s, .name = "thrust_smoothing_s", .type = K::kNumber, .unit = "s",
               .value = p.thrust_smoothing, .bound = closed(0.0, 0.1), .constraint = "motor only",
               .meaning = "knots of T(t) rounded over +/- this for the NLP (0: exact)",
               .field = field(&P::thrust_smoothing)});
  t.push_back({.section = s, .name = "tf_guess_s", .type = K::kNumber, .unit = "s",
               .value = p.tf_guess, .bound = closed(0.0, 1e4),
               .meaning = "duration of the straight-line guess (0: mid of the time bounds)",
               .field = field(&P::tf_guess)});
  t.push_back({.section = s, .name = "target_px_m", .type = K::kNumber, .unit = "m",
               .value = p.target_px, .meaning = "where to touch down",
               .field = field(&P::target_px)});
  t.push_back({.section = s, .name = "target_py_m", .type = K::kNumber, .unit = "m",
               .value = p.target_py, .meaning = "y of the touchdown point (spatial scenarios)",
               .field = field(&P::target_py)});
  t.push_back({.section = s, .name = "touchdown_vz_m_s", .type = K::kNumbers, .unit = "m/s",
               .value = std::vector<double>{p.touchdown_vz_min, p.touchdown_vz_max}, .count = 2,
               .constraint = "[min, max] with min <= max <= 0", .meaning = "window of vz at touchdown",
               .field = range(at(&P::touchdown_vz_min), at(&P::touchdown_vz_max))});
  t.push_back({.section = s, .name = "px_tolerance_m", .type = K::kNumber, .unit = "m",
               .value = p.px_tolerance, .bound = at_least(0.0),
               .meaning = "|px(tf) - target_px_m| allowed (spatial: the horizontal distance)",
               .field = field(&P::px_tolerance)});
  t.push_back({.section = s, .name = "vx_tolerance_m_s", .type = K::kNumber, .unit = "m/s",
               .value = p.vx_tolerance, .bound = at_least(0.0), .meaning = "|vx(tf)| allowed (spatial: the horizontal speed)",
               .field = field(&P::vx_tolerance)});
  t.push_back({.section = s, .name = "theta_tolerance_deg", .type = K::kNumber, .unit = "deg",
               .value = p.theta_tolerance / kDeg, .bound = at_least(0.0),
               .meaning = "|theta(tf)| allowed (spatial: the tilt)",
               .field = field(&P::theta_tolerance, kDeg)});
  t.push_back({.section = s, .name = "q_tolerance_deg_s", .type = K::kNumber, .unit = "deg/s",
               .value = p.q_tolerance / kDeg, .bound = at_least(0.0),
               .meaning = "|q(tf)| allowed (spatial: |(wx, wy)|)",
               .field = field(&P::q_tolerance, kDeg)});
}

void add_planner_path_and_solver(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.section = s, .name = "theta_max_deg", .type = K::kNumber, .unit = "deg",
               .value = p.theta_max / kDeg, .bound = open(0.0, 90.0),
               .constraint = "the initial pitch must lie within +/- theta_max_deg",
               .meaning = "|theta| on the whole path (spatial: the tilt)",
               .field = field(&P::theta_max, kDeg)});
  t.push_back({.section = s, .name = "glide_slope_deg", .type = K::kNumber, .unit = "deg",
               .default_note = "no cone", .bound = open(0.0, 90.0),
               .constraint = "the initial state must lie inside the cone",
               .meaning = "pz >= tan(angle) |px - target_px_m| on the whole path",
               .field = field(&P::glide_slope, kDeg)});
  const std::string no_rate_rows = "no bound (the plan has no rate rows for this input)";
  t.push_back({.section = s, .name = "delta_bar_rate_max_deg_s", .type = K::kNumber,
               .unit = "deg/s", .default_note = "the whole range per period, delta_max nu",
               .bound = above(0.0), .none_means = no_rate_rows, .meaning = "|d delta_bar / dt|",
               .field = field(&P::delta_bar_rate_max, kDeg)});
  t.push_back({.section = s, .name = "thrust_increment_rate_max_n_s", .type = K::kNumber,
               .unit = "N/s", .default_note = "the whole range per period, |dT_min| nu",
               .bound = above(0.0), .none_means = no_rate_rows, .meaning = "|d dT / dt|",
               .field = field(&P::thrust_increment_rate_max)});
  t.push_back({.section = s, .name = "initial_guess", .type = K::kWord,
               .value = std::string(to_string(p.initial_guess)),
               .constraint = "file needs initial_guess_file",
               .meaning = "lqr: the averaged closed-loop LQR flight; file: a previous plan",
               .field = choice(&P::initial_guess, kGuesses)});
  t.push_back({.section = s, .name = "initial_guess_file", .type = K::kWord,
               .value = p.initial_guess_file, .constraint = "initial_guess file only",
               .meaning = "a reference.csv of a plan",
               .field = field(&P::initial_guess_file)});
  t.push_back({.section = s, .name = "max_iterations", .type = K::kInteger,
               .value = static_cast<double>(p.max_iterations), .bound = closed(1, 100000),
               .meaning = "Ipopt iteration limit",
               .field = field(&P::max_iterations)});
  t.push_back({.section = s, .name = "tolerance", .type = K::kNumber, .value = p.tolerance,
               .bound = open(0.0, 1e-2), .meaning = "Ipopt tol",
               .field = field(&P::tolerance)});
  t.push_back({.section = s, .name = "hessian", .type = K::kWord,
               .value = std::string(p.limited_memory_hessian ? "limited_memory" : "exact"), .meaning = "exact Hessian or L-BFGS",
               .field = choice(&P::limited_memory_hessian, kHessians)});
  t.push_back({.section = s, .name = "samples_per_segment", .type = K::kInteger,
               .value = static_cast<double>(p.samples_per_segment), .bound = closed(1, 1000),
               .meaning = "reference.csv rows per segment",
               .field = field(&P::samples_per_segment)});
  t.push_back({.section = s, .name = "linear_solver", .type = K::kWord,
               .value = std::string(to_string(p.linear_solver)),
               .meaning = "KKT solves in Ipopt: ldl (sparse LDL^T) or mumps",
               .field = choice(&P::linear_solver, kLinearSolvers)});
  t.push_back({.section = s, .name = "nlp_solver", .type = K::kWord,
               .value = std::string(to_string(p.nlp_solver)),
               .meaning = "cold starts with ldl: the own interior point with Ipopt where it fails, or Ipopt alone",
               .field = choice(&P::nlp_solver, kNlpSolvers)});
}

}  // namespace

void add_planner(std::vector<ScenarioKey>& t) {
  add_planner_objective(t);
  add_planner_times_and_touchdown(t);
  add_planner_path_and_solver(t);
}

}  // namespace unthrottled::key_rows
