// Running a command as one rank of an MPI job (mpirun, srun) or plainly: errors every rank
// knows (parallel::JobError) are reported once, by rank 0; an error only one rank hit is
// printed with its rank and ends the whole job (MPI_Abort), so a failing rank never
// leaves the others waiting.
#pragma once

#include <functional>

namespace unthrottled {

/// Runs `body` (a command that uses parallel::run_items) on this rank. In a plain run it
/// just calls body: CliError reaches the CLI as usual.
void run_distributed(const std::function<void()>& body);

}  // namespace unthrottled
