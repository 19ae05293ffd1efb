#include "unthrottled/mission/spatial_analysis_json.h"

#include <iterator>
#include <string>

#include "unthrottled/mission/analysis_json.h"

namespace unthrottled {
namespace {

nlohmann::ordered_json complex_list(const Eigen::VectorXcd& v) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    list.push_back({{"re", v[i].real()}, {"im", v[i].imag()}, {"abs", std::abs(v[i])}});
  return list;
}

nlohmann::ordered_json state_named(const Eigen::VectorXd& v) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (Eigen::Index i = 0; i < v.size(); ++i) j[spatial::state_coordinate_name(i)] = v[i];
  return j;
}

std::vector<std::string> names(const std::vector<int>& coordinates) {
  std::vector<std::string> out;
  for (int i : coordinates) out.push_back(spatial::kExtendedNames[i]);
  return out;
}

nlohmann::ordered_json point_json(const spatial::ControllabilityPoint& p) {
  nlohmann::ordered_json j;
  j["label"] = p.label;
  nlohmann::ordered_json s;
  for (int i = 0; i < spatial::kExtendedDim; ++i) s[spatial::kExtendedNames[i]] = p.s[i];
  j["state"] = s;
  j["thrust_n"] = p.thrust;
  j["kalman_rank"] = p.kalman_rank;
  j["lie_rank"] = p.lie_rank;
  j["kalman_unreached"] = names(p.kalman_unreached);
  j["lie_unreached"] = names(p.lie_unreached);
  j["kalman_singular_values"] =
      std::vector<double>(p.kalman_singular_values.begin(), p.kalman_singular_values.end());
  j["lie_singular_values"] = std::vector<double>(p.lie_singular_values.begin(), p.lie_singular_values.end());
  return j;
}

}  // namespace

nlohmann::ordered_json spatial_floquet_json(const spatial::FloquetResult& r) {
  nlohmann::ordered_json j = floquet_json(r);
  if (r.orbit_exists) {
    j["orbit_point"] = state_named(r.orbit_point);
    j["peak_to_peak"] = state_named(r.peak_to_peak);
    std::vector<std::string> chart;
    for (Eigen::Index i = 0; i < r.monodromy.rows(); ++i) chart.push_back(spatial::chart_coordinate_name(i));
    j["monodromy_coordinates"] = chart;
  }
  j["multipliers_of"] = r.neutral_multipliers > 0 ? "the controlled coordinates (all but roll and roll rate)"
                                                  : "every chart coordinate";
  j["neutral_multipliers"] = complex_list(r.neutral);
  return j;
}

std::vector<FloquetResult> planar_parts(const std::vector<spatial::FloquetResult>& results) {
  return std::vector<FloquetResult>(results.begin(), results.end());
}

nlohmann::ordered_json spatial_floquet_sweep_json(const Scenario& s, PlantModel model, int steps_per_period,
                                                  const std::vector<spatial::FloquetResult>& results) {
  FloquetOptions options;
  options.method = MonodromyMethod::kCentral;
  options.steps_per_period = steps_per_period;
  nlohmann::ordered_json j = floquet_sweep_json(s, model, options, planar_parts(results));
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& r : results) rows.push_back(spatial_floquet_json(r));
  j["sweep"] = rows;
  return j;
}

nlohmann::ordered_json spatial_controllability_json(const Scenario& s,
                                                    const spatial::ControllabilityReport& r) {
  const spatial::ControllabilityPoint& hover = r.points.front();
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["state_dim"] = r.state_dim;
  j["state"] = std::vector<std::string>(std::begin(spatial::kExtendedNames), std::end(spatial::kExtendedNames));
  j["input"] = r.roll_actuator ? std::vector<std::string>{"delta_1_rate", "delta_2_rate", "roll_torque"}
                               : std::vector<std::string>{"delta_1_rate", "delta_2_rate"};
  j["units"] = "states m/s (v), 1 (quaternion vector part), rad/s (w), rad (delta); inputs rad/s, N m";
  j["roll"] = r.roll_actuator ? "controlled" : "free";
  j["axisymmetric"] = r.axisymmetric;
  j["lie_brackets"] = spatial::lie_bracket_labels(r.roll_actuator);
  j["kalman_rank"] = hover.kalman_rank;
  j["lie_rank"] = hover.lie_rank;
  j["kalman_unreached"] = names(hover.kalman_unreached);
  j["lie_unreached"] = names(hover.lie_unreached);
  j["thrust_n"] = s.spatial->vehicle.thrust;
  j["thrust_to_weight"] = r.thrust_to_weight;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : r.points) points.push_back(point_json(p));
  j["points"] = points;
  j["zero_thrust"] = point_json(r.zero_thrust);
  j["rank_drops_at_zero_thrust"] = r.zero_thrust.lie_rank < hover.lie_rank;
  return j;
}

}  // namespace unthrottled
