// Running a command as one rank of an MPI job (mpirun, srun) or plainly: errors every rank
// knows (parallel::JobError) are reported once, by rank 0; an error only one rank hit is
// printed with its rank and ends the whole job (MPI_Abort), so a failing rank never
// leaves the others waiting.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>

#include "unthrottled/parallel/item_runner.h"

namespace unthrottled {

/// Runs `body` (a command that uses parallel::run_items) on this rank. In a plain run it
/// just calls body: CliError reaches the CLI as usual.
void run_distributed(const std::function<void()>& body);

/// The flags every campaign command (montecarlo, window) takes for parallel::run_items.
struct CampaignFlags {
  int threads = 0;          ///< per rank; 0: all the rank's cores
  std::int64_t chunk = 0;   ///< items per committed chunk; 0: items / 100 within [1, 1000]
  std::string resume;       ///< output directory of the campaign to continue
  bool progress = false;
};

/// Adds --threads, --resume, --chunk and --progress to `cmd`; `items` names the work items
/// in the help texts ("Runs", "Cells").
void add_campaign_flags(CLI::App* cmd, CampaignFlags* flags, const std::string& items);

/// The campaign's output directory: --resume's, else `out`, else `fallback`. Throws CliError
/// for negative --threads or --chunk and for --out naming another folder than --resume.
std::string campaign_directory(const CampaignFlags& flags, const std::string& out,
                               const std::string& fallback);

/// `items` with the hashes of the files the campaign read (the scenario, its motor file)
/// first in its identity: a resume refuses a directory whose files changed.
parallel::ItemJob with_file_identity(parallel::ItemJob items, const std::string& scenario_file,
                                     const std::string& motor_file);

/// run_items options committing chunks to `dir` (resuming there with --resume).
parallel::RunOptions campaign_run_options(const CampaignFlags& flags, const std::string& dir);

}  // namespace unthrottled
