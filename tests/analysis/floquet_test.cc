// Floquet analysis of the hover orbit: the orbit search, the three monodromy methods against
// each other and against exp(A Pi) for a constant-coefficient system, the paper's claims
// (stable at 3 Hz, no orbit below ~0.37 Hz, exponents -> averaged eigenvalues as nu grows),
// and the 8-state actuator loop (the command: tests/cli/floquet_test.cc).
#include <gtest/gtest.h>


#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <nlohmann/json.hpp>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/analysis/monodromy.h"
#include "unthrottled/analysis/periodic_orbit.h"
#include "unthrottled/controller/flight.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/scenario/setup.h"
#include "test_support.h"

namespace unthrottled {
namespace {
const std::string kPaperScenario = std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml";

/// The paper scenario regulated to its hover setpoint at nu (Hz) with `model`.
FlightSetup paper_hover(double nu_hz, PlantModel model = PlantModel::kFull) {
  Scenario s = load_scenario(kPaperScenario);
  s.setpoint = hover_setpoint(s.setpoint);
  s.controller.nu_hz = nu_hz;
  if (model == PlantModel::kActuator && !s.actuator) s.actuator = Actuator{};
  return scenario_flight(s, model, scenario_law(s, gain_matrix(scenario_lqr(s))));
}

FloquetResult analyze(double nu_hz, MonodromyMethod method, PlantModel model = PlantModel::kFull) {
  FloquetOptions options;  // 200 steps per period, as the scenario
  options.method = method;
  return floquet_analysis(paper_hover(nu_hz, model), options);
}

/// max over i of |a_i - b_i| after sorting both by (|mu| desc, im desc), as
/// floquet_multipliers does; a conjugate pair stays a pair under small perturbations.
double multiplier_difference(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

/// Worst over exponents of min over eigenvalues of |exponent - eigenvalue| / |eigenvalue|.
double worst_relative_match(const Eigen::VectorXcd& exponents, const Eigen::VectorXcd& eigenvalues) {
  double worst = 0.0;
  for (const auto& e : exponents) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& l : eigenvalues) best = std::min(best, std::abs(e - l) / std::abs(l));
    worst = std::max(worst, best);
  }
  return worst;
}

// --- a constant-coefficient linear system: M = exp(A Pi) -----------------------------------

struct LinearSystem {
  static constexpr int kDim = 6;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;
  Matrix a;
  Vector derivative(double /*t*/, const Vector& x) const { return a * x; }
  Matrix jacobian(double /*t*/, const Vector& /*x*/) const { return a; }
};

// exp(M) by scaling and squaring: the Taylor series of M / 2^8 to 20 terms (truncation
// (||M|| / 256)^21 / 21! < 1e-60 for ||M|| ~ 3), squared 8 times. An evaluation of its own,
// independent of the monodromy methods under test.
LinearSystem::Matrix matrix_exponential(const LinearSystem::Matrix& m) {
  constexpr int kSquarings = 8;
  const LinearSystem::Matrix scaled = m / std::ldexp(1.0, kSquarings);
  LinearSystem::Matrix term = LinearSystem::Matrix::Identity(), sum = term;
  for (int k = 1; k <= 20; ++k) {
    term = term * scaled / k;
    sum += term;
  }
  for (int i = 0; i < kSquarings; ++i) sum = sum * sum;
  return sum;
}

LinearSystem linear_system() {
  LinearSystem s;
  // Damped oscillator pair, a real stable mode, an unstable mode, a 2x2 Jordan-like block.
  s.a << -0.3, 2.0, 0.0, 0.0, 0.0, 0.0,
         -2.0, -0.3, 0.5, 0.0, 0.0, 0.0,
          0.0, 0.0, -1.5, 0.0, 0.0, 0.0,
          0.0, 0.0, 0.0, 0.4, 0.0, 0.0,
          0.0, 0.0, 0.0, 0.0, -0.8, 1.0,
          0.0, 0.0, 0.0, 0.0, 0.0, -0.8;
  return s;
}

TEST(LinearSystem, AllThreeMethodsRecoverMatrixExponential) {
  const LinearSystem s = linear_system();
  const PeriodGrid grid{1.0, 200};
  const LinearSystem::Matrix expected = matrix_exponential(s.a * grid.period);
  const LinearSystem::Vector origin = LinearSystem::Vector::Zero();  // the periodic orbit
  const LinearSystem::Vector no_spread = LinearSystem::Vector::Zero();  // p2p of an equilibrium
  // RK4's one-step matrix is the degree-4 Taylor polynomial of exp(hA): per-period error
  // ~ n ||hA||^5 / 120 = 200 (0.005 * 2.1)^5 / 120 ~ 2e-10 at most. Finite differences of a
  // linear map are exact up to rounding (~1e-16 / 1e-4 for the paper's fallback step,
  // ~1e-16 / 1e-5 for central). Measured 8.05e-11 for all three; bound 5e-10.
  constexpr double kTol = 5e-10;
  EXPECT_LT(testing::relative_error(monodromy_variational(s, grid, origin), expected), kTol);
  EXPECT_LT(testing::relative_error(monodromy_central(s, grid, origin), expected), kTol);
  EXPECT_LT(testing::relative_error(monodromy_paper(s, grid, origin, no_spread), expected), kTol);
  // The variational map is exactly the RK4 step matrix to the n-th power (rounding only).
  const LinearSystem::Matrix ha = s.a * grid.step();
  const LinearSystem::Matrix step = LinearSystem::Matrix::Identity() + ha + ha * ha / 2.0 +
                                    ha * ha * ha / 6.0 + ha * ha * ha * ha / 24.0;
  LinearSystem::Matrix power = LinearSystem::Matrix::Identity();
  for (int k = 0; k < grid.steps; ++k) power = step * power;
  EXPECT_LT(testing::relative_error(monodromy_variational(s, grid, origin), power), 1e-13);
  // Multipliers exp(lambda Pi): the unstable mode's RK4 error is n (h 0.4)^5 / 120 ~ 5e-14
  // relative; measured 7.9e-14 in mu, 5.3e-14 in the exponent; bound 5e-13.
  const Eigen::VectorXcd mu = floquet_multipliers(monodromy_variational(s, grid, origin));
  EXPECT_NEAR(std::abs(mu[0]), std::exp(0.4), 5e-13);
  const Eigen::VectorXcd exponents = floquet_exponents(mu, grid.period);
  EXPECT_NEAR(exponents[0].real(), 0.4, 5e-13);
}

TEST(LinearSystem, NewtonFindsTheOriginInOneStep) {
  const LinearSystem s = linear_system();
  const PeriodGrid grid{1.0, 200};
  LinearSystem::Vector start;
  start << 0.5, -0.2, 0.1, 0.3, -0.4, 0.2;
  OrbitOptions o;
  o.warmup_time = 0.0;
  o.min_warmup_periods = 0;
  const auto orbit = newton_orbit(s, grid, start, State::Zero(), o);
  ASSERT_EQ(orbit.status, OrbitStatus::kFound);
  // A linear map's fixed point is one exact Newton step away; the second iterate only
  // checks the residual.
  EXPECT_LE(orbit.iterations, 2);
  EXPECT_LT(orbit.point.cwiseAbs().maxCoeff(), 1e-12);
  // The paper's way cannot converge with the unstable mode (|mu| = e^0.4): it blows up.
  o.max_transient_time = 200.0;
  EXPECT_EQ(transient_orbit(s, grid, start, State::Zero(), o).status, OrbitStatus::kDiverged);
}

/// x' = A x + b sin(w t): the unique periodic solution is Im(c e^{i w t}) with
/// c = (i w I - A)^-1 b, so x_Pi(0) = Im(c) (phase 0 is t = 0).
struct ForcedLinearSystem {
  static constexpr int kDim = 6;
  using Vector = Eigen::Matrix<double, kDim, 1>;
  using Matrix = Eigen::Matrix<double, kDim, kDim>;
  Matrix a;
  Vector b;
  double omega = 0.0;
  Vector derivative(double t, const Vector& x) const { return a * x + b * std::sin(omega * t); }
  Matrix jacobian(double /*t*/, const Vector& /*x*/) const { return a; }
};

TEST(LinearSystem, NewtonFindsTheForcedPeriodicSolution) {
  ForcedLinearSystem s;
  s.a = linear_system().a;
  s.b << 1.0, -0.5, 0.3, 0.2, 0.0, 0.7;
  s.omega = 2.0 * std::numbers::pi * 1.5;
  const PeriodGrid grid{1.0 / 1.5, 200};
  const Eigen::VectorXcd c =
      (std::complex<double>(0.0, s.omega) * Eigen::MatrixXcd::Identity(6, 6) - s.a.cast<std::complex<double>>())
          .partialPivLu()
          .solve(s.b.cast<std::complex<double>>());
  const Eigen::VectorXd expected = c.imag();
  const auto orbit = newton_orbit(s, grid, ForcedLinearSystem::Vector::Zero(), State::Zero(), OrbitOptions{});
  ASSERT_EQ(orbit.status, OrbitStatus::kFound);
  EXPECT_LT(orbit.residual, OrbitOptions{}.tolerance);
  // RK4 with h w = 2 pi / 200 has a relative phase/amplitude error ~(h w)^5 / 120 per step,
  // ~2e-10 over a period; measured 3.8e-11; bound 2e-10.
  EXPECT_LT((orbit.point - expected).cwiseAbs().maxCoeff(), 2e-10);
}

// --- the paper's lander ---------------------------------------------------------------------

TEST(PaperHover, StableAtThreeHertz) {
  const FloquetResult r = analyze(3.0, MonodromyMethod::kVariational);
  ASSERT_TRUE(r.orbit_exists) << to_string(r.status);
  EXPECT_LT(r.residual, OrbitOptions{}.tolerance);  // Newton's stopping test
  ASSERT_EQ(r.multipliers.size(), 6);
  for (const auto& mu : r.multipliers) EXPECT_LT(std::abs(mu), 1.0) << mu;
  EXPECT_TRUE(r.stable);
}

// The paper notes a small static pz error at hover (measured -0.112 m at 3 Hz). Two
// identities of a periodic orbit check the reported offset independently, on one period
// flown from the orbit point with the law's outputs logged: the mean of vz' vanishes, so
// <T cos(delta - theta)> = m g; and <vz> = 0, so the mean of the law's dT_cmd = dT_ref +
// K_pz (pz_ref - pz) - K_vz vz gives <pz> - pz_ref = (dT_ref - <dT_cmd>) / K_pz. The means
// are taken over the 200 step starts of the RK4 orbit, which close the period exactly
// through the RK4 stage averages instead: the gap is O(h^4) of the 3 Hz oscillation,
// measured 2.0e-10 m for the dT identity and 6.3e-10 for the vertical balance (bounds 1e-9,
// 3e-9). The mean pz itself is the library's own (same samples, to rounding).
TEST(PaperHover, PzOffsetSatisfiesTheMeanBalanceOfTheOrbit) {
  const FloquetResult r = analyze(3.0, MonodromyMethod::kVariational);
  ASSERT_TRUE(r.orbit_exists);
  FlightSetup setup = paper_hover(3.0);
  setup.initial_state = State(r.orbit_point);
  setup.options.step = r.period / 200;
  setup.options.t_max = r.period;
  setup.options.stop_at_touchdown = false;
  const FlightRecord f = fly(setup);
  ASSERT_EQ(f.t.size(), 201u);
  double pz = 0.0, dT = 0.0, vertical = 0.0;
  for (std::size_t i = 0; i < 200; ++i) {
    pz += f.x[i][state::kPz];
    dT += f.control[i].thrust_increment;
    vertical += std::cos(f.control[i].delta - f.x[i][state::kTheta]);
  }
  pz /= 200;
  dT /= 200;
  vertical /= 200;
  const double pz_ref = setup.reference.x[state::kPz];
  const double dT_ref = setup.reference.u[input::kThrustIncrement];
  const double k_pz = setup.law.gains(input::kThrustIncrement, state::kPz);
  EXPECT_NEAR(pz - pz_ref, r.hover_pz_offset, 1e-12);
  EXPECT_NEAR((dT_ref - dT) / k_pz, r.hover_pz_offset, 1e-9);
  EXPECT_NEAR(setup.plant.thrust * vertical / setup.plant.weight(), 1.0, 3e-9);
  EXPECT_LT(r.hover_pz_offset, -0.05);  // below the setpoint, by decimetres
  EXPECT_GT(r.hover_pz_offset, -0.2);
}

TEST(PaperHover, CentralAndVariationalMultipliersAgree) {
  const FloquetResult v = analyze(3.0, MonodromyMethod::kVariational);
  const FloquetResult c = analyze(3.0, MonodromyMethod::kCentral);
  const FloquetResult p = analyze(3.0, MonodromyMethod::kPaper);
  ASSERT_TRUE(v.orbit_exists && c.orbit_exists && p.orbit_exists);
  // Central differences with d = 1e-5 (1 + |x|) carry ~1e-10 truncation and ~1e-11
  // rounding error in M; eigenvalues of this well-separated spectrum move alike. Measured
  // 7.3e-11; bound 5e-10.
  EXPECT_LT(multiplier_difference(c.multipliers, v.multipliers), 5e-10);
  // The paper's forward differences with d = 0.1 peak-to-peak are first order in d
  // (q's peak-to-peak is 3.4 rad/s): "to the accuracy its eps allows", measured 1.5e-2.
  EXPECT_LT(multiplier_difference(p.multipliers, v.multipliers), 5e-2);
  EXPECT_TRUE(p.stable);
}

TEST(PaperHover, VariationalMonodromyIsTheJacobianOfTheMap) {
  const FlightSetup setup = paper_hover(3.0);
  const FullClosedLoop loop = full_closed_loop(setup);
  const FloquetResult r = analyze(3.0, MonodromyMethod::kVariational);
  ASSERT_TRUE(r.orbit_exists);
  const PeriodGrid grid{r.period, 200};
  const auto map = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return stroboscopic_map(loop, grid, FullClosedLoop::Vector(x));
  };
  // test_support's central differences (h = 1e-6): error ~1e-10 relative; measured
  // 6.4e-11; bound 5e-10.
  EXPECT_LT(testing::relative_error(r.monodromy, testing::numerical_jacobian(map, r.orbit_point)), 5e-10);
}

TEST(PaperHover, TransientIntegrationReachesTheNewtonOrbit) {
  const FlightSetup setup = paper_hover(3.0);
  const FullClosedLoop loop = full_closed_loop(setup);
  const PeriodGrid grid{1.0 / 3.0, 200};
  OrbitOptions o;
  const auto newton = newton_orbit(loop, grid, setup.reference.x, setup.reference.x, o);
  const auto transient = transient_orbit(loop, grid, setup.reference.x, setup.reference.x, o);
  ASSERT_EQ(newton.status, OrbitStatus::kFound);
  ASSERT_EQ(transient.status, OrbitStatus::kFound);
  // Stopping at a per-period change below 1e-9 with the slowest multiplier 0.967 leaves
  // the iterate ~1e-9 / (1 - 0.967) = 3e-8 from the fixed point; measured 2.9e-8.
  EXPECT_LT((newton.point - transient.point).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_GT(transient.iterations, 100);  // the slow pz mode (-0.1 1/s) takes minutes
}

TEST(PaperHover, NoOrbitIsAStatusNotNumbers) {
  const FloquetResult r = analyze(0.3, MonodromyMethod::kVariational);
  EXPECT_FALSE(r.orbit_exists);
  // Below ~0.37 Hz the oscillation cannot lower the mean vertical thrust enough: the
  // lander climbs away (pz passes the 100 m limit), which is reported as divergence.
  EXPECT_EQ(r.status, OrbitStatus::kDiverged);
  EXPECT_EQ(r.multipliers.size(), 0);
  EXPECT_EQ(r.monodromy.size(), 0);
  EXPECT_FALSE(r.stable);
}

TEST(PaperHover, LowestFrequencyWithAnOrbitIsNearPaperValue) {
  std::vector<double> nu;
  for (int k = 30; k <= 45; ++k) nu.push_back(k / 100.0);  // step 0.01 Hz
  const auto results = floquet_sweep(paper_hover(3.0), nu, FloquetOptions{}, 2);
  ASSERT_EQ(results.size(), nu.size());
  double lowest = std::numeric_limits<double>::quiet_NaN();
  for (const auto& r : results)
    if (r.orbit_exists) {
      lowest = r.nu_hz;
      break;
    }
  ASSERT_FALSE(std::isnan(lowest));
  // The paper's 0.37 Hz (printed to 0.01 Hz): the first grid point with an orbit is 0.37,
  // so the boundary lies in (0.36, 0.37], inside the paper's rounding interval widened by
  // the grid step.
  EXPECT_NEAR(lowest, 0.37, 1e-9);
  // Above the boundary every frequency has a stable orbit (paper Fig. 10).
  for (const auto& r : results) {
    if (r.nu_hz >= lowest) {
      EXPECT_TRUE(r.orbit_exists && r.stable) << r.nu_hz;
    }
  }
}

TEST(PaperHover, ExponentsApproachAveragedEigenvalues) {
  const LqrResult lqr = scenario_lqr(load_scenario(kPaperScenario));
  const FloquetResult high = analyze(10.0, MonodromyMethod::kVariational);
  const FloquetResult low = analyze(3.0, MonodromyMethod::kVariational);
  ASSERT_TRUE(high.orbit_exists && low.orbit_exists);
  // |exponent - eigenvalue| <= 0.05 |eigenvalue| at 10 Hz for each exponent (measured
  // 0.044, against 0.43 at 3 Hz).
  const double at_10 = worst_relative_match(high.exponents, lqr.closed_loop_eigenvalues);
  const double at_3 = worst_relative_match(low.exponents, lqr.closed_loop_eigenvalues);
  EXPECT_LE(at_10, 0.05);
  EXPECT_GT(at_3, at_10);  // the averaging limit: worse at the lower frequency
  // Every eigenvalue is matched too (no two exponents on one eigenvalue).
  EXPECT_LE(worst_relative_match(lqr.closed_loop_eigenvalues, high.exponents), 0.05 / 0.95);
}

TEST(PaperHover, AveragedModelExponentsAreTheEigenvalues) {
  // The averaged loop is autonomous: its "orbit" is the equilibrium and M = exp(A_cl Pi)
  // up to RK4's error (~n (h |lambda|)^5/120 = 200 (0.021)^5 / 120 ~ 7e-9 relative);
  // measured 1.5e-9; bound 5e-9.
  const LqrResult lqr = scenario_lqr(load_scenario(kPaperScenario));
  const FloquetResult r = analyze(3.0, MonodromyMethod::kVariational, PlantModel::kAveraged);
  ASSERT_TRUE(r.orbit_exists);
  EXPECT_LT(worst_relative_match(r.exponents, lqr.closed_loop_eigenvalues), 5e-9);
}

TEST(ActuatorHover, EightStateMonodromyWorks) {
  const FloquetResult v = analyze(3.0, MonodromyMethod::kVariational, PlantModel::kActuator);
  const FloquetResult c = analyze(3.0, MonodromyMethod::kCentral, PlantModel::kActuator);
  ASSERT_TRUE(v.orbit_exists && c.orbit_exists);
  EXPECT_EQ(v.monodromy.rows(), 8);
  EXPECT_EQ(v.multipliers.size(), 8);
  EXPECT_EQ(v.orbit_point.size(), 8);
  // As for the 6-state loop; the actuator's fast poles (wn = 50 rad/s) add tiny
  // multipliers and a stiffer map: measured 1.8e-9; bound 1e-8.
  EXPECT_LT(multiplier_difference(c.multipliers, v.multipliers), 1e-8);
  EXPECT_TRUE(v.stable);
}

}  // namespace
}  // namespace unthrottled
