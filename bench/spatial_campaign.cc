// The spatial Monte Carlo beside the planar one: N dispersed landings of the paper vehicle
// (spatial: made axisymmetric, Jz = 3.75e-3 kg m^2) from (-2, [py], 2) m onto the origin at
// 0.3 m/s with the hover LQR of the paper landing's weights, on T threads, wall time and
// success each. The spatial campaign's spreads are the planar campaign's on every axis
// (campaign/spatial_monte_carlo.h `matched`); `--roll` adds an initial roll rate of 10 deg/s
// and a roll-torque disturbance of 1e-4 N m (1-sigma), `--py` starts out of the plane,
// `--actuator` flies the truth behind the dispersed actuator (50 rad/s, 0.7; one per axis),
// `--in-plane` keeps the spatial spreads to the x-z plane (y, tilt x, wx, gimbal 1 zero).
//   build/bench/spatial_campaign [--runs 10000] [--threads 2] [--seed 1] [--roll] [--py 1]
//                                [--actuator] [--in-plane]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/campaign/spatial_monte_carlo.h"
#include "unthrottled/controller/lqr.h"
#include "unthrottled/controller/spatial_lqr.h"
#include "unthrottled/sim/spatial_dynamics.h"
#include "unthrottled/sim/units.h"

namespace u = unthrottled;

namespace {

struct Options {
  int runs = 10000, threads = 2;
  unsigned long long seed = 1;
  bool roll = false, actuator = false, in_plane = false;
  double py = 0.0;
};

constexpr double kDescent = -0.3;  // m/s, the setpoint's vz

u::CampaignSetup planar_campaign(const Options& o) {
  const u::Vehicle v = u::paper_vehicle();
  const u::State q = (u::State() << 1, 1, 1, 100, 1, 0.1).finished();
  u::CampaignSetup c;
  c.vehicle = v;
  c.law = u::make_oscillatory_law(v, u::gain_matrix(u::hover_lqr(v, q, u::Input(10, 1))), 3.0,
                                  u::ThrustFactorModel::kPaper);
  u::State setpoint = u::State::Zero();
  setpoint[u::state::kVz] = kDescent;
  c.reference = u::hover_reference(v, setpoint);
  c.initial_state << -2.0, 2.0, 0.0, 0.0, 0.0, 0.0;
  c.options.t_max = 20.0;
  if (o.actuator) {
    c.actuator = u::Actuator{50.0, 0.7};
    c.dispersions.model = u::DispersedModel::kActuator;
  }
  return c;
}

u::spatial::CampaignSetup spatial_campaign(const Options& o, const u::Dispersions& planar) {
  namespace s = u::spatial;
  const s::Vehicle v = s::axisymmetric(u::paper_vehicle(), 0.00375);
  s::Error q;
  q << 1, 1, 1, 1, 1, 100, 1, 1, 1, 0.1, 0.1, 0.1;
  s::CampaignSetup c;
  c.vehicle = v;
  c.law = s::make_law(v, s::gain_matrix(v, s::hover_lqr(v, q, s::Input(10, 10, 1, 1))), 3.0,
                      u::ThrustFactorModel::kPaper, s::Oscillation::kInnerAxis);
  c.reference = s::hover_reference(v, Eigen::Vector3d::Zero());
  c.reference.r[s::error::kVx + 2] = kDescent;
  c.initial_state = s::upright_at_rest(Eigen::Vector3d(-2.0, o.py, 2.0));
  c.options.t_max = 20.0;
  c.dispersions = s::matched(planar);
  if (o.roll) {
    c.dispersions.rate[2] = 10.0 * u::kDeg;
    c.dispersions.roll_torque = 1e-4;
  }
  if (o.actuator) c.actuator = u::Actuator{50.0, 0.7};
  if (o.in_plane) {  // the y channel: py, vy, the tilt about x, wx, gimbal 1, wind y
    s::Dispersions& d = c.dispersions;
    d.position[1] = d.velocity[1] = d.attitude[0] = d.rate[0] = d.misalignment[0] = d.wind_force[1] = 0.0;
    d.sensor_noise.position[1] = d.sensor_noise.velocity[1] = 0.0;
    d.sensor_noise.attitude[0] = d.sensor_noise.rate[0] = 0.0;
  }
  return c;
}

template <class Run>
void report(const char* name, const Options& o, Run&& run) {
  const auto start = std::chrono::steady_clock::now();
  const u::CampaignSummary s = run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%-8s %d runs, %d threads: %.2f s wall; success %.2f %% (%d touchdowns, %d diverged); "
              "position p95 %.4f m, speed p95 %.4f m/s, max tilt %.2f deg\n",
              name, o.runs, o.threads, wall, 100.0 * s.success_rate, s.touchdowns, s.diverged,
              s.position_error_p[1], s.speed_p[1], s.max_tilt * u::kRadToDeg);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s: needs a value\n", a.c_str()); std::exit(2); }
      return std::string(argv[++i]);
    };
    if (a == "--runs") o.runs = std::stoi(value());
    else if (a == "--threads") o.threads = std::stoi(value());
    else if (a == "--seed") o.seed = std::stoull(value());
    else if (a == "--roll") o.roll = true;
    else if (a == "--py") o.py = std::stod(value());
    else if (a == "--actuator") o.actuator = true;
    else if (a == "--in-plane") o.in_plane = true;
    else { std::fprintf(stderr, "unknown argument %s\n", a.c_str()); return 2; }
  }
  const u::CampaignSetup planar = planar_campaign(o);
  report("planar", o, [&] { return u::summarize(u::run_campaign(planar, o.seed, o.runs, o.threads)); });
  const u::spatial::CampaignSetup spatial = spatial_campaign(o, planar.dispersions);
  report("spatial", o, [&] {
    return u::summarize(u::spatial::run_campaign(spatial, o.seed, o.runs, o.threads));
  });
  return 0;
}
