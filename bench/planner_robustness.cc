// Robustness of the planner over random landings: the paper landing's planner problem
// (scenarios/paper_landing_min_time.yaml: min-time, Hermite-Simpson, LQR-flight guess) from initial
// states drawn uniformly over px in [-7, 3] m, pz in [1, 8] m, vx, vz in [-2, 2] m/s,
// theta in [-15, 15] deg (q = 0), each solved with every KKT solver asked for (default
// ldl and mumps). Per draw: status, iterations, objective, solve time, MUMPS fallbacks of
// the ldl solve, the largest constraint violation (a solved plan must hold them to 1e-6),
// and, independent of the solver, the re-integration gap: RK4 of the averaged dynamics under
// the planned inputs from x(0) against the plan's final state (largest position or velocity
// difference, m or m/s; the transcription's own error at N = 60, large for aggressive
// minimum-time plans whose attitude mode amplifies it). A draw that falls faster than full upright thrust can
// brake before the ground (vz0^2 - 0.5^2 > 2 (T/m - g) pz0, the fastest touchdown being
// 0.5 m/s) is provably infeasible and must not end `solved`.
//
//   build/bench/planner_robustness [--draws N] [--seed S] [--solvers ldl,mumps] [--csv FILE]
//
// Prints a summary per solver and the objective differences where both solved; --csv
// writes one row per draw and solver. Deterministic: same draws for the same seed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "unthrottled/planner/kkt/ma27_abi.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/scenario_planner.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"

namespace unthrottled {
namespace {

constexpr double kDeg = 0.017453292519943295;

struct Outcome {
  std::string status = "crash";
  int iterations = 0;
  double objective = 0.0, solve_ms = 0.0, violation = 0.0, reintegration = 0.0;
  long fallbacks = 0;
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

Outcome solve(const Scenario& s, const std::string& solver) {
  Outcome o;
  try {
    PlanProblem problem = scenario_plan_problem(s);
    problem.settings.linear_solver = solver;
    const GuessTrajectory guess = scenario_lqr_guess(s);
    const long fallbacks = kkt::ma27_counters().mumps_fallbacks;
    const PlanResult r = solve_plan(problem, guess);
    o.fallbacks = kkt::ma27_counters().mumps_fallbacks - fallbacks;
    o.status = to_string(r.status);
    o.iterations = r.iterations;
    o.objective = r.objective;
    o.solve_ms = r.solve_time_ms;
    o.violation = r.max_violation;
    if (r.status == PlanStatus::kSolved) o.reintegration = reintegration_error(r, problem.vehicle);
  } catch (const std::exception& e) {
    o.status = std::string("crash: ") + e.what();
  }
  return o;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

// Uniform in [lo, hi) from the generator's raw bits (the same on every platform).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

int run(int argc, char** argv) {
  int draws = 1000;
  unsigned long long seed = 1;
  std::vector<std::string> solvers = {"ldl", "mumps"};
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--draws") draws = std::atoi(value.c_str());
    else if (key == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (key == "--csv") csv = value;
    else if (key == "--solvers") {
      solvers.clear();
      std::stringstream list(value);
      for (std::string name; std::getline(list, name, ',');) solvers.push_back(name);
    } else {
      std::fprintf(stderr, "planner_robustness: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const Scenario base = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing_min_time.yaml");
  const Vehicle& v = base.vehicle;
  const double brake = v.thrust / v.mass - v.gravity;  // m/s^2, full thrust upright
  FILE* out = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
  if (out) std::fprintf(out, "draw,px,pz,vx,vz,theta_deg,unreachable,solver,status,iterations,objective,solve_ms,fallbacks,max_violation,reintegration\n");
  std::mt19937_64 rng(seed);
  std::vector<std::vector<Outcome>> results(solvers.size());
  std::vector<char> unreachable;
  for (int d = 0; d < draws; ++d) {
    Scenario s = base;
    State& x0 = s.initial_state;
    x0 = State::Zero();
    x0[state::kPx] = uniform(rng, -7.0, 3.0);
    x0[state::kPz] = uniform(rng, 1.0, 8.0);
    x0[state::kVx] = uniform(rng, -2.0, 2.0);
    x0[state::kVz] = uniform(rng, -2.0, 2.0);
    x0[state::kTheta] = uniform(rng, -15.0, 15.0) * kDeg;
    const double vz = x0[state::kVz];
    unreachable.push_back(vz < -0.5 && vz * vz - 0.25 > 2.0 * brake * x0[state::kPz]);
    for (std::size_t k = 0; k < solvers.size(); ++k) {
      const Outcome o = solve(s, solvers[k]);
      results[k].push_back(o);
      if (out)
        std::fprintf(out, "%d,%.6f,%.6f,%.6f,%.6f,%.4f,%d,%s,%s,%d,%.12g,%.2f,%ld,%.3e,%.3e\n", d,
                     x0[0], x0[1], x0[2], x0[3], x0[4] / kDeg, unreachable.back(),
                     solvers[k].c_str(), o.status.c_str(), o.iterations, o.objective, o.solve_ms,
                     o.fallbacks, o.violation, o.reintegration);
    }
    if (out) std::fflush(out);
  }
  if (out) std::fclose(out);

  std::printf("%d draws (seed %llu), %d provably unreachable\n", draws, seed,
              static_cast<int>(std::count(unreachable.begin(), unreachable.end(), 1)));
  for (std::size_t k = 0; k < solvers.size(); ++k) {
    int solved = 0, infeasible = 0, crashes = 0, other = 0, wrong = 0, bad_plans = 0;
    long fallbacks = 0;
    std::vector<double> iterations, times, gaps;
    for (int d = 0; d < draws; ++d) {
      const Outcome& o = results[k][d];
      fallbacks += o.fallbacks;
      if (o.status == "solved") {
        ++solved;
        iterations.push_back(o.iterations);
        times.push_back(o.solve_ms);
        gaps.push_back(o.reintegration);
        if (unreachable[d]) ++wrong;
        if (o.violation > 1e-6) ++bad_plans;
      } else if (o.status == "infeasible") {
        ++infeasible;
      } else if (o.status.rfind("crash", 0) == 0) {
        ++crashes;
      } else {
        ++other;
      }
    }
    std::printf("%-6s solved %d (%.1f %%), infeasible %d, other %d, crashes %d; solved although "
                "unreachable %d; solved with a violation > 1e-6: %d; MUMPS fallbacks %ld; "
                "iterations median %.0f p95 %.0f; solve ms median %.1f p95 %.1f; re-integration "
                "gap median %.3f p90 %.3f\n",
                solvers[k].c_str(), solved, 100.0 * solved / draws, infeasible, other, crashes,
                wrong, bad_plans, fallbacks, quantile(iterations, 0.5), quantile(iterations, 0.95),
                quantile(times, 0.5), quantile(times, 0.95), quantile(gaps, 0.5), quantile(gaps, 0.9));
  }
  if (solvers.size() >= 2) {  // the first solver against the second where both solved
    int both = 0, same = 0, first_lower = 0, second_lower = 0, status_differs = 0;
    double worst_first = 0.0, worst_second = 0.0;
    for (int d = 0; d < draws; ++d) {
      const Outcome &a = results[0][d], &b = results[1][d];
      if (a.status != b.status) ++status_differs;
      if (a.status != "solved" || b.status != "solved") continue;
      ++both;
      const double rel = (a.objective - b.objective) / std::max(1e-12, std::abs(b.objective));
      if (std::abs(rel) <= 1e-6) ++same;
      else if (rel < 0.0) ++first_lower, worst_second = std::max(worst_second, -rel);
      else ++second_lower, worst_first = std::max(worst_first, rel);
    }
    std::printf("%s vs %s: status differs in %d draws; both solved %d: same objective (1e-6 "
                "relative) %d, %s lower %d (%s up to %.2f %% higher), %s lower %d (%s up to "
                "%.2f %% higher)\n",
                solvers[0].c_str(), solvers[1].c_str(), status_differs, both, same,
                solvers[0].c_str(), first_lower, solvers[1].c_str(), 100.0 * worst_second,
                solvers[1].c_str(), second_lower, solvers[0].c_str(), 100.0 * worst_first);
  }
  return 0;
}

}  // namespace
}  // namespace unthrottled

int main(int argc, char** argv) { return unthrottled::run(argc, argv); }
