// The MPI world of one run of the program. The same binary runs plainly (one process, no
// MPI call at all) or as one rank of a job started by mpirun or srun. MPI starts only when
// the program asks for it (init_world, which the CLI calls); a library user who never
// calls it runs every campaign on one process. Rank 0 is the root: it alone prints and
// writes files.
#pragma once

#include <string>

namespace unthrottled::parallel {

/// True when a launcher (mpirun, srun) started this process as an MPI rank: one of
/// OMPI_COMM_WORLD_SIZE, PMIX_RANK, PMI_RANK or PMI_SIZE is set. UNTHROTTLED_MPI=0 or 1
/// overrides the detection.
bool launched_as_rank();

/// Initializes MPI once (MPI_THREAD_FUNNELED: only the main thread communicates) when
/// launched as a rank, and registers MPI_Finalize at exit; does nothing in a plain run.
/// Throws JobError (exit code 1) when launched as a rank and the MPI plugin does not load.
void init_world();

/// This process's rank (0 in a plain run) and the number of ranks (1 in a plain run).
int world_rank();
int world_size();
inline bool is_root() { return world_rank() == 0; }
/// True when MPI is initialized with more than one rank.
inline bool distributed() { return world_size() > 1; }

/// Kills the whole job with exit code `code` (MPI_Abort), after flushing stdout and stderr;
/// in a plain run std::exit(code).
[[noreturn]] void abort_job(int code);

/// Ends this rank quietly with `code` (MPI_Finalize through exit handlers, then exit).
[[noreturn]] void exit_rank(int code);

}  // namespace unthrottled::parallel
