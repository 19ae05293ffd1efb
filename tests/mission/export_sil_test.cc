// Software in the loop: the C that `unthrottled export` writes, compiled by the system C
// compiler at test time into a shared object, flies the simulator's plant in place of the
// C++ law (controller/sampled_loop.h, fly_with_computer) through the export's C ABI.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#include "test_support.h"
#include "unthrottled/controller/sampled_loop.h"
#include "unthrottled/mission/c_export.h"
#include "unthrottled/mission/plan_run.h"
#include "unthrottled/scenario/scenario.h"
#include "unthrottled/sim/thrust_factor.h"

namespace unthrottled {
namespace {

// The C ABI of unthrottled_law.h for ut_real = Real.
template <class Real>
struct CLawState {
  Real xi[2];
};
template <class Real>
struct CLawCommand {
  Real delta, delta_bar, thrust_increment, amplitude;
  int delta_limited, thrust_increment_saturated;
};

const char* const kCFlags = "-std=c99 -Wall -Wextra -Werror -pedantic";

int shell(const std::string& command) { return std::system(command.c_str()); }

void write_export(const CExport& e, const std::string& dir) {
  std::ofstream(dir + "/" + kCExportHeader) << e.header;
  std::ofstream(dir + "/" + kCExportSource) << e.source;
  std::ofstream(dir + "/main.c") << e.example;
  std::ofstream(dir + "/README.md") << e.readme;
}

// The export compiled into DIR/law.so and opened; its functions by name.
template <class Real>
class CompiledLaw {
 public:
  CompiledLaw(const CExport& e, const std::string& dir) {
    write_export(e, dir);
    const std::string so = dir + "/law.so";
    const std::string cmd = std::string("cc ") + kCFlags + " -O2 -fPIC -shared -o " + so + " " +
                            dir + "/" + kCExportSource + " -lm";
    if (shell(cmd) != 0) throw std::runtime_error("failed: " + cmd);
    handle_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) throw std::runtime_error(dlerror());
    init = symbol<void (*)(CLawState<Real>*)>("ut_law_init");
    step = symbol<void (*)(CLawState<Real>*, Real, const Real*, CLawCommand<Real>*)>("ut_law_step");
    amplitude = symbol<Real (*)(Real, Real)>("ut_oscillation_amplitude");
  }
  ~CompiledLaw() { dlclose(handle_); }
  CompiledLaw(const CompiledLaw&) = delete;
  CompiledLaw& operator=(const CompiledLaw&) = delete;

  void (*init)(CLawState<Real>*) = nullptr;
  void (*step)(CLawState<Real>*, Real, const Real*, CLawCommand<Real>*) = nullptr;
  Real (*amplitude)(Real, Real) = nullptr;

 private:
  template <class F>
  F symbol(const char* name) {
    void* f = dlsym(handle_, name);
    if (!f) throw std::runtime_error(std::string("no symbol ") + name);
    return reinterpret_cast<F>(f);
  }
  void* handle_ = nullptr;
};

// The compiled law as the flight computer of a sampled flight.
template <class Real>
class CComputer final : public FlightComputer {
 public:
  explicit CComputer(const CompiledLaw<Real>& law) : law_(law) { law_.init(&state_); }
  GimbalCommand step(double t, const State& y) override {
    Real yr[kStateDim];
    for (int i = 0; i < kStateDim; ++i) yr[i] = static_cast<Real>(y[i]);
    CLawCommand<Real> c{};
    law_.step(&state_, static_cast<Real>(t), yr, &c);
    GimbalCommand out;
    out.delta = c.delta;
    out.delta_bar = c.delta_bar;
    out.thrust_increment = c.thrust_increment;
    out.amplitude = c.amplitude;
    out.delta_limited = c.delta_limited != 0;
    out.thrust_increment_saturated = c.thrust_increment_saturated != 0;
    return out;
  }

 private:
  const CompiledLaw<Real>& law_;
  CLawState<Real> state_{};
};

// The export setup of a scenario tracking its own plan.
FlightSetup planned_setup(const Scenario& s) {
  const PlanRun run = plan_scenario(s);
  EXPECT_TRUE(run.solved());
  return export_flight_setup(s, planned_reference(s, run));
}

// `setup` flown by its export in `precision`, compiled and loaded for the flight.
template <class Real>
FlightRecord fly_export(const FlightSetup& setup, const std::string& name) {
  testing::TempDir dir;
  const CPrecision p = sizeof(Real) == sizeof(float) ? CPrecision::kFloat : CPrecision::kDouble;
  const CompiledLaw<Real> law(export_c_law(setup, setup.sampling.rate_hz, name, p), dir.path().string());
  CComputer<Real> computer(law);
  return fly_with_computer(setup, &computer);
}

// max over the flight of |x_c - x_cpp| (the same sample times required).
double max_deviation(const FlightRecord& a, const FlightRecord& b) {
  EXPECT_EQ(a.t.size(), b.t.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.t.size(), b.t.size()); ++i)
    worst = std::max(worst, (a.x[i] - b.x[i]).cwiseAbs().maxCoeff());
  return worst;
}

struct SilCase {
  const char* scenario;
};

class ExportSil : public ::testing::TestWithParam<SilCase> {};

// Double: the C repeats the C++ law operation for operation, so the flights may differ only
// by the order of a few sums (Eigen's dot products); measured max deviation ~1e-15 m.
TEST_P(ExportSil, DoubleExportFliesThePlanAsTheCppLawTo1e12) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/" + GetParam().scenario);
  const FlightSetup setup = planned_setup(s);
  const FlightRecord cpp = fly(setup);
  const FlightRecord c = fly_export<double>(setup, s.name);
  ASSERT_EQ(cpp.stop_reason, StopReason::kTouchdown);
  EXPECT_EQ(c.stop_reason, StopReason::kTouchdown);
  const double deviation = max_deviation(c, cpp);
  std::printf("[ SIL double ] %s: max |x_C - x_C++| = %.3g over %zu samples\n", s.name.c_str(),
              deviation, c.t.size());
  EXPECT_LE(deviation, 1e-12);
}

// Float: single-precision tables and arithmetic; the landing criteria of the task.
TEST_P(ExportSil, FloatExportLandsWithin10CmBelow1MetrePerSecond) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/" + GetParam().scenario);
  const FlightSetup setup = planned_setup(s);
  const FlightRecord c = fly_export<float>(setup, s.name);
  const FlightRecord cpp = fly(setup);
  ASSERT_EQ(c.stop_reason, StopReason::kTouchdown);
  const State& xf = c.x.back();
  const double miss = std::abs(xf[state::kPx] - s.setpoint[state::kPx]);
  const double speed = std::hypot(xf[state::kVx], xf[state::kVz]);
  std::printf("[ SIL float ] %s: touchdown px miss %.4f m, speed %.4f m/s; max |x_C - x_C++| = %.3g\n",
              s.name.c_str(), miss, speed, max_deviation(c, cpp));
  EXPECT_LT(miss, 0.1);
  EXPECT_LT(speed, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Landings, ExportSil,
                         ::testing::Values(SilCase{"paper_landing.yaml"}, SilCase{"solid_landing.yaml"}),
                         [](const auto& info) {
                           std::string n = info.param.scenario;
                           return n.substr(0, n.find('.'));
                         });

// Integral action: the C integrates xi as LawComputer does (forward Euler, conditional).
TEST(ExportSilIntegral, DoubleExportHoldsTheHoverWithIntegralActionAsTheCppLaw) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/hover_integral.yaml");
  const FlightSetup setup = export_flight_setup(s, std::nullopt);
  ASSERT_TRUE(setup.integral);
  const FlightRecord c = fly_export<double>(setup, s.name);
  const FlightRecord cpp = fly(setup);
  EXPECT_LE(max_deviation(c, cpp), 1e-12);
  // The integrators remove the static pz offset: the hover ends near pz = 1 (t_max 40 s).
  EXPECT_NEAR(cpp.x.back()[state::kPz], 1.0, 0.01);
}

// A(dT) of the C (acos of the paper factor's inverse) against sim/thrust_factor.h, with the
// pitch-swing gain g != 1 of paper_landing_guided.yaml, over [dT_min, 0].
TEST(ExportSilAmplitude, CAmplitudeEqualsCppInverseOfThrustFactor) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/paper_landing_guided.yaml");
  const FlightSetup setup = export_flight_setup(s, std::nullopt);
  ASSERT_NE(setup.law.thrust_factor_model.amplitude_gain, 1.0);
  testing::TempDir dir_d("double"), dir_f("float");
  const CompiledLaw<double> law_d(export_c_law(setup, 100.0, s.name, CPrecision::kDouble), dir_d.path().string());
  const CompiledLaw<float> law_f(export_c_law(setup, 100.0, s.name, CPrecision::kFloat), dir_f.path().string());
  const double T = setup.law.vehicle.thrust, dT_min = law_thrust_increment_min(setup.law);
  for (int i = 0; i <= 200; ++i) {
    const double dT = dT_min * i / 200.0;
    const double a = oscillation_amplitude(dT, T, setup.law.thrust_factor_model);
    EXPECT_NEAR(law_d.amplitude(dT, T), a, 1e-15) << dT;
    // float: acosf near A = 0 has slope 1/sqrt(1 - c^2) ~ 1/A, so 1e-7 relative in c
    // becomes ~4e-4 rad at the smallest A; measured max 3e-4 rad.
    EXPECT_NEAR(law_f.amplitude(static_cast<float>(dT), static_cast<float>(T)), a, 5e-4) << dT;
    // and a(A(dT)) = 1 + dT/T: the C's A inverts the factor (an independent check of both)
    EXPECT_NEAR(thrust_factor(law_d.amplitude(dT, T), setup.law.thrust_factor_model), 1.0 + dT / T, 1e-13);
  }
}

// The example main.c builds with the strict flags and runs.
TEST(ExportSilExample, ExampleMainCompilesStrictlyAndRuns) {
  const Scenario s = load_scenario(testing::kSource + "/scenarios/solid_landing.yaml");
  const FlightSetup setup = planned_setup(s);
  for (CPrecision p : {CPrecision::kDouble, CPrecision::kFloat}) {
    testing::TempDir dir;
    write_export(export_c_law(setup, setup.sampling.rate_hz, s.name, p), dir.path().string());
    const std::string exe = dir.path().string() + "/example";
    ASSERT_EQ(shell(std::string("cc ") + kCFlags + " -o " + exe + " " + dir.path().string() + "/main.c " +
                    dir.path().string() + "/" + kCExportSource + " -lm"),
              0);
    EXPECT_EQ(shell(exe + " > " + dir.path().string() + "/out.txt"), 0);
    EXPECT_NE(testing::read_file(dir.path().string() + "/out.txt").find("delta ="), std::string::npos);
  }
}

}  // namespace
}  // namespace unthrottled
