// A FloquetResult as a parallel::run_items record, so a Floquet sweep's frequencies can be
// analysed on any rank and gathered on rank 0 bit for bit; the sweep's job, CSV and table,
// shared by the planar and the spatial `floquet --sweep`.
#pragma once

#include <string>
#include <string_view>

#include <functional>
#include <optional>
#include <vector>

#include "unthrottled/analysis/floquet.h"
#include "unthrottled/analysis/spatial_floquet.h"
#include "unthrottled/parallel/item_runner.h"

namespace unthrottled {

std::string floquet_record(const FloquetResult& r);
/// The result floquet_record(r) came from (every double identical).
FloquetResult floquet_from_record(std::string_view record);

/// The same for a spatial result: floquet_record of its planar part, then the roll pair.
std::string spatial_floquet_record(const spatial::FloquetResult& r);
spatial::FloquetResult spatial_floquet_from_record(std::string_view record);

/// What identifies a sweep's job (its chunks, when resumed) and how many threads it runs on.
struct SweepJob {
  std::string scenario_file, sweep, model, method, orbit;
  int threads = 0;
};

/// The frequencies nu as parallel::run_items items (threads, MPI ranks): item i is
/// record_at(nu[i]), read back by from_record in frequency order; nullopt off rank 0.
template <class Result>
std::optional<std::vector<Result>> run_sweep(const SweepJob& sweep, const std::vector<double>& nu,
                                             const std::function<std::string(double)>& record_at,
                                             Result (*from_record)(std::string_view)) {
  parallel::ItemJob job;
  job.name = "floquet";
  job.items = static_cast<std::int64_t>(nu.size());
  job.identity = {{"scenario", parallel::file_hash(sweep.scenario_file)}, {"sweep", sweep.sweep},
                  {"model", sweep.model}, {"method", sweep.method}, {"orbit", sweep.orbit}};
  job.run = [&](std::int64_t i) { return record_at(nu[static_cast<std::size_t>(i)]); };
  parallel::RunOptions run;
  run.threads = sweep.threads;
  const std::optional<parallel::Records> records = parallel::run_items(job, run);
  if (!records) return std::nullopt;
  std::vector<Result> results;
  results.reserve(nu.size());
  records->for_each([&](std::int64_t, std::string_view r) { results.push_back(from_record(r)); });
  return results;
}

/// LO:HI:STEP (Hz) -> LO, LO + STEP, ..., HI; throws CliError naming --sweep.
std::vector<double> parse_sweep(const std::string& text);

/// One CSV row per frequency: nu, orbit, status, max |mu|, stable, pz offset, every mu.
std::string sweep_csv(const std::vector<FloquetResult>& results);

/// The sweep's table and summary (lowest nu with an orbit) as `floquet --sweep` prints it.
void print_sweep(const std::string& scenario_name, PlantModel model, MonodromyMethod method,
                 int steps_per_period, const std::vector<FloquetResult>& results, const std::string& out);

}  // namespace unthrottled
