#include "unthrottled/mission/tune_objectives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/mission/number_text.h"
#include "unthrottled/parallel/item_runner.h"
#include "unthrottled/parallel/record.h"
#include "unthrottled/scenario/scenario_dispersions.h"
#include "unthrottled/scenario/setup.h"

namespace unthrottled {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

int tuner_steps_per_period(const Scenario& s) {
  return std::max(8, static_cast<int>(std::lround(s.period() / s.step)));
}

double floquet_objective(const Scenario& base, double nu_hz, bool rate) {
  Scenario s = base;
  s.controller.nu_hz = nu_hz;
  s.setpoint = hover_setpoint(s.setpoint);
  FloquetOptions options;
  options.steps_per_period = tuner_steps_per_period(base);
  const PlantModel model = s.actuator ? PlantModel::kActuator : PlantModel::kFull;
  const FloquetResult r =
      floquet_analysis(scenario_flight(s, model, scenario_law(s, gain_matrix(scenario_lqr(s)))), options);
  if (!r.orbit_exists) return kInf;
  return rate ? r.exponents.real().maxCoeff() : r.max_abs_multiplier;
}

double landing_objective(const Scenario& base, double nu_hz, int runs, std::uint64_t seed,
                         int threads) {
  Scenario s = base;
  s.controller.nu_hz = nu_hz;
  s.step = s.period() / tuner_steps_per_period(base);
  const CampaignSetup setup = scenario_campaign(s, gain_matrix(scenario_lqr(s)));
  parallel::ItemJob job;
  job.name = "tune";
  job.items = runs;
  job.identity = {{"nu_hz", number_text(nu_hz)}, {"seed", std::to_string(seed)}};
  job.run = [&](std::int64_t i) {
    const RunOutcome o = fly_run(setup, seed, static_cast<int>(i));
    parallel::RecordWriter w;
    w.i64(static_cast<int>(o.flight.stop_reason)).f64(o.position_error).f64(o.speed);
    w.f64(o.flight.max_tilt).boolean(o.success);
    return w.bytes();  // a copy: GCC 12 misreads the move of this short string (-Warray-bounds)
  };
  parallel::RunOptions run;
  run.threads = threads;
  run.all_ranks = true;  // every rank's optimizer needs the value
  CampaignTally tally;
  parallel::run_items(job, run)->for_each([&](std::int64_t, std::string_view record) {
    parallel::RecordReader r(record);
    const auto stop = static_cast<StopReason>(r.i64());
    const double position_error = r.f64(), speed = r.f64(), max_tilt = r.f64();
    tally.add(stop, position_error, speed, max_tilt, r.boolean());
  });
  const CampaignSummary c = tally.summary();
  if (c.touchdowns < c.runs) return kInf;  // a run that does not land is not a candidate
  return c.position_error_p[1];
}

}  // namespace unthrottled
