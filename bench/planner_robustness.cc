// Robustness of the planner over random landings: a shipped planner problem (--objective
// min_time: scenarios/paper_landing_min_time.yaml, Hermite-Simpson 60, LQR-flight guess;
// min_effort: scenarios/paper_landing_min_effort.yaml, the fixed-time 6 s minimum-effort
// problem with exact touchdown and a straight-line guess) from initial states drawn
// uniformly over the box around the paper landing's x0 = [-2, 2, 0, 0, 0, 0]: px in
// [-7, 3] m, pz in [1, 8] m, vx, vz in [-2, 2] m/s, theta in [-15, 15] deg (q = 0), each
// solved with every KKT solver asked for (default ldl and mumps) from the scenario's guess.
//
// Per draw and solver: status, iterations, objective, tf, solve time, MUMPS fallbacks (ldl
// solves that solve_plan gave to MUMPS), the planner's own largest violation, the outcome
// of the planner's own interior point (nlp solver interior_point), and two
// checks of a solved plan that do not use the planner's code: plan_feasibility.h
// re-evaluates every condition of the problem (defects with sim's averaged dynamics, path
// bounds, coupling, rates, touchdown), and the re-integration gap (RK4 of the averaged
// dynamics under the planned inputs from x(0) against the plan's final state: the
// transcription's own error at N = 60, large for aggressive minimum-time plans, not a
// feasibility test). A draw falling faster than full upright thrust can brake before the
// ground (vz0 < -c and vz0^2 - c^2 > 2 (T/m - g) pz0, c = -touchdown_vz_min the fastest
// touchdown allowed: 0.5 m/s min-time, 0.3 m/s min-effort) is provably unreachable and must
// not end `solved`. Exceptions are caught and counted as crashes.
//
//   build/bench/planner_robustness [--draws N] [--seed S] [--objective min_time|min_effort]
//                                  [--solvers ldl,mumps] [--csv FILE]
//   (a solver may name the Hermite-Simpson form and the NLP solver too:
//    --solvers ldl:separated,ldl:compressed,ldl:ipopt; ldl alone is the default interior
//    point with Ipopt where it fails, mumps always Ipopt's)
//                                  [--log-draw D] [--ipopt NAME=VALUE]... [--seconds S] [--from D]
//                                  [--skip-unreachable 0|1] [--kkt-pivot-floor F]
//
// --seconds: a wall-clock budget; no draw starts after it (the summary says how many ran).
// --from D: solve only draws D and later (the same draws as in the whole campaign);
// --skip-unreachable 1: leave out the provably unreachable draws (for quick experiments).
// --kkt-pivot-floor F: ldl's static pivot floor (SolverOptions::kkt_pivot_floor), e.g. 1e-8.
// --log-draw writes Ipopt's iteration log (print level 5) of draw D to draw<D>_<solver>.log
// (the log file asks for Ipopt: that draw is solved by Ipopt alone);
// --ipopt sets an Ipopt option on every solve (numeric if VALUE parses as a number, else a
// string), for experiments with Ipopt's path (an Ipopt option asks for Ipopt: every solve
// is then Ipopt's alone).
// Prints a summary per solver and the comparison of the first two solvers; --csv writes one
// row per draw with every solver's columns. Deterministic: the same draws for the same seed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <stdexcept>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "plan_feasibility.h"  // tests/support/
#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"

namespace unthrottled {
namespace {

constexpr double kDeg = 0.017453292519943295;
// A solved plan fails the independent check above this violation (m, m/s, rad, N or s).
// Ipopt holds the rows to constr_viol_tol 1e-10 and relaxes bounds by 1e-10 relative
// (ipopt_solver.cc); measured worst over 664 solved min-time plans (seed 1, both solvers):
// 8.1e-10, a delta_bar rate row; 3e-9 is 3.7x that.
constexpr double kFeasibilityTolerance = 3e-9;

struct Outcome {
  std::string status = "crash";
  int iterations = 0;
  double objective = 0.0, tf = 0.0, solve_ms = 0.0, violation = 0.0, reintegration = 0.0;
  long fallbacks = 0;
  bool interior_point = false;  ///< solved by the planner's own interior point, not Ipopt
  std::string interior_point_status;  ///< its outcome where it ran (empty: it did not)
  bench::FeasibilityCheck check;
  bool solved() const { return status == "solved"; }
  bool crashed() const { return status.rfind("crash", 0) == 0; }
  bool feasible() const { return check.worst <= kFeasibilityTolerance; }
};

struct PlannedInputs {
  using Vector = State;
  const PlannedTrajectory* plan;
  Vehicle vehicle;
  Vector derivative(double t, const Vector& x) const {
    return averaged_dynamics<double>(x, plan->input_at(t), vehicle);
  }
};

// Largest |position or velocity| difference between RK4 (200 steps per segment) under the
// planned inputs and the plan's final state.
double reintegration_error(const PlanResult& r, const Vehicle& v) {
  const PlannedTrajectory& p = r.trajectory;
  const PlannedInputs system{&p, v};
  const int steps = 200 * p.segments;
  const double h = p.tf / steps;
  State x = p.x.front();
  for (int i = 0; i < steps; ++i) x = rk4_step(system, i * h, x, h);
  const State e = x - p.x.back();
  return std::max({std::abs(e[state::kPx]), std::abs(e[state::kPz]), std::abs(e[state::kVx]),
                   std::abs(e[state::kVz])});
}

GuessTrajectory scenario_guess(const Scenario& s, const PlanProblem& problem) {
  if (problem.settings.initial_guess == InitialGuessKind::kStraightLine)
    return straight_line_guess(problem);
  return scenario_lqr_guess(s);
}

// `solver`: a KKT solver name, optionally with the Hermite-Simpson form, e.g. ldl:compressed.
Outcome solve(const Scenario& s, const std::string& solver, const SolverOptions& options) {
  Outcome o;
  try {
    PlanProblem problem = scenario_plan_problem(s);
    std::size_t colon = solver.find(':');
    const std::optional<LinearSolver> linear = linear_solver_named(solver.substr(0, colon));
    if (!linear) throw std::invalid_argument("unknown KKT solver " + solver.substr(0, colon));
    problem.settings.linear_solver = *linear;
    while (colon != std::string::npos) {  // then forms and NLP solvers, each after a colon
      const std::size_t next = solver.find(':', colon + 1);
      const std::string word = solver.substr(colon + 1, next == std::string::npos ? next : next - colon - 1);
      colon = next;
      if (word == "compressed") problem.settings.hermite_simpson_form = HermiteSimpsonForm::kCompressed;
      else if (word == "separated") problem.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
      else if (const auto nlp = nlp_solver_named(word)) problem.settings.nlp_solver = *nlp;
      else throw std::invalid_argument("unknown Hermite-Simpson form or NLP solver " + word);
    }
    const GuessTrajectory guess = scenario_guess(s, problem);
    const PlanResult r = solve_plan(problem, guess, options);
    o.fallbacks = problem.settings.linear_solver == LinearSolver::kLdl
                      ? std::count_if(r.attempts.begin(), r.attempts.end(), [](const SolveAttempt& a) {
                          return a.linear_solver == LinearSolver::kMumps;
                        })
                      : 0;
    o.status = to_string(r.status);
    o.interior_point = r.final_attempt().solver == NlpSolver::kInteriorPoint;
    if (r.attempts.front().solver == NlpSolver::kInteriorPoint)
      o.interior_point_status = r.attempts.front().message;
    o.iterations = r.iterations;
    o.objective = r.objective;
    o.tf = r.trajectory.tf;
    o.solve_ms = r.solve_time_ms;
    o.violation = r.max_violation;
    o.check = bench::check_feasibility(problem, r.trajectory);
    if (r.status == PlanStatus::kSolved) o.reintegration = reintegration_error(r, problem.vehicle);
  } catch (const std::exception& e) {
    o.status = std::string("crash: ") + e.what();
  } catch (...) {
    o.status = "crash: unknown exception";
  }
  return o;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::ceil(q * (v.size() - 1)))];
}

// Uniform in [lo, hi) from the generator's raw bits (the same on every platform).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Draw {
  int index;  ///< in the campaign's sequence of draws
  State x0;
  bool unreachable;
  std::vector<Outcome> outcomes;  ///< one per solver
};

void summarize_solver(const std::vector<Draw>& draws, std::size_t k, const std::string& name) {
  int solved = 0, own = 0, infeasible = 0, limit = 0, failed = 0, crashes = 0, wrong = 0, bad = 0;
  int interior_point = 0;
  std::map<std::string, int> interior_point_outcomes;
  long fallbacks = 0;
  double worst_check = 0.0;
  std::string worst_where = "none";
  std::vector<double> iterations, times, gaps;
  for (const Draw& d : draws) {
    const Outcome& o = d.outcomes[k];
    fallbacks += o.fallbacks;
    if (!o.interior_point_status.empty()) ++interior_point_outcomes[o.interior_point_status];
    if (o.solved()) {
      ++solved;
      own += o.fallbacks == 0;
      interior_point += o.interior_point;
      iterations.push_back(o.iterations);
      times.push_back(o.solve_ms);
      gaps.push_back(o.reintegration);
      if (o.check.worst > worst_check) worst_check = o.check.worst, worst_where = o.check.where;
      wrong += d.unreachable;
      bad += !o.feasible();
    } else if (o.status == "infeasible") {
      ++infeasible;
    } else if (o.status == "iteration_limit") {
      ++limit;
    } else if (o.crashed()) {
      ++crashes;
      std::printf("  draw %d %s: %s\n", d.index, name.c_str(),
                  o.status.c_str());
    } else {
      ++failed;
    }
  }
  const double n = static_cast<double>(draws.size());
  std::printf("%-6s solved %d (%.1f %%; %d without a MUMPS fallback), infeasible %d, iteration "
              "limit %d, failed %d, crashes %d; MUMPS fallbacks %ld\n",
              name.c_str(), solved, 100.0 * solved / n, own, infeasible, limit, failed, crashes,
              fallbacks);
  if (!interior_point_outcomes.empty()) {
    std::printf("       solved by the interior point %d, by Ipopt after it %d; the interior point's outcomes:",
                interior_point, solved - interior_point);
    for (const auto& [outcome, count] : interior_point_outcomes) std::printf(" %s %d,", outcome.c_str(), count);
    std::printf("\n");
  }
  std::printf("       solved although unreachable %d; solved but failing the independent check "
              "(> %.0e) %d (worst check of a solved plan %.2e, %s)\n",
              wrong, kFeasibilityTolerance, bad, worst_check, worst_where.c_str());
  std::printf("       iterations p50 %.0f p95 %.0f; solve ms p50 %.1f p95 %.1f; re-integration "
              "gap p50 %.3f p90 %.3f\n",
              quantile(iterations, 0.5), quantile(iterations, 0.95), quantile(times, 0.5),
              quantile(times, 0.95), quantile(gaps, 0.5), quantile(gaps, 0.9));
}

// The first solver against the second: statuses, and objectives where both solved.
void compare(const std::vector<Draw>& draws, const std::string& first, const std::string& second) {
  int differ = 0, both = 0, same = 0, first_lower = 0, second_lower = 0;
  double first_worst = 0.0, second_worst = 0.0;  // how much higher the other one's objective is
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const Outcome &a = draws[i].outcomes[0], &b = draws[i].outcomes[1];
    if (a.status != b.status) {
      ++differ;
      const Outcome& s = a.solved() ? a : b;
      std::printf("  draw %d: %s %s, %s %s", draws[i].index, first.c_str(), a.status.c_str(), second.c_str(),
                  b.status.c_str());
      if (s.solved())
        std::printf("; the solved plan's independent check %.2e (%s)%s", s.check.worst,
                    s.check.where.c_str(), s.feasible() ? ": feasible" : ": NOT FEASIBLE");
      std::printf("%s\n", draws[i].unreachable ? "; provably unreachable" : "");
    }
    if (!a.solved() || !b.solved()) continue;
    ++both;
    const double rel = (a.objective - b.objective) / std::max(1e-12, std::abs(b.objective));
    if (std::abs(rel) <= 1e-6) ++same;
    else if (rel < 0.0) ++first_lower, second_worst = std::max(second_worst, -rel);
    else ++second_lower, first_worst = std::max(first_worst, rel);
  }
  std::printf("%s vs %s: status differs in %d draws; both solved %d: same objective (1e-6 "
              "relative) %d, %s lower %d (%s up to %.3f %% higher), %s lower %d (%s up to "
              "%.3f %% higher)\n",
              first.c_str(), second.c_str(), differ, both, same, first.c_str(), first_lower,
              second.c_str(), 100.0 * second_worst, second.c_str(), second_lower, first.c_str(),
              100.0 * first_worst);
}

FILE* open_csv(const std::string& path, const std::vector<std::string>& solvers) {
  FILE* out = std::fopen(path.c_str(), "w");
  if (out == nullptr) {
    std::fprintf(stderr, "planner_robustness: cannot write %s\n", path.c_str());
    return nullptr;
  }
  std::fprintf(out, "draw,px,pz,vx,vz,theta_deg,unreachable");
  for (const std::string& s : solvers)
    for (const char* c : {"status", "iterations", "objective", "tf", "solve_ms", "fallbacks",
                          "max_violation", "check", "check_where", "reintegration", "interior_point"})
      std::fprintf(out, ",%s_%s", s.c_str(), c);
  std::fprintf(out, "\n");
  return out;
}

// One row per draw, written as soon as the draw is done (a stopped campaign keeps its rows).
void write_row(FILE* out, const Draw& draw) {
  const State& x = draw.x0;
  std::fprintf(out, "%d,%.6f,%.6f,%.6f,%.6f,%.4f,%d", draw.index, x[state::kPx], x[state::kPz],
               x[state::kVx], x[state::kVz], x[state::kTheta] / kDeg, draw.unreachable);
  for (const Outcome& o : draw.outcomes) {
    std::string status = o.status, where = o.check.where;
    std::replace(status.begin(), status.end(), ',', ';');
    std::replace(where.begin(), where.end(), ',', ';');
    std::fprintf(out, ",%s,%d,%.12g,%.12g,%.2f,%ld,%.3e,%.3e,%s,%.3e,%s", status.c_str(),
                 o.iterations, o.objective, o.tf, o.solve_ms, o.fallbacks, o.violation,
                 o.check.worst, where.c_str(), o.reintegration, o.interior_point_status.c_str());
  }
  std::fprintf(out, "\n");
  std::fflush(out);
}

struct Options {
  int draws = 1000, log_draw = -1, first = 0;
  unsigned long long seed = 1;
  std::string objective = "min_time", csv;
  double budget_s = INFINITY;  ///< wall-clock budget: no new draw starts after it
  std::vector<std::string> solvers = {"ldl", "mumps"};
  bool skip_unreachable = false;
  SolverOptions solver;
};

// The command line into `o`; false (after a message) for an unknown or invalid option.
bool parse_options(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i], value = i + 1 < argc ? argv[i + 1] : "";
    if (key == "--draws") o->draws = std::atoi(value.c_str());
    else if (key == "--seed") o->seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (key == "--objective") o->objective = value;
    else if (key == "--csv") o->csv = value;
    else if (key == "--seconds") o->budget_s = std::atof(value.c_str());
    else if (key == "--log-draw") o->log_draw = std::atoi(value.c_str());
    else if (key == "--from") o->first = std::atoi(value.c_str());
    else if (key == "--skip-unreachable") o->skip_unreachable = value == "1";
    else if (key == "--kkt-pivot-floor") o->solver.kkt_pivot_floor = std::atof(value.c_str());
    else if (key == "--ipopt" && value.find('=') != std::string::npos) {
      const std::string name = value.substr(0, value.find('=')), setting = value.substr(value.find('=') + 1);
      char* end = nullptr;
      const double number = std::strtod(setting.c_str(), &end);
      if (end != setting.c_str() && *end == '\0') o->solver.numeric_options.emplace_back(name, number);
      else o->solver.string_options.emplace_back(name, setting);
    } else if (key == "--solvers") {
      o->solvers.clear();
      std::stringstream list(value);
      for (std::string name; std::getline(list, name, ',');) o->solvers.push_back(name);
    } else {
      std::fprintf(stderr, "planner_robustness: unknown option %s\n", key.c_str());
      return false;
    }
  }
  if ((o->objective != "min_time" && o->objective != "min_effort") || o->draws < 1 || o->solvers.empty()) {
    std::fprintf(stderr, "planner_robustness: need --objective min_time|min_effort, --draws >= 1, a solver\n");
    return false;
  }
  return true;
}

int run(int argc, char** argv) {
  Options opt;
  if (!parse_options(argc, argv, &opt)) return 2;
  const int draws = opt.draws;
  const std::vector<std::string>& solvers = opt.solvers;
  const std::string& objective = opt.objective;
  const Scenario base = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) +
                                      "/scenarios/paper_landing_" + objective + ".yaml");
  const Vehicle& v = base.vehicle;
  const double brake = v.thrust / v.mass - v.gravity;  // m/s^2, full thrust upright
  const double touchdown = -scenario_plan_problem(base).settings.touchdown_vz_min;  // m/s
  std::mt19937_64 rng(opt.seed);
  std::vector<Draw> results;
  FILE* out = opt.csv.empty() ? nullptr : open_csv(opt.csv, solvers);
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  for (int d = 0; d < draws && elapsed() < opt.budget_s; ++d) {
    Scenario s = base;
    State& x0 = s.initial_state;
    x0 = State::Zero();
    x0[state::kPx] = uniform(rng, -7.0, 3.0);
    x0[state::kPz] = uniform(rng, 1.0, 8.0);
    x0[state::kVx] = uniform(rng, -2.0, 2.0);
    x0[state::kVz] = uniform(rng, -2.0, 2.0);
    x0[state::kTheta] = uniform(rng, -15.0, 15.0) * kDeg;
    const double vz = x0[state::kVz];
    if (d < opt.first) continue;  // drawn, so later draws are those of the whole campaign
    const bool unreachable = vz < -touchdown && vz * vz - touchdown * touchdown > 2.0 * brake * x0[state::kPz];
    if (unreachable && opt.skip_unreachable) continue;
    Draw draw{d, x0, unreachable, {}};
    for (const std::string& solver : solvers) {
      SolverOptions o = opt.solver;
      if (d == opt.log_draw) o.output_file = "draw" + std::to_string(d) + "_" + solver + ".log";
      draw.outcomes.push_back(solve(s, solver, o));
    }
    if (out) write_row(out, draw);
    results.push_back(std::move(draw));
  }
  const double seconds = elapsed();
  if (out) std::fclose(out);

  std::printf("%s: %zu of %d draws (seed %llu) in %.0f s, %d provably unreachable\n",
              objective.c_str(), results.size(), draws, opt.seed, seconds,
              static_cast<int>(std::count_if(results.begin(), results.end(),
                                             [](const Draw& d) { return d.unreachable; })));
  for (std::size_t k = 0; k < solvers.size(); ++k) summarize_solver(results, k, solvers[k]);
  if (solvers.size() >= 2) compare(results, solvers[0], solvers[1]);
  return 0;
}

}  // namespace
}  // namespace unthrottled

int main(int argc, char** argv) { return unthrottled::run(argc, argv); }
