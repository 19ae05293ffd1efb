#include "unthrottled/guidance/guided_window.h"

#include <stdexcept>

#include "unthrottled/guidance/guided_run.h"

namespace unthrottled {

CampaignSetup window_campaign_setup(CampaignSetup setup, const TouchdownCriteria& criteria) {
  if (!setup.law.motor) throw std::invalid_argument("landing window: the law has no motor");
  setup.dispersions = without_spreads(setup.dispersions);
  setup.dispersions.touchdown = criteria;
  return setup;
}

RunDraw window_cell_draw(const CampaignSetup& setup, const WindowGrid& grid, int cell) {
  RunRandom random(0, static_cast<std::uint64_t>(cell));  // no spread: the draws are nominal
  RunDraw draw = draw_run(setup, &random);
  draw.motor = MotorDispersion{};
  draw.motor.thrust_scale = grid.thrust_scale(cell);
  draw.motor.ignition_delay = grid.ignition_error(cell);
  return draw;
}

WindowCell fly_guided_window_cell(const CampaignSetup& setup,
                                  const std::shared_ptr<const GuidancePlan>& plan,
                                  RunLaw law, const WindowGrid& grid, int cell) {
  if (law == RunLaw::kOpenLoop)
    throw std::invalid_argument("fly_guided_window_cell: the open-loop law has no guidance");
  const RunDraw draw = window_cell_draw(setup, grid, cell);
  RunRandom random(0, static_cast<std::uint64_t>(cell));  // sensor noise: zero spreads times its draws
  RunOutcome o;
  if (law == RunLaw::kGuided) {
    InFlightGuidance guidance(plan, setup.law, setup.options.step,
                              setup.dispersions.touchdown.speed_max);
    o = fly_drawn(setup, cell, draw, &random, &guidance);
  } else {
    o = fly_oracle_drawn(setup, *plan, cell, draw, &random, *oracle_knowledge(law)).outcome;
  }
  WindowCell c;
  c.cell = cell;
  c.ignition_error = grid.ignition_error(cell);
  c.thrust_scale = grid.thrust_scale(cell);
  c.stop_reason = o.flight.stop_reason;
  c.stop_time = o.flight.stop_time;
  c.final_state = o.flight.final_state;
  c.position_error = o.position_error;
  c.speed = o.speed;
  c.tilt = o.tilt;
  c.landed = o.success;
  return c;
}

}  // namespace unthrottled
