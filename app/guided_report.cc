#include "app/guided_report.h"

#include <algorithm>
#include <cmath>

#include "app/output.h"
#include "unthrottled/campaign/monte_carlo.h"

namespace unthrottled {

std::string replans_csv(const std::vector<ReplanRecord>& replans) {
  std::string out =
      "t,t_active,status,applied,iterations,solve_ms,horizon_s,touchdown_time_s,thrust_scale,"
      "thrust_scale_sigma,force_x_n,force_z_n\n";
  for (const ReplanRecord& r : replans) {
    out += number_text(r.t) + "," + number_text(r.t_active) + "," + to_string(r.status) + "," +
           (r.applied ? "1" : "0") + "," + std::to_string(r.iterations) + "," +
           number_text(r.solve_ms) + "," + number_text(r.horizon) + "," +
           number_text(r.touchdown_time) + "," + number_text(r.estimate.thrust_scale) + "," +
           number_text(r.estimate.thrust_scale_sigma) + "," + number_text(r.estimate.force[0]) +
           "," + number_text(r.estimate.force[1]) + "\n";
  }
  return out;
}

std::string guided_trajectory_csv(const std::vector<DispersedSample>& trace, const OscillatoryLaw& law) {
  std::string out = "t,px,pz,vx,vz,theta,q,delta_bar,A,delta\n";
  for (const DispersedSample& s : trace) {
    out += number_text(s.t);
    for (int k = 0; k < kStateDim; ++k) out += "," + number_text(s.x[k]);
    const double delta =
        gimbal_angle(law, s.command.amplitude, oscillation_phase_sin(law, s.t), s.command.delta_bar);
    out += "," + number_text(s.command.delta_bar) + "," + number_text(s.command.amplitude) + "," +
           number_text(delta) + "\n";
  }
  return out;
}

nlohmann::ordered_json replans_json(const std::vector<ReplanRecord>& replans) {
  std::vector<double> iterations, solve_ms;
  int failures = 0, applied = 0;
  for (const ReplanRecord& r : replans) {
    iterations.push_back(r.iterations);
    solve_ms.push_back(r.solve_ms);
    failures += r.status != PlanStatus::kSolved;
    applied += r.applied;
  }
  auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json j;
  j["replans"] = replans.size();
  j["replan_failures"] = failures;
  j["applied"] = applied;
  j["iterations"] = {{"p50", number(percentile(iterations, 50))},
                     {"p95", number(percentile(iterations, 95))},
                     {"max", number(iterations.empty() ? NAN : *std::max_element(iterations.begin(), iterations.end()))}};
  j["solve_ms"] = {{"p50", number(percentile(solve_ms, 50))},
                   {"p95", number(percentile(solve_ms, 95))},
                   {"p99", number(percentile(solve_ms, 99))}};
  return j;
}

}  // namespace unthrottled
