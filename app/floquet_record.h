// A FloquetResult as a parallel::run_items record, so a Floquet sweep's frequencies can be
// analysed on any rank and gathered on rank 0 bit for bit.
#pragma once

#include <string>
#include <string_view>

#include <vector>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/analysis/spatial_floquet.h"

namespace unthrottled {

std::string floquet_record(const FloquetResult& r);
/// The result floquet_record(r) came from (every double identical).
FloquetResult floquet_from_record(std::string_view record);

/// The same for a spatial result: floquet_record of its planar part, then the roll pair.
std::string spatial_floquet_record(const spatial::FloquetResult& r);
spatial::FloquetResult spatial_floquet_from_record(std::string_view record);

/// LO:HI:STEP (Hz) -> LO, LO + STEP, ..., HI; throws CliError naming --sweep.
std::vector<double> parse_sweep(const std::string& text);

/// One CSV row per frequency: nu, orbit, status, max |mu|, stable, pz offset, every mu.
std::string sweep_csv(const std::vector<FloquetResult>& results);

/// The sweep's table and summary (lowest nu with an orbit) as `floquet --sweep` prints it.
void print_sweep(const std::string& scenario_name, PlantModel model, MonodromyMethod method,
                 int steps_per_period, const std::vector<FloquetResult>& results, const std::string& out);

}  // namespace unthrottled
