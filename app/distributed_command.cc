#include "app/distributed_command.h"

#include <cctype>
#include <cstdio>
#include <exception>

#include "app/errors.h"
#include "unthrottled/scenario/input_error.h"
#include "unthrottled/parallel/chunk_store.h"
#include "unthrottled/parallel/world.h"

namespace unthrottled {
namespace {

[[noreturn]] void abort_with(const char* what, const char* kind, int code) {
  std::fprintf(stderr, "unthrottled: rank %d of %d: %s%s (ending the job)\n", parallel::world_rank(),
               parallel::world_size(), kind, what);
  parallel::abort_job(code);
}

std::string lowercase(std::string word) {
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word;
}

}  // namespace

void run_distributed(const std::function<void()>& body) {
  try {
    parallel::init_world();
    body();
  } catch (const parallel::JobError& e) {
    if (parallel::is_root()) throw CliError(e.what(), e.exit_code());
    parallel::exit_rank(e.exit_code());  // rank 0 reports it
  } catch (const CliError& e) {
    if (!parallel::distributed()) throw;
    abort_with(e.what(), "", e.exit_code());
  } catch (const InputError& e) {
    if (!parallel::distributed()) throw;
    abort_with(e.what(), "", 2);
  } catch (const std::exception& e) {
    if (!parallel::distributed()) throw;
    abort_with(e.what(), "internal error: ", 1);
  }
}

void add_campaign_flags(CLI::App* cmd, CampaignFlags* flags, const std::string& items) {
  cmd->add_option("--threads", flags->threads,
                  "Worker threads per rank (0: all cores); results do not depend on it");
  cmd->add_option("--resume", flags->resume,
                  "Continue the interrupted campaign whose output directory is DIR");
  cmd->add_option("--chunk", flags->chunk,
                  items + " per committed chunk (0: " + lowercase(items) + " / 100 within [1, 1000])");
  cmd->add_flag("--progress", flags->progress,
                "Progress lines on stderr even when it is not a terminal");
}

std::string campaign_directory(const CampaignFlags& flags, const std::string& out,
                               const std::string& fallback) {
  if (flags.threads < 0) throw CliError("--threads: must be >= 0 (0: all cores)");
  if (flags.chunk < 0) throw CliError("--chunk: must be >= 0 (0: items / 100 within [1, 1000])");
  if (!flags.resume.empty() && !out.empty() && out != flags.resume)
    throw CliError("--resume " + flags.resume +
                   ": the campaign's output directory; --out must be the same or left out");
  return !flags.resume.empty() ? flags.resume : out.empty() ? fallback : out;
}

parallel::ItemJob with_file_identity(parallel::ItemJob items, const std::string& scenario_file,
                                     const std::string& motor_file) {
  std::vector<std::pair<std::string, std::string>> files = {{"scenario", parallel::file_hash(scenario_file)}};
  if (!motor_file.empty()) files.emplace_back("motor", parallel::file_hash(motor_file));
  items.identity.insert(items.identity.begin(), files.begin(), files.end());
  return items;
}

parallel::RunOptions campaign_run_options(const CampaignFlags& flags, const std::string& dir) {
  parallel::RunOptions run;
  run.threads = flags.threads;
  run.chunk_items = flags.chunk;
  run.checkpoint_dir = dir;
  run.resume = !flags.resume.empty();
  run.progress = flags.progress;
  run.stop_on_signals = true;  // the program asks: a stopped campaign resumes
  return run;
}

}  // namespace unthrottled
