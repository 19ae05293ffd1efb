// The numbers behind the paper's Fig. 2-4 and 8, as the program writes them
// (`thrust-factor`, `floquet --perturbed`), against analytic values:
//   - the period mean of cos(A sin wt) (eq. 22) is J0(A) (std::cyl_bessel_j), and its
//     rectangle rule over N samples is exactly J0 + 2 sum_{N | 2m} J_2m (aliasing);
//   - (1 + cos A)/2 (eq. 25) differs from J0 by the series A^4/192 - A^6/3840 + O(A^8), and
//     by less than 1 % relative over the feasible amplitudes 0..delta_max;
//   - eq. (23) is exact at tau = 0, +-pi/2, +-pi and within the Fourier bound elsewhere;
//   - the perturbed orbits start eps |x_i| away and shrink by max |mu| per period.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "unthrottled/scenario/csv_table.h"
#include "test_support.h"

namespace unthrottled {
namespace {

namespace fs = std::filesystem;
using testing::run_unthrottled;

using testing::kDeg;
const char* kNames[] = {"px", "pz", "vx", "vz", "theta", "q"};

class PaperFigures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("unthrottled_paper_figures_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CsvTable run_csv(const std::string& args, const std::string& file) {
    const std::string path = (dir_ / file).string();
    const auto r = run_unthrottled(args + " --out '" + path + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read_csv(path);
  }

  fs::path dir_;
};

TEST_F(PaperFigures, MeanThrustFactorIsBesselJ0AndTheApproximationWithinOnePercent) {
  const CsvTable t = run_csv("thrust-factor scenarios/paper_landing.yaml", "tf.csv");
  ASSERT_EQ(t.rows(), 121u);  // 0..30 deg by 0.25 deg
  EXPECT_EQ(t.column("A_deg").back(), 30.0);  // the range ends on delta_max
  // Table 1: T = 1.03 m g with m = 3 kg, g = 9.81 m/s^2.
  const double thrust = 1.03 * 3.0 * 9.81;
  double worst = 0.0;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double a = t.column("A_rad")[i];
    EXPECT_NEAR(a, t.column("A_deg")[i] * kDeg, 1e-15);
    const double j0 = std::cyl_bessel_j(0.0, a);
    // 64 samples alias only J_64 (< 1e-80 here): the mean is J0 to rounding (measured 5.6e-16).
    EXPECT_NEAR(t.column("a_integral")[i], j0, 1e-15) << a;
    EXPECT_NEAR(t.column("a_bessel")[i], j0, 1e-15) << a;
    const double paper = t.column("a_paper")[i];
    EXPECT_NEAR(paper, 0.5 * (1.0 + std::cos(a)), 1e-15);
    // Taylor: (1 + cos A)/2 - J0(A) = A^4/192 - A^6/3840 + A^8/177960 - ...; the A^8 term
    // is 3.2e-8 at 30 deg, so the two-term series holds to 2 A^8/177960, plus the rounding
    // of a difference of two numbers near 1 (a few 1e-16).
    const double series = std::pow(a, 4) / 192.0 - std::pow(a, 6) / 3840.0;
    EXPECT_NEAR(t.column("relative_error")[i] * j0, series, 2.0 * std::pow(a, 8) / 177960.0 + 1e-15) << a;
    EXPECT_NEAR(t.column("relative_error")[i], (paper - j0) / j0, 1e-15);
    worst = std::max(worst, std::abs(t.column("relative_error")[i]));
    EXPECT_NEAR(t.column("thrust_mean_integral_n")[i], thrust * j0, 1e-12);
    EXPECT_NEAR(t.column("thrust_mean_paper_n")[i], thrust * paper, 1e-12);
    EXPECT_NEAR(t.column("dT_paper_n")[i], -thrust * (1.0 - std::cos(a)) / 2.0, 1e-12);  // eq. (25)
  }
  EXPECT_LT(worst, 0.01);  // "under 1 % for all feasible TVC angles"
  // The largest error is at A = 30 deg: 4.14e-4 (the series gives 3.86e-4 / J0 = 4.14e-4).
  EXPECT_NEAR(worst, (std::pow(30 * kDeg, 4) / 192.0 - std::pow(30 * kDeg, 6) / 3840.0) /
                         std::cyl_bessel_j(0.0, 30 * kDeg),
              2e-6);
}

TEST_F(PaperFigures, RectangleRuleMeanAliasesTheEvenBesselHarmonics) {
  // cos(A sin tau) = J0(A) + 2 sum_m J_2m(A) cos(2 m tau); N equally spaced samples keep
  // the harmonics with N | 2m. N = 4: J0 + 2 J4 + 2 J8 + ...; N = 2: 1 (tau = 0, pi).
  const CsvTable four = run_csv("thrust-factor scenarios/paper_landing.yaml --max-deg 90 --step-deg 5 --samples 4", "n4.csv");
  const CsvTable two = run_csv("thrust-factor scenarios/paper_landing.yaml --max-deg 90 --step-deg 5 --samples 2", "n2.csv");
  ASSERT_EQ(four.rows(), 19u);
  for (std::size_t i = 0; i < four.rows(); ++i) {
    const double a = four.column("A_rad")[i];
    double expected = std::cyl_bessel_j(0.0, a);
    for (int m = 4; m <= 40; m += 4) expected += 2.0 * std::cyl_bessel_j(m, a);
    EXPECT_NEAR(four.column("a_integral")[i], expected, 1e-15) << a;  // measured <= 2.2e-16
    EXPECT_NEAR(two.column("a_integral")[i], 1.0, 1e-16) << a;
  }
}

TEST_F(PaperFigures, WaveformApproximationsAreExactAtTheNodesAndWithinTheFourierBound) {
  const CsvTable w = run_csv("thrust-factor scenarios/paper_landing.yaml --waveform --points 361", "w.csv");
  ASSERT_EQ(w.rows(), 361u);
  const double amp = 30 * kDeg;  // delta_max
  // |cos(A sin tau) - a - b cos 2 tau| <= |J0 - a| + |2 J2 - b| + 2 sum_{m >= 2} |J_2m|.
  double bound = std::abs(std::cyl_bessel_j(0.0, amp) - 0.5 * (1 + std::cos(amp))) +
                 std::abs(2 * std::cyl_bessel_j(2.0, amp) - 0.5 * (1 - std::cos(amp)));
  for (int m = 2; m <= 20; ++m) bound += 2 * std::abs(std::cyl_bessel_j(2.0 * m, amp));
  // sin(A sin tau) = 2 sum_m J_(2m+1)(A) sin((2m+1) tau); eq. (24) takes sin A for 2 J1.
  double sin_bound = std::abs(2 * std::cyl_bessel_j(1.0, amp) - std::sin(amp));
  for (int m = 1; m <= 20; ++m) sin_bound += 2 * std::abs(std::cyl_bessel_j(2.0 * m + 1, amp));
  double worst_cos = 0.0, worst_sin = 0.0, mean_approx = 0.0;
  for (std::size_t i = 0; i < w.rows(); ++i) {
    const double tau = w.column("tau")[i];
    EXPECT_NEAR(tau, -std::numbers::pi + 2 * std::numbers::pi * i / 360.0, 1e-15);
    EXPECT_NEAR(w.column("cos_exact")[i], std::cos(amp * std::sin(tau)), 1e-15);
    EXPECT_NEAR(w.column("sin_exact")[i], std::sin(amp * std::sin(tau)), 1e-15);
    const double cos_error = std::abs(w.column("cos_approx")[i] - w.column("cos_exact")[i]);
    const double sin_error = std::abs(w.column("sin_approx")[i] - w.column("sin_exact")[i]);
    worst_cos = std::max(worst_cos, cos_error);
    worst_sin = std::max(worst_sin, sin_error);
    if (i % 90 == 0) {  // tau = -pi, -pi/2, 0, pi/2, pi: both approximations interpolate
      EXPECT_NEAR(cos_error, 0.0, 1e-15) << tau;
      EXPECT_NEAR(sin_error, 0.0, 1e-15) << tau;
    }
    if (i < 360) mean_approx += w.column("cos_approx")[i] / 360.0;
  }
  EXPECT_LE(worst_cos, bound);
  EXPECT_GT(worst_cos, 0.9 * bound);  // measured: 0.998 of the bound (the bound is tight)
  EXPECT_LE(worst_sin, sin_bound);
  EXPECT_GT(worst_sin, 0.5 * sin_bound);  // measured: 0.77 of the bound
  EXPECT_NEAR(mean_approx, 0.5 * (1 + std::cos(amp)), 1e-15);  // eq. (25): the mean is a(A)
}

TEST_F(PaperFigures, PerturbedOrbitsShrinkByTheLargestMultiplierPerPeriod) {
  const std::string csv = (dir_ / "perturbed.csv").string();
  const auto paper = run_unthrottled("floquet scenarios/paper_landing.yaml --method paper --json --perturbed '" +
                                     csv + "' --periods 40");
  ASSERT_EQ(paper.exit_code, 0) << paper.output;
  // The exact Jacobian of the one-period map: a second method, free of the finite eps.
  const auto exact = run_unthrottled("floquet scenarios/paper_landing.yaml --method variational --json");
  ASSERT_EQ(exact.exit_code, 0) << exact.output;
  const auto j = nlohmann::json::parse(paper.output);
  const double mu_max = nlohmann::json::parse(exact.output)["max_abs_multiplier"].get<double>();
  const double period = j["period_s"].get<double>();
  EXPECT_NEAR(period, 1.0 / 3.0, 1e-15);
  const CsvTable t = read_csv(csv);
  const int steps = 200, periods = 40;
  ASSERT_EQ(t.rows(), 7u * (steps * periods + 1));
  auto state_at = [&](int orbit, int step) {
    const std::size_t row = static_cast<std::size_t>(orbit) * (steps * periods + 1) + step;
    EXPECT_EQ(t.column("orbit")[row], orbit);
    EXPECT_NEAR(t.column("t")[row], step * period / steps, 1e-12);
    std::array<double, 6> x;
    for (int c = 0; c < 6; ++c) x[c] = t.column(kNames[c])[row];
    return x;
  };
  const auto x0 = state_at(0, 0);
  auto distance = [&](const std::array<double, 6>& x) {
    double d = 0.0;
    for (int c = 0; c < 6; ++c) d += (x[c] - x0[c]) * (x[c] - x0[c]);
    return std::sqrt(d);
  };
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(x0[c], j["orbit_point"][kNames[c]].get<double>(), 1e-15);
  // The orbit itself returns to its point every period (fixed-point residual 5e-14).
  for (int k = 1; k <= periods; ++k) EXPECT_LT(distance(state_at(0, k * steps)), 1e-11) << k;
  for (int i = 1; i <= 6; ++i) {
    // Start: x_Pi(0) + 0.1 |x_i| e_i, the paper's eps with the orbit's peak-to-peak.
    const auto start = state_at(i, 0);
    const double d = 0.1 * j["peak_to_peak"][kNames[i - 1]].get<double>();
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(start[c] - x0[c], c == i - 1 ? d : 0.0, 1e-15) << i;
    // Late ratio: the second multiplier (0.733) has died out by (0.733/0.967)^39 = 2e-5;
    // measured |ratio - max |mu|| <= 1.0e-6 (px; the others <= 3e-8). Between periods 19
    // and 20 the px orbit is still 0.05 off: the test needs the late periods.
    const double ratio = distance(state_at(i, periods * steps)) / distance(state_at(i, (periods - 1) * steps));
    EXPECT_NEAR(ratio, mu_max, 1e-5) << kNames[i - 1];
  }
}

}  // namespace
}  // namespace unthrottled
