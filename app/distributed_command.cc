#include "app/distributed_command.h"

#include <cstdio>
#include <exception>

#include "app/errors.h"
#include "parallel/chunk_store.h"
#include "parallel/world.h"

namespace unthrottled {
namespace {

[[noreturn]] void abort_with(const char* what, const char* kind, int code) {
  std::fprintf(stderr, "unthrottled: rank %d of %d: %s%s (ending the job)\n", parallel::world_rank(),
               parallel::world_size(), kind, what);
  parallel::abort_job(code);
}

}  // namespace

void run_distributed(const std::function<void()>& body) {
  parallel::init_world();
  try {
    body();
  } catch (const parallel::JobError& e) {
    if (parallel::is_root()) throw CliError(e.what(), e.exit_code());
    parallel::exit_rank(e.exit_code());  // rank 0 reports it
  } catch (const CliError& e) {
    if (!parallel::distributed()) throw;
    abort_with(e.what(), "", e.exit_code());
  } catch (const std::exception& e) {
    if (!parallel::distributed()) throw;
    abort_with(e.what(), "internal error: ", 1);
  }
}

}  // namespace unthrottled
