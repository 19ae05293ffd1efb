// Runs "items 0..n-1, one record each" across MPI ranks and, within a rank, threads: the
// engine of every campaign (Monte Carlo landings, Floquet sweep frequencies, landing-window
// grid cells, the tuner's Monte Carlo objective). Records come back in item order, so the
// output is the same bytes for any rank and thread count as long as a record depends only
// on its item index. Results are committed in chunks (optionally to disk, resumable),
// SIGINT/SIGTERM/SIGUSR1 stop after the chunks in flight when the program asks for it,
// rank 0 shows progress. The job spans the MPI ranks once the program has called
// parallel::init_world (world.h); otherwise it runs on this process alone.
//
// Use (every rank runs the same code; see app/distributed_command.h for the error side):
//
//   parallel::ItemJob job;
//   job.name = "window";                        // the command, for messages and the manifest
//   job.items = cells;
//   job.identity = {{"scenario", parallel::file_hash(path)}, {"grid", grid_text}};
//   job.run = [&](std::int64_t i) { return encode(cell(i)); };   // thread-safe, pure in i
//   parallel::RunOptions run;
//   run.threads = o.threads;
//   run.checkpoint_dir = dir;  run.resume = o.resume;  run.progress = o.progress;
//   std::optional<parallel::Records> records = parallel::run_items(job, run);
//   if (!records) return;                       // not rank 0: rank 0 writes everything
//   records->for_each([&](std::int64_t i, std::string_view r) { ...decode, write... });
//   records->discard();                         // after the output files are renamed in place
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "unthrottled/parallel/chunk_store.h"

namespace unthrottled::parallel {

struct ItemJob {
  std::string name;  ///< the command ("montecarlo"); in messages and the manifest
  std::int64_t items = 0;
  /// What identifies the campaign besides its name and item count (scenario hash, seed,
  /// options as text). Every rank must give the same; a resume refuses a directory whose
  /// manifest differs in any field.
  std::vector<std::pair<std::string, std::string>> identity;
  /// Item i's record (any bytes, e.g. parallel::RecordWriter). Called concurrently from
  /// worker threads; must depend only on i. An exception fails the whole job cleanly.
  std::function<std::string(std::int64_t item)> run;
};

struct RunOptions {
  int threads = 0;               ///< per rank; 0: the CPUs this rank may run on
  std::int64_t chunk_items = 0;  ///< items per chunk; 0: items / 100 within [1, 1000]
  /// Commit chunks to DIR/chunks (resumable) instead of memory.
  std::string checkpoint_dir;
  /// With checkpoint_dir: handle SIGINT/SIGTERM/SIGUSR1 during the job (the previous
  /// handlers come back afterwards) and stop after the chunks in flight are committed.
  /// Signal handlers belong to the whole process: only a program sets this (the CLI does).
  bool stop_on_signals = false;
  bool resume = false;     ///< continue the campaign in checkpoint_dir (if there is one)
  bool progress = false;   ///< progress line on rank 0 even when stderr is not a terminal
  bool all_ranks = false;  ///< every rank gets the records (for a collective objective)
};

/// The cost of a run (rank 0), for the progress line and benchmarks.
struct RunStats {
  int ranks = 1;
  int threads = 1;
  std::int64_t computed_items = 0;   ///< in this run (not counting resumed chunks)
  std::int64_t resumed_items = 0;
  double seconds = 0.0;              ///< wall time of run_items
  double communication_seconds = 0.0;  ///< least time any rank spent in MPI calls
  double commit_seconds = 0.0;       ///< rank 0 writing chunks
};

/// The records of a finished job, in item order (chunks read back one at a time).
class Records {
 public:
  explicit Records(std::shared_ptr<ChunkStore> store, RunStats stats)
      : store_(std::move(store)), stats_(stats) {}
  std::int64_t size() const { return store_->identity().items; }
  /// f(item, record) for every item in order.
  void for_each(const std::function<void(std::int64_t item, std::string_view record)>& f) const;
  /// All records (small jobs; for_each streams large ones).
  std::vector<std::string> to_vector() const;
  const RunStats& stats() const { return stats_; }
  /// Removes the chunk files: call once the final output files are in place.
  void discard() const { store_->discard(); }

 private:
  std::shared_ptr<ChunkStore> store_;
  RunStats stats_;
};

/// Runs `job` on every rank (collective: all ranks call it with the same job and options).
/// Returns the records on rank 0 (on every rank with all_ranks), std::nullopt elsewhere.
/// Throws JobError, on every rank alike, when an item threw (its rank, item and message),
/// when the resume directory holds another campaign, when a chunk cannot be written, when
/// ranks disagree on the job, and when a stop signal arrived (exit code 128 + signal; the
/// committed chunks stay for --resume).
std::optional<Records> run_items(const ItemJob& job, const RunOptions& options);

/// The chunk size used for `items` when RunOptions::chunk_items is 0.
std::int64_t default_chunk_items(std::int64_t items);

}  // namespace unthrottled::parallel
