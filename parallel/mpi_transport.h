// The few MPI calls the program makes, as a table of C functions in the plugin
// libunthrottled_mpi.so (mpi_transport.cc, the only code linked against libmpi). world.cc
// loads it only when the process was launched as an MPI rank, so a plain run never loads
// libmpi (no start-up cost, no side effects).
#pragma once

extern "C" {

struct UnthrottledMpi {
  int version;  ///< kUnthrottledMpiVersion
  /// MPI_Init_thread (MPI_THREAD_FUNNELED); this rank and the number of ranks.
  void (*init)(int* rank, int* size);
  /// MPI_Finalize unless already finalized.
  void (*finalize)();
  /// MPI_Abort on MPI_COMM_WORLD.
  void (*abort)(int code);
  /// Rank 0's `bytes` bytes at `data` to every rank (bytes < 2^31).
  void (*bcast)(void* data, long long bytes);
  /// The largest `v` over the ranks, on every rank.
  long long (*max)(long long v);
  /// Every rank's `n` values, rank after rank, into `recv` on rank 0 (every rank if
  /// `everyone`).
  void (*gather)(const long long* send, int n, long long* recv, int everyone);
  /// Every rank's `bytes` bytes into `recv` at offsets[r] (counts[r] bytes) on rank 0 (every
  /// rank if `everyone`; counts and offsets needed only where received).
  void (*gatherv)(const char* send, int bytes, char* recv, const int* counts, const int* offsets,
                  int everyone);
  /// The smallest `v` over the ranks, on rank 0.
  double (*min_to_root)(double v);
};

/// The plugin's entry point (dlsym name "unthrottled_mpi").
const UnthrottledMpi* unthrottled_mpi();

}  // extern "C"

namespace unthrottled::parallel {

constexpr int kUnthrottledMpiVersion = 1;

/// The loaded plugin, or nullptr in a plain run (world.cc).
const UnthrottledMpi* mpi_transport();

}  // namespace unthrottled::parallel
