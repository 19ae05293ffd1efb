#include "unthrottled/mission/analysis_json.h"

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace unthrottled {

std::string coordinate_name(Eigen::Index i, PlantModel model) {
  if (i < kStateDim) return kStateNames[i];
  if (model == PlantModel::kActuator) {
    if (i == state::kDeltaAct) return "delta_act";
    if (i == state::kDeltaActRate) return "delta_act_rate";
  } else {
    if (i == state::kIntegralPx) return "xi_px";
    if (i == state::kIntegralPz) return "xi_pz";
  }
  return "x" + std::to_string(i);
}

namespace {

nlohmann::ordered_json named_vector(const Eigen::VectorXd& v, PlantModel model) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (Eigen::Index i = 0; i < v.size(); ++i) j[coordinate_name(i, model)] = v[i];
  return j;
}

}  // namespace

nlohmann::ordered_json floquet_json(const FloquetResult& r) {
  nlohmann::ordered_json j;
  j["nu_hz"] = r.nu_hz;
  j["period_s"] = r.period;
  j["model"] = to_string(r.model);
  j["method"] = to_string(r.method);
  j["orbit_exists"] = r.orbit_exists;
  j["status"] = to_string(r.status);
  j["orbit_search"] = to_string(r.orbit_search);
  j["newton_iterations"] = r.newton_iterations;
  j["periods_integrated"] = r.periods_integrated;
  j["fixed_point_residual"] = r.residual;
  nlohmann::ordered_json multipliers = nlohmann::ordered_json::array();
  nlohmann::ordered_json exponents = nlohmann::ordered_json::array();
  if (r.orbit_exists) {
    j["orbit_point"] = named_vector(r.orbit_point, r.model);
    j["peak_to_peak"] = named_vector(r.peak_to_peak, r.model);
    nlohmann::ordered_json m = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < r.monodromy.rows(); ++i) {
      std::vector<double> row(r.monodromy.cols());
      for (Eigen::Index k = 0; k < r.monodromy.cols(); ++k) row[k] = r.monodromy(i, k);
      m.push_back(row);
    }
    j["monodromy"] = m;
    for (Eigen::Index i = 0; i < r.multipliers.size(); ++i) {
      multipliers.push_back({{"re", r.multipliers[i].real()},
                             {"im", r.multipliers[i].imag()},
                             {"abs", std::abs(r.multipliers[i])}});
      exponents.push_back({{"re", r.exponents[i].real()}, {"im", r.exponents[i].imag()}});
    }
  } else {
    j["orbit_point"] = nullptr;
    j["peak_to_peak"] = nullptr;
    j["monodromy"] = nullptr;
  }
  j["multipliers"] = multipliers;
  j["floquet_exponents"] = exponents;
  j["max_abs_multiplier"] = r.orbit_exists ? nlohmann::ordered_json(r.max_abs_multiplier) : nullptr;
  j["stable"] = r.orbit_exists && r.stable;
  j["hover_pz_offset_m"] = r.orbit_exists ? nlohmann::ordered_json(r.hover_pz_offset) : nullptr;
  return j;
}

namespace {

// The closed-loop eigenvalues (with damping and frequency) and the CARE residual.
void add_eigenvalues(const LqrResult& lqr, nlohmann::ordered_json* j) {
  nlohmann::ordered_json eigenvalues = nlohmann::ordered_json::array();
  for (const auto& ev : lqr.closed_loop_eigenvalues)
    eigenvalues.push_back({{"re", ev.real()},
                           {"im", ev.imag()},
                           {"damping", damping_ratio(ev)},
                           {"frequency", natural_frequency(ev)}});
  (*j)["eigenvalues"] = eigenvalues;
  (*j)["care_residual"] = lqr.care_residual;
}

}  // namespace

nlohmann::ordered_json lqr_json(const LqrResult& lqr) {
  nlohmann::ordered_json j;
  std::vector<double> k_delta, k_dT;
  for (int i = 0; i < kStateDim; ++i) {
    k_delta.push_back(lqr.K(input::kDeltaBar, i));
    k_dT.push_back(lqr.K(input::kThrustIncrement, i));
  }
  j["K_delta"] = k_delta;
  j["K_dT"] = k_dT;
  add_eigenvalues(lqr, &j);
  return j;
}

nlohmann::ordered_json spatial_lqr_json(const spatial::Vehicle& v, const LqrResult& lqr) {
  const spatial::GainMatrix k = spatial::gain_matrix(v, lqr);
  nlohmann::ordered_json j;
  const char* rows[] = {"K_delta_bar_1", "K_delta_bar_2", "K_dT", "K_roll_torque"};
  for (int r = 0; r < spatial::kInputDim; ++r)
    j[rows[r]] = std::vector<double>(k.row(r).begin(), k.row(r).end());
  j["roll"] = v.roll_actuator ? "controlled" : "free";
  add_eigenvalues(lqr, &j);
  return j;
}

namespace {

nlohmann::ordered_json controllability_point_json(const ControllabilityPoint& p) {
  nlohmann::ordered_json j;
  j["label"] = p.label;
  nlohmann::ordered_json s;
  for (int i = 0; i < kExtendedDim; ++i) s[kExtendedNames[i]] = p.s[i];
  j["state"] = s;
  j["thrust_n"] = p.thrust;
  j["kalman_rank"] = p.kalman_rank;
  j["lie_rank"] = p.lie_rank;
  j["kalman_singular_values"] =
      std::vector<double>(p.kalman_singular_values.begin(), p.kalman_singular_values.end());
  j["lie_singular_values"] =
      std::vector<double>(p.lie_singular_values.begin(), p.lie_singular_values.end());
  return j;
}

}  // namespace

nlohmann::ordered_json controllability_json(const Scenario& s, const ControllabilityReport& r) {
  const ControllabilityPoint& hover = r.points.front();
  const bool drops = r.zero_thrust.lie_rank < hover.lie_rank;
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["state_dim"] = r.state_dim;
  j["state"] = std::vector<std::string>(std::begin(kExtendedNames), std::end(kExtendedNames));
  j["input"] = "delta_rate";
  j["units"] = "states m/s, m/s, rad, rad/s, rad; input rad/s";
  j["kalman_rank"] = hover.kalman_rank;
  j["lie_rank"] = hover.lie_rank;
  j["thrust_n"] = s.vehicle.thrust;
  j["thrust_to_weight"] = r.thrust_to_weight;
  j["admissible_thrust_to_weight"] = {{"min", r.min_thrust_to_weight},
                                      {"max", r.max_thrust_to_weight}};
  j["hover_capable"] = r.hover_capable;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& p : r.points) points.push_back(controllability_point_json(p));
  j["points"] = points;
  j["zero_thrust"] = controllability_point_json(r.zero_thrust);
  j["rank_drops_at_zero_thrust"] = drops;
  return j;
}

FloquetSweepSummary summarize_sweep(const std::vector<FloquetResult>& results) {
  FloquetSweepSummary out;
  for (const auto& r : results)
    if (r.orbit_exists && !(r.nu_hz >= out.lowest_nu_with_orbit_hz)) out.lowest_nu_with_orbit_hz = r.nu_hz;
  for (auto it = results.rbegin(); it != results.rend() && it->orbit_exists; ++it)
    out.orbit_for_all_nu_from_hz = it->nu_hz;
  for (const auto& r : results) {
    out.with_orbit += r.orbit_exists;
    out.stable += r.orbit_exists && r.stable;
  }
  return out;
}

nlohmann::ordered_json floquet_sweep_json(const Scenario& s, PlantModel model,
                                          const FloquetOptions& options,
                                          const std::vector<FloquetResult>& results) {
  const FloquetSweepSummary sum = summarize_sweep(results);
  auto number_or_null = [](double v) {
    return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v);
  };
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["model"] = to_string(model);
  j["method"] = to_string(options.method);
  j["steps_per_period"] = options.steps_per_period;
  j["lowest_nu_with_orbit_hz"] = number_or_null(sum.lowest_nu_with_orbit_hz);
  j["orbit_for_all_nu_from_hz"] = number_or_null(sum.orbit_for_all_nu_from_hz);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& r : results) rows.push_back(floquet_json(r));
  j["sweep"] = rows;
  return j;
}

}  // namespace unthrottled
