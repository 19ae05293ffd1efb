// The landing window (campaign/landing_window.h) flown with in-flight guidance, and by the
// oracle that plans each cell for its own truth motor: the campaign's loop (a sampled-data
// law held over each RK4 step) with every spread zero (nominal vehicle, ideal gimbal, no
// sensor noise or delay) and the cell's motor errors as the run's motor draw: its thrust
// scale and its ignition delay (truth ignition minus the commanded, planned one).
#pragma once

#include <memory>

#include "unthrottled/campaign/landing_window.h"
#include "unthrottled/campaign/monte_carlo.h"
#include "unthrottled/guidance/guided_run.h"
#include "unthrottled/guidance/in_flight_guidance.h"

namespace unthrottled {

/// `setup` with every spread zero and the window's touchdown criteria: what every guided
/// or oracle cell flies (setup.tracking must be the pre-flight plan's, setup.law.motor the
/// nominal motor lit at the planned ignition).
CampaignSetup window_campaign_setup(CampaignSetup setup, const TouchdownCriteria& criteria);

/// The nominal draw of `setup` (window_campaign_setup's) with the motor's thrust scaled
/// and its ignition delayed by cell `cell`'s errors.
RunDraw window_cell_draw(const CampaignSetup& setup, const WindowGrid& grid, int cell);

/// Cell `cell` of `grid`, guided by `plan` in flight (RunLaw::kGuided) or planned once for
/// the cell's truth motor by an oracle (fly_oracle_drawn; the oracle laws). The result
/// depends only on the arguments. std::invalid_argument for RunLaw::kOpenLoop (the window's
/// open-loop laws fly campaign/landing_window.h's cells).
WindowCell fly_guided_window_cell(const CampaignSetup& setup,
                                  const std::shared_ptr<const GuidancePlan>& plan, RunLaw law,
                                  const WindowGrid& grid, int cell);

}  // namespace unthrottled
