// The planner with a solid motor against independent checks: the closed-form
// ignition altitude of a constant-thrust vertical descent, RK4 re-integration of the whole
// planned flight (coast, ignition, powered descent with the motor's T(t), m(t), J(t)) from
// the initial state, and the objectives on a G25-sized landing (the scenario
// solid_landing.yaml's vehicle and start, built here directly).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "unthrottled/scenario/motor_file.h"
#include "unthrottled/planner/planner.h"
#include "unthrottled/planner/transcription.h"
#include "unthrottled/sim/dynamics.h"
#include "unthrottled/sim/rk4.h"
#include "unthrottled/sim/thrust_factor.h"
#include "test_support.h"

namespace unthrottled {
namespace {

using testing::kSource;

ThrustCurve flat_light_curve(double thrust, double burn_time, double propellant_mass) {
  ThrustCurve c;
  c.name = "FLAT";
  c.propellant_mass = propellant_mass;
  c.loaded_mass = 0.1;
  c.points = {{0.0, thrust}, {burn_time - 0.01, thrust}, {burn_time, 0.0}};
  return c;
}

// solid_landing.yaml: 2.4 kg lander on an AeroTech G25, falling at 10 m/s from 20 m, 2 m
// to the side.
PlanProblem g25_problem() {
  PlanProblem p;
  p.vehicle = paper_vehicle();
  p.vehicle.mass = 2.4;
  p.vehicle.inertia = 0.096;
  p.vehicle.lever_arm = 0.45;
  p.motor = Motor(load_motor(kSource + "/data/motors/AeroTech_G25.eng", "G25"), 0.0, true);
  p.vehicle.thrust = p.motor->total_impulse() / p.motor->burn_time();
  p.nu_hz = 8.0;
  p.initial_state << -2.0, 20.0, 1.0, -10.0, 0.0, 0.0;
  p.settings.tf_min = 0.5;
  p.settings.tf_max = 5.0;
  p.settings.touchdown_vz_min = -0.5;
  p.settings.touchdown_vz_max = -0.1;
  return p;
}

// The full planned flight re-integrated by RK4 on the averaged dynamics from the initial
// state: zero thrust and inputs until the planned ignition, then the motor lit there
// (T(t), m(t), J(t) sampled at each stage) with the plan's interpolated inputs.
struct PlannedFlight {
  using Vector = State;
  const PlannedTrajectory* plan;
  const Motor* motor;  // lit at the planned ignition time
  Vehicle loaded;
  Vector derivative(double t, const Vector& x) const {
    const MotorSample m = motor->sample(loaded, t);
    return averaged_dynamics<double, double>(x, plan->input_at(t), loaded,
                                             InstantPropulsion<double>{m.thrust, m.mass, m.inertia});
  }
};

// Returns the state at the planned touchdown time; the coast and the powered phase are
// stepped separately so that no step straddles ignition (where T jumps for a curve with an
// explicit first point).
State reintegrate(const PlanProblem& problem, const PlanResult& r, int steps_per_segment) {
  const PlannedTrajectory& p = r.trajectory;
  const Motor lit = problem.motor->with_ignition_time(p.ignition_time);
  const PlannedFlight flight{&p, &lit, problem.vehicle};
  State x = problem.initial_state;
  const int coast_steps = 2000;
  for (int i = 0; i < coast_steps; ++i) {
    const double h = p.ignition_time / coast_steps;
    x = rk4_step(flight, i * h, x, h, flight.derivative(i * h, x));
  }
  const int steps = p.segments * steps_per_segment;
  const double h = p.powered_duration() / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = p.ignition_time + i * h;
    x = rk4_step(flight, t, x, h, flight.derivative(t, x));
  }
  return x;
}

// Pure vertical, constant thrust, no propellant burned (m constant): minimum time is full
// thrust (dT = 0, no oscillation) from ignition to touchdown, a constant deceleration
// a = T/m - g, so the ignition altitude is h = (v0^2 - vf^2) / (2 a) with v0 the speed at
// ignition and vf the touchdown speed (window [-1e-3, 0]: vf^2 <= 1e-6 m^2/s^2, negligible
// against v0^2 ~ 200). Independently of the plan, the coast from (pz0, vz0) meets that
// altitude at the root of pz0 + vz0 t - g t^2/2 = (vz0 - g t)^2 / (2 a). Hermite-Simpson
// represents these quadratic-in-time arcs exactly; what is left is the placement of the
// ignition against the first segment (below). Measured relative errors: altitude 1.6e-4
// against the closed form from the planned ignition speed, 4.1e-5 against the one from the
// start, ignition time 2.5e-4; bounds 5e-4, 2e-4, 1e-3.
TEST(PlannerMotorSolve, VerticalConstantThrustIgnitionAltitudeMatchesClosedForm) {
  PlanProblem p;
  p.vehicle = paper_vehicle();
  p.vehicle.mass = 2.7;
  p.vehicle.thrust = 36.0;
  p.motor = Motor(flat_light_curve(36.0, 6.0, 0.0), 0.0, true);
  p.initial_state << 0.0, 40.0, 0.0, -12.0, 0.0, 0.0;
  p.settings.objective = PlanObjective::kMinTime;
  p.settings.touchdown_vz_min = -1e-3;
  p.settings.touchdown_vz_max = 0.0;
  p.settings.tf_min = 0.2;
  p.settings.tf_max = 5.0;
  const PlanResult r = solve_plan(p, ignition_guess(p));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message << " " << r.most_violated;
  EXPECT_LT(r.max_violation, 1e-8) << r.most_violated;

  const double g = p.vehicle.gravity;
  const double a = p.vehicle.thrust / p.vehicle.mass - g;
  const State& ignition = r.trajectory.x.front();
  const double v0 = -ignition[state::kVz];
  const double vf = -r.trajectory.x.back()[state::kVz];
  const double h_closed = (v0 * v0 - vf * vf) / (2.0 * a);
  const double h_planned = ignition[state::kPz];
  // Independent ignition time: solve the quadratic (g^2/(2a) + g/2) t^2 - (vz0 g / a + vz0) t
  // + vz0^2 / (2a) - pz0 = 0 (vf = 0) for its positive root.
  const double pz0 = p.initial_state[state::kPz], vz0 = p.initial_state[state::kVz];
  const double qa = g * g / (2 * a) + g / 2, qb = -(vz0 * g / a + vz0), qc = vz0 * vz0 / (2 * a) - pz0;
  const double t_closed = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const double h_from_start = pz0 + vz0 * t_closed - 0.5 * g * t_closed * t_closed;
  // The ignition point itself is left out: its dT only enters the first segment's
  // quadrature, and the discrete optimum trades a dip there (-0.27 N at N = 60, -1.6 N at
  // N = 10: an O(h) artifact of the first segment) against the ignition time at O(h^2).
  double dT_max = 0.0;
  for (std::size_t j = 1; j < r.trajectory.u.size(); ++j)
    dT_max = std::max(dT_max, std::abs(r.trajectory.u[j][input::kThrustIncrement]));
  std::printf("vertical constant thrust: ignition at t = %.6f s, h = %.6f m (closed form %.6f m "
              "from v0 = %.4f m/s, rel. error %.2e; from the start t = %.6f s, h = %.6f m, rel. "
              "error %.2e); max |dT| = %.2e N; %d iterations, %.0f ms\n",
              r.ignition_time(), h_planned, h_closed, v0, h_planned / h_closed - 1, t_closed,
              h_from_start, h_planned / h_from_start - 1, dT_max, r.iterations, r.solve_time_ms);
  EXPECT_NEAR(h_planned / h_closed, 1.0, 5e-4);
  EXPECT_NEAR(h_planned / h_from_start, 1.0, 2e-4);
  EXPECT_NEAR(r.ignition_time() / t_closed, 1.0, 1e-3);
  // Zero oscillation: min_time keeps full thrust. What the barrier leaves (the push-off from
  // the bound dT <= 0, mu / z at the final barrier parameter): measured 1.7e-6 N with the
  // planner's interior point (mu down to 1e-11), 2.3e-7 N with Ipopt's adaptive barrier,
  // against a 2.4 N range.
  EXPECT_LT(dT_max, 5e-6);
}

// Re-integration of the planned G25 landing: the whole flight from the initial state lands
// near the planned touchdown state. Hermite-Simpson is 4th order on smooth arcs, but T(t)
// has kinks at the curve's 32 knots, where the local error drops to O(h^3) per kink. A
// 60-segment plan over ~2.4 s (h ~ 40 ms) thus keeps the error at the cm level: measured
// px 1.4e-2, pz 2.9e-3 m, vx 1.8e-2, vz 2.3e-3 m/s; bounds 5e-2, 1e-2 m, 5e-2, 1e-2 m/s.
TEST(PlannerMotorSolve, G25PlanReintegratesToItsTouchdown) {
  const PlanProblem p = g25_problem();
  const auto start = std::chrono::steady_clock::now();
  const PlanResult r = solve_plan(p, ignition_guess(p));
  const double wall_ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message << " " << r.most_violated;
  EXPECT_LT(r.max_defect, 1e-8);
  EXPECT_LT(r.max_violation, 1e-8) << r.most_violated;
  const State planned = r.trajectory.x.back();
  const State flown = reintegrate(p, r, 200);
  const State e = flown - planned;
  std::printf("G25 min_time HS N=60: ignition t = %.4f s at pz = %.3f m, vz = %.3f m/s; powered "
              "%.4f s, touchdown t = %.4f s (burnout %.3f s); %d iterations, %.0f ms (Ipopt %.0f ms, "
              "callbacks %.0f ms); re-integration error px %.2e pz %.2e m, vx %.2e vz %.2e m/s\n",
              r.ignition_time(), r.trajectory.x.front()[state::kPz],
              r.trajectory.x.front()[state::kVz], r.trajectory.powered_duration(), r.trajectory.tf,
              r.ignition_time() + p.motor->burn_time(), r.iterations, wall_ms, r.solve_time_ms,
              r.function_time_ms, e[0], e[1], e[2], e[3]);
  EXPECT_LT(std::abs(e[state::kPx]), 5e-2);
  EXPECT_LT(std::abs(e[state::kPz]), 1e-2);
  EXPECT_LT(std::abs(e[state::kVx]), 5e-2);
  EXPECT_LT(std::abs(e[state::kVz]), 1e-2);
  // Touchdown before burnout by the margin, and inside the window.
  EXPECT_LE(r.trajectory.powered_duration(), p.motor->burn_time() - p.settings.burnout_margin + 1e-8);
  EXPECT_GE(planned[state::kVz], p.settings.touchdown_vz_min - 1e-8);
  EXPECT_LE(planned[state::kVz], p.settings.touchdown_vz_max + 1e-8);
}

// The margin of a plan's thrust increment from the nearer end of its range, as a fraction
// of the range |dT_min(t)| (0: on a bound, 0.5: mid-range): its minimum over the points with
// thrust, and its mean over the powered phase (points weighted equally: they are equally
// spaced in time).
struct Margin {
  double worst = 1.0, mean = 0.0;
};
Margin thrust_margin(const PlanProblem& p, const PlanResult& r) {
  const double k = -thrust_increment_min(1.0, p.vehicle.delta_max, p.thrust_factor_model);
  Margin m;
  int count = 0;
  for (std::size_t j = 0; j < r.trajectory.u.size(); ++j) {
    const double range = k * r.trajectory.thrust[j];
    if (range <= 0.0) continue;
    const double dT = r.trajectory.u[j][input::kThrustIncrement];
    const double margin = std::min(-dT, dT + range) / range;
    m.worst = std::min(m.worst, margin);
    m.mean += margin;
    ++count;
  }
  m.mean /= std::max(count, 1);
  return m;
}

// Every objective on a G25 landing: solved, feasible and a sane profile (no lateral
// excursion beyond 0.5 m outside [start, target], no climb, within +/- 15 deg of pitch).
// The vehicle is 2.2 kg here, not solid_landing's 2.4 kg: at 2.4 kg from 10 m/s the G25
// must burn at nearly full thrust until its thrust tails off to the weight (the centered
// plan then ends on dT = 0, mean margin 0.165, worst 0), and above ~2.5 kg it cannot land
// at all. At 2.2 kg min_time sits on dT = 0 (margin 0) and centered keeps dT at least 0.15
// of the range from either bound at every point and 0.4 on average (0.204 and 0.49 seen).
TEST(PlannerMotorSolve, EveryObjectiveGivesASaneProfileAndCenteredKeepsAuthority) {
  Margin centered_margin, min_time_margin;
  for (PlanObjective objective : {PlanObjective::kMinTime, PlanObjective::kWeightedSum,
                                  PlanObjective::kMinEffort, PlanObjective::kCentered}) {
    PlanProblem p = g25_problem();
    p.vehicle.mass = 2.2;
    p.vehicle.inertia = 0.088;
    p.settings.objective = objective;
    p.settings.time_weight = 0.1;
    const PlanResult r = solve_plan(p, ignition_guess(p));
    ASSERT_EQ(r.status, PlanStatus::kSolved) << to_string(objective) << " " << r.final_attempt().message
                                             << " " << r.most_violated;
    EXPECT_LT(r.max_violation, 1e-8) << to_string(objective) << ": " << r.most_violated;
    double px_min = 1e9, px_max = -1e9, pz_max = -1e9, theta_max = 0.0;
    for (const State& x : r.trajectory.x) {
      px_min = std::min(px_min, x[state::kPx]);
      px_max = std::max(px_max, x[state::kPx]);
      pz_max = std::max(pz_max, x[state::kPz]);
      theta_max = std::max(theta_max, std::abs(x[state::kTheta]));
    }
    const Margin margin = thrust_margin(p, r);
    std::printf("G25 %s: ignition %.4f s at pz %.3f m, powered %.4f s, objective %.5g, px in "
                "[%.3f, %.3f], max |theta| %.2f deg, dT margin worst %.3f mean %.3f of the "
                "range, %d iterations, %.0f ms\n",
                to_string(objective), r.ignition_time(), r.trajectory.x.front()[state::kPz],
                r.trajectory.powered_duration(), r.objective, px_min, px_max,
                theta_max * 180 / M_PI, margin.worst, margin.mean, r.iterations, r.solve_time_ms);
    EXPECT_GE(px_min, p.initial_state[state::kPx] - 0.5) << to_string(objective);
    EXPECT_LE(px_max, p.settings.target_px + 0.5) << to_string(objective);
    EXPECT_LE(pz_max, p.initial_state[state::kPz] + 1e-6) << to_string(objective);
    EXPECT_LT(theta_max, 15.0 * M_PI / 180) << to_string(objective);
    if (objective == PlanObjective::kCentered) centered_margin = margin;
    if (objective == PlanObjective::kMinTime) min_time_margin = margin;
  }
  EXPECT_GT(centered_margin.worst, 0.15);
  EXPECT_GT(centered_margin.mean, 0.4);
  EXPECT_LT(min_time_margin.mean, 1e-3);
}

// Where a centered landing exists (the same vehicle and start on a flat 38 N curve, T/W 1.6
// throughout), the centered plan keeps dT within 10 % of the range of mid-range at every
// point (margin >= 0.4): the objective's optimum is the centered profile itself.
TEST(PlannerMotorSolve, CenteredHoldsMidRangeWhereTheMotorAllows) {
  PlanProblem p = g25_problem();
  p.motor = Motor(flat_light_curve(38.0, 5.3, 0.0625), 0.0, true);
  p.settings.objective = PlanObjective::kCentered;
  const PlanResult r = solve_plan(p, ignition_guess(p));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.final_attempt().message << " " << r.most_violated;
  const Margin margin = thrust_margin(p, r);
  std::printf("flat 38 N centered: ignition %.4f s at pz %.3f m, powered %.4f s, dT margin worst "
              "%.3f mean %.3f, %d iterations\n", r.ignition_time(),
              r.trajectory.x.front()[state::kPz], r.trajectory.powered_duration(), margin.worst,
              margin.mean, r.iterations);
  EXPECT_GT(margin.worst, 0.4);
}

}  // namespace
}  // namespace unthrottled
