#include "app/flight_report.h"

#include "app/output.h"
#include "unthrottled/mission/flight_summary.h"
#include "unthrottled/sim/attitude.h"

namespace unthrottled {
namespace {

void append(std::string* out, double value) {
  *out += number_text(value);
}
}  // namespace

std::string trajectory_csv(const FlightRecord& flight) {
  std::string out = "t,px,pz,vx,vz,theta,q,delta,delta_bar,dT,A\n";
  out.reserve(out.size() + flight.t.size() * 12 * 20);
  for (std::size_t i = 0; i < flight.t.size(); ++i) {
    append(&out, flight.t[i]);
    for (int k = 0; k < kStateDim; ++k) {
      out += ',';
      append(&out, flight.x[i][k]);
    }
    const ControlSample& c = flight.control[i];
    for (double v : {c.delta, c.delta_bar, c.thrust_increment, c.amplitude}) {
      out += ',';
      append(&out, v);
    }
    out += '\n';
  }
  return out;
}

void write_flight(const std::string& dir, const Scenario& scenario, const FlightSetup& setup,
                  const FlightRecord& flight) {
  const std::string csv = trajectory_csv(flight);
  const std::string summary = json_text(flight_summary(scenario, setup, flight));
  make_directories(dir);
  write_file_atomic(dir + "/trajectory.csv", csv);
  write_file_atomic(dir + "/summary.json", summary);
}

std::string spatial_trajectory_csv(const spatial::FlightRecord& flight) {
  std::string out = "t";
  for (const char* name : spatial::kStateNames) out += std::string(",") + name;
  out += ",tilt,roll,delta_1,delta_2,delta_bar_1,delta_bar_2,dT,A,roll_torque\n";
  out.reserve(out.size() + flight.t.size() * 25 * 20);
  for (std::size_t i = 0; i < flight.t.size(); ++i) {
    append(&out, flight.t[i]);
    for (int k = 0; k < spatial::kStateDim; ++k) {
      out += ',';
      append(&out, flight.x[i][k]);
    }
    const spatial::ControlSample& c = flight.control[i];
    const spatial::Error r = spatial::reduced_coordinates(flight.x[i]);
    for (double v : {spatial::tilt_angle(flight.x[i]), r[spatial::error::kRoll], c.delta[0], c.delta[1],
                     c.delta_bar[0], c.delta_bar[1], c.thrust_increment, c.amplitude, c.roll_torque}) {
      out += ',';
      append(&out, v);
    }
    out += '\n';
  }
  return out;
}

void write_spatial_flight(const std::string& dir, const Scenario& scenario,
                          const spatial::FlightSetup& setup, const spatial::FlightRecord& flight,
                          const nlohmann::ordered_json* guidance) {
  const std::string csv = spatial_trajectory_csv(flight);
  nlohmann::ordered_json fields = spatial_flight_summary(scenario, setup, flight);
  if (guidance) fields["guidance"] = *guidance;
  const std::string summary = json_text(fields);
  make_directories(dir);
  write_file_atomic(dir + "/trajectory.csv", csv);
  write_file_atomic(dir + "/summary.json", summary);
}

}  // namespace unthrottled
