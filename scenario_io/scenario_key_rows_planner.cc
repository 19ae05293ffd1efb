#include "unthrottled/scenario/scenario_key_rows_detail.h"

#include "unthrottled/planner/plan_problem.h"

// Each row names only the fields it sets (designated initializers); the others keep the
// defaults of ScenarioKey, which is what -Wmissing-field-initializers would flag.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace unthrottled::key_rows {
namespace {

using K = KeyType;

void add_planner_objective(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.name = "planner", .type = K::kSection,
               .meaning = "the landing plan: direct collocation on the averaged dynamics (eq. 35), Ipopt"});
  t.push_back({.section = s, .name = "transcription", .type = K::kWord,
               .value = std::string(to_string(p.transcription)),
               .choices = {"hermite_simpson", "hermite_simpson_separated", "hermite_simpson_compressed",
                           "trapezoidal"},
               .constraint = "hermite_simpson_compressed: not with a motor: section",
               .meaning = "the collocation scheme; Hermite-Simpson's midpoint states are variables "
                          "(separated) or eliminated (compressed: the same problem, fewer "
                          "variables); hermite_simpson: the separated form"});
  t.push_back({.section = s, .name = "segments", .type = K::kInteger,
               .value = static_cast<double>(p.segments), .bound = closed(2, 2000),
               .meaning = "N, collocation segments"});
  t.push_back({.section = s, .name = "objective", .type = K::kWord,
               .value = std::string(to_string(p.objective)),
               .choices = {"min_time", "min_effort", "weighted_sum", "centered"},
               .meaning = "what the plan minimizes (planner/plan_problem.h)"});
  t.push_back({.section = s, .name = "time_weight", .type = K::kNumber, .unit = "1/s",
               .value = p.time_weight, .bound = at_least(0.0),
               .constraint = "objective weighted_sum only; not 0 together with effort_weight",
               .meaning = "weight of tf"});
  t.push_back({.section = s, .name = "effort_weight", .type = K::kNumber, .value = p.effort_weight,
               .bound = at_least(0.0), .constraint = "objective weighted_sum only",
               .meaning = "weight of the effort integral"});
  t.push_back({.section = s, .name = "regularization", .type = K::kNumber,
               .value = p.regularization, .bound = at_least(0.0),
               .constraint = "objective min_time only", .meaning = "effort weight added to min_time"});
  t.push_back({.section = s, .name = "centering_weight", .type = K::kNumber,
               .value = p.centering_weight, .bound = above(0.0),
               .constraint = "objective centered only",
               .meaning = "weight of dT's distance from mid-range, in half-ranges"});
  t.push_back({.section = s, .name = "effort_weights", .type = K::kNumbers, .unit = "1/rad^2, 1/N^2",
               .value = std::vector<double>{p.effort_weights[0], p.effort_weights[1]},
               .bound = at_least(0.0), .count = kInputDim, .constraint = "not both 0",
               .meaning = "effort weights on delta_bar^2 and on (dT - (m g - T))^2"});
  t.push_back({.section = s, .name = "attitude_weight", .type = K::kNumber, .unit = "1/rad^2",
               .value = p.attitude_weight, .bound = at_least(0.0),
               .meaning = "effort weight on theta^2"});
}

void add_planner_times_and_touchdown(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.section = s, .name = "final_time_s", .type = K::kNumber, .unit = "s",
               .default_note = "free in [tf_min_s, tf_max_s]", .bound = open(0.0, 1e4),
               .constraint = "not with tf_min_s, tf_max_s", .meaning = "fixes the final time"});
  t.push_back({.section = s, .name = "tf_min_s", .type = K::kNumber, .unit = "s", .value = p.tf_min,
               .bound = open(0.0, 1e4), .constraint = "<= tf_max_s",
               .meaning = "least final time (with a motor: of the powered phase)"});
  t.push_back({.section = s, .name = "tf_max_s", .type = K::kNumber, .unit = "s", .value = p.tf_max,
               .bound = open(0.0, 1e4), .meaning = "largest final time (with a motor: of the powered phase)"});
  t.push_back({.section = s, .name = "ignition_time_min_s", .type = K::kNumber, .unit = "s",
               .value = p.ignition_time_min, .bound = at_least(0.0), .constraint = "motor only",
               .meaning = "earliest ignition (flight time)"});
  t.push_back({.section = s, .name = "ignition_time_max_s", .type = K::kNumber, .unit = "s",
               .default_note = "the coast's ground contact",
               .constraint = "motor only; >= ignition_time_min_s", .meaning = "latest ignition"});
  t.push_back({.section = s, .name = "burnout_margin_s", .type = K::kNumber, .unit = "s",
               .value = p.burnout_margin, .bound = at_least(0.0),
               .constraint = "motor only; tf_min_s must fit before burnout minus the margin",
               .meaning = "touch down at least this long before burnout"});
  t.push_back({.section = s, .name = "thrust_smoothing_s", .type = K::kNumber, .unit = "s",
               .value = p.thrust_smoothing, .bound = closed(0.0, 0.1), .constraint = "motor only",
               .meaning = "knots of T(t) rounded over +/- this for the NLP (0: exact)"});
  t.push_back({.section = s, .name = "tf_guess_s", .type = K::kNumber, .unit = "s",
               .value = p.tf_guess, .bound = closed(0.0, 1e4),
               .meaning = "duration of the straight-line guess (0: mid of the time bounds)"});
  t.push_back({.section = s, .name = "target_px_m", .type = K::kNumber, .unit = "m",
               .value = p.target_px, .meaning = "where to touch down"});
  t.push_back({.section = s, .name = "touchdown_vz_m_s", .type = K::kNumbers, .unit = "m/s",
               .value = std::vector<double>{p.touchdown_vz_min, p.touchdown_vz_max}, .count = 2,
               .constraint = "[min, max] with min <= max <= 0", .meaning = "window of vz at touchdown"});
  t.push_back({.section = s, .name = "px_tolerance_m", .type = K::kNumber, .unit = "m",
               .value = p.px_tolerance, .bound = at_least(0.0),
               .meaning = "|px(tf) - target_px_m| allowed"});
  t.push_back({.section = s, .name = "vx_tolerance_m_s", .type = K::kNumber, .unit = "m/s",
               .value = p.vx_tolerance, .bound = at_least(0.0), .meaning = "|vx(tf)| allowed"});
  t.push_back({.section = s, .name = "theta_tolerance_deg", .type = K::kNumber, .unit = "deg",
               .value = p.theta_tolerance / kDeg, .bound = at_least(0.0),
               .meaning = "|theta(tf)| allowed"});
  t.push_back({.section = s, .name = "q_tolerance_deg_s", .type = K::kNumber, .unit = "deg/s",
               .value = p.q_tolerance / kDeg, .bound = at_least(0.0), .meaning = "|q(tf)| allowed"});
}

void add_planner_path_and_solver(std::vector<ScenarioKey>& t) {
  const PlannerSettings p;
  const std::string s = "planner";
  t.push_back({.section = s, .name = "theta_max_deg", .type = K::kNumber, .unit = "deg",
               .value = p.theta_max / kDeg, .bound = open(0.0, 90.0),
               .constraint = "the initial pitch must lie within +/- theta_max_deg",
               .meaning = "|theta| on the whole path"});
  t.push_back({.section = s, .name = "glide_slope_deg", .type = K::kNumber, .unit = "deg",
               .default_note = "no cone", .bound = open(0.0, 90.0),
               .constraint = "the initial state must lie inside the cone",
               .meaning = "pz >= tan(angle) |px - target_px_m| on the whole path"});
  const std::string no_rate_rows = "no bound (the plan has no rate rows for this input)";
  t.push_back({.section = s, .name = "delta_bar_rate_max_deg_s", .type = K::kNumber,
               .unit = "deg/s", .default_note = "the whole range per period, delta_max nu",
               .bound = above(0.0), .none_means = no_rate_rows, .meaning = "|d delta_bar / dt|"});
  t.push_back({.section = s, .name = "thrust_increment_rate_max_n_s", .type = K::kNumber,
               .unit = "N/s", .default_note = "the whole range per period, |dT_min| nu",
               .bound = above(0.0), .none_means = no_rate_rows, .meaning = "|d dT / dt|"});
  t.push_back({.section = s, .name = "initial_guess", .type = K::kWord,
               .value = std::string(to_string(p.initial_guess)),
               .choices = {"lqr", "straight_line", "file"},
               .constraint = "file needs initial_guess_file",
               .meaning = "lqr: the averaged closed-loop LQR flight; file: a previous plan"});
  t.push_back({.section = s, .name = "initial_guess_file", .type = K::kWord,
               .value = p.initial_guess_file, .constraint = "initial_guess file only",
               .meaning = "a reference.csv of a plan"});
  t.push_back({.section = s, .name = "max_iterations", .type = K::kInteger,
               .value = static_cast<double>(p.max_iterations), .bound = closed(1, 100000),
               .meaning = "Ipopt iteration limit"});
  t.push_back({.section = s, .name = "tolerance", .type = K::kNumber, .value = p.tolerance,
               .bound = open(0.0, 1e-2), .meaning = "Ipopt tol"});
  t.push_back({.section = s, .name = "hessian", .type = K::kWord,
               .value = std::string(p.limited_memory_hessian ? "limited_memory" : "exact"),
               .choices = {"exact", "limited_memory"}, .meaning = "exact Hessian or L-BFGS"});
  t.push_back({.section = s, .name = "samples_per_segment", .type = K::kInteger,
               .value = static_cast<double>(p.samples_per_segment), .bound = closed(1, 1000),
               .meaning = "reference.csv rows per segment"});
  t.push_back({.section = s, .name = "linear_solver", .type = K::kWord,
               .value = std::string(to_string(p.linear_solver)),
               .choices = {"ldl", "mumps"},
               .meaning = "KKT solves in Ipopt: ldl (sparse LDL^T) or mumps"});
  t.push_back({.section = s, .name = "nlp_solver", .type = K::kWord,
               .value = std::string(to_string(p.nlp_solver)),
               .choices = {"interior_point", "ipopt"},
               .meaning = "cold starts with ldl: the own interior point with Ipopt where it fails, or Ipopt alone"});
}

}  // namespace

void add_planner(std::vector<ScenarioKey>& t) {
  add_planner_objective(t);
  add_planner_times_and_touchdown(t);
  add_planner_path_and_solver(t);
}

}  // namespace unthrottled::key_rows
