#include "unthrottled/mission/flight_summary.h"
#include "unthrottled/sim/attitude.h"
#include "unthrottled/sim/units.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace unthrottled {
namespace {
}  // namespace

nlohmann::ordered_json flight_summary(const Scenario& scenario, const FlightSetup& setup,
                                      const FlightRecord& flight) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["model"] = to_string(flight.model);
  j["nu_hz"] = scenario.controller.nu_hz;
  j["step_s"] = scenario.step;
  j["stop_reason"] = to_string(flight.stop_reason);
  const State& last = flight.x.back();
  if (flight.stop_reason == StopReason::kTouchdown) {
    j["touchdown"] = {{"t", flight.t.back()},
                      {"px", last[state::kPx]},
                      {"vx", last[state::kVx]},
                      {"vz", last[state::kVz]},
                      {"theta_deg", last[state::kTheta] * kRadToDeg}};
  } else {
    j["touchdown"] = nullptr;
  }
  nlohmann::ordered_json final_state;
  final_state["t"] = flight.t.back();
  for (int k = 0; k < kStateDim; ++k) final_state[kStateNames[k]] = last[k];
  j["final_state"] = final_state;
  double theta = 0, q = 0, delta = 0;
  for (std::size_t i = 0; i < flight.x.size(); ++i) {
    theta = std::max(theta, std::abs(flight.x[i][state::kTheta]));
    q = std::max(q, std::abs(flight.x[i][state::kQ]));
    delta = std::max(delta, std::abs(flight.control[i].delta));
  }
  j["max_abs_theta_deg"] = theta * kRadToDeg;
  j["max_abs_q_deg_s"] = q * kRadToDeg;
  j["max_abs_delta_deg"] = delta * kRadToDeg;
  j["steps"] = flight.steps;
  nlohmann::ordered_json law;
  std::vector<double> k_delta, k_dT, setpoint;
  for (int k = 0; k < kStateDim; ++k) {
    k_delta.push_back(setup.law.gains(input::kDeltaBar, k));
    k_dT.push_back(setup.law.gains(input::kThrustIncrement, k));
    setpoint.push_back(setup.reference.x[k]);
  }
  law["K_delta"] = k_delta;
  law["K_dT"] = k_dT;
  law["setpoint"] = setpoint;
  law["delta_bar_feedforward"] = setup.reference.u[input::kDeltaBar];
  law["dT_feedforward"] = setup.reference.u[input::kThrustIncrement];
  law["thrust_n"] = setup.law.vehicle.thrust;
  law["delta_max_deg"] = setup.law.vehicle.delta_max * kRadToDeg;
  j["law"] = law;
  return j;
}

nlohmann::ordered_json spatial_flight_summary(const Scenario& scenario,
                                              const spatial::FlightSetup& setup,
                                              const spatial::FlightRecord& flight) {
  namespace st = spatial::state;
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["lander"] = "spatial";
  j["model"] = to_string(flight.model);
  j["oscillation"] = spatial::to_string(setup.law.oscillation);
  j["nu_hz"] = scenario.controller.nu_hz;
  j["step_s"] = scenario.step;
  j["stop_reason"] = to_string(flight.stop_reason);
  const spatial::State& last = flight.x.back();
  const spatial::Error r = spatial::reduced_coordinates(last);
  const Eigen::Vector3d setpoint = setup.reference.r.segment<3>(spatial::error::kPx);
  if (flight.stop_reason == StopReason::kTouchdown) {
    j["touchdown"] = {{"t", flight.t.back()},
                      {"px", last[st::kPx]},
                      {"py", last[st::kPy]},
                      {"vx", last[st::kVx]},
                      {"vy", last[st::kVy]},
                      {"vz", last[st::kVz]},
                      {"tilt_deg", spatial::tilt_angle(last) * kRadToDeg},
                      {"roll_deg", r[spatial::error::kRoll] * kRadToDeg},
                      {"miss_m", (last.head<2>() - setpoint.head<2>()).norm()},
                      {"speed_m_s", last.segment<3>(st::kVx).norm()}};
  } else {
    j["touchdown"] = nullptr;
  }
  nlohmann::ordered_json final_state;
  final_state["t"] = flight.t.back();
  for (int k = 0; k < spatial::kStateDim; ++k) final_state[spatial::kStateNames[k]] = last[k];
  j["final_state"] = final_state;
  double tilt = 0, roll_rate = 0, delta = 0;
  for (std::size_t i = 0; i < flight.x.size(); ++i) {
    tilt = std::max(tilt, spatial::tilt_angle(flight.x[i]));
    roll_rate = std::max(roll_rate, std::abs(flight.x[i][st::kWz]));
    delta = std::max(delta, flight.control[i].delta.norm());
  }
  j["max_tilt_deg"] = tilt * kRadToDeg;
  j["max_abs_roll_rate_deg_s"] = roll_rate * kRadToDeg;
  j["max_abs_delta_deg"] = delta * kRadToDeg;
  j["steps"] = flight.steps;
  nlohmann::ordered_json law;
  const char* rows[] = {"K_delta_bar_1", "K_delta_bar_2", "K_dT", "K_roll_torque"};
  for (int i = 0; i < spatial::kInputDim; ++i) {
    std::vector<double> row(setup.law.gains.row(i).begin(), setup.law.gains.row(i).end());
    law[rows[i]] = row;
  }
  law["reference"] = std::vector<double>(setup.reference.r.begin(), setup.reference.r.end());
  law["feed_forward"] = std::vector<double>(setup.reference.u.begin(), setup.reference.u.end());
  j["law"] = law;
  return j;
}

}  // namespace unthrottled
