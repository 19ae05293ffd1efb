#include <gtest/gtest.h>
#include <cstdio>
#include "analysis/floquet.h"
#include "app/scenario.h"
#include "app/setup.h"
using namespace unthrottled;
TEST(Explore, Print) {
  Scenario s = load_scenario(std::string(UNTHROTTLED_SOURCE_DIR) + "/scenarios/paper_landing.yaml");
  s.setpoint = hover_setpoint(s.setpoint);
  const LqrResult lqr = scenario_lqr(s);
  std::cout << lqr.closed_loop_eigenvalues.transpose() << "\n";
  for (double nu : {0.3, 0.33, 0.35, 0.36, 0.37, 0.38, 0.4, 0.5, 1.0, 3.0, 10.0}) {
    s.controller.nu_hz = nu;
    FlightSetup f = scenario_flight(s, PlantModel::kFull, scenario_law(s, gain_matrix(lqr)));
    for (auto m : {MonodromyMethod::kVariational, MonodromyMethod::kCentral, MonodromyMethod::kPaper}) {
      FloquetOptions o; o.method = m;
      FloquetResult r = floquet_analysis(f, o);
      printf("nu %.3f %s %s it %d res %.2e maxmu %.6f pz %.3e\n", nu, to_string(m), to_string(r.status), r.newton_iterations, r.residual, r.max_abs_multiplier, r.hover_pz_offset);
      if (r.orbit_exists) { std::cout << r.multipliers.transpose() << "\n" << r.exponents.transpose() << "\n p2p " << r.peak_to_peak.transpose() << "\n"; }
    }
  }
}
