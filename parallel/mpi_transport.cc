// libunthrottled_mpi.so: parallel/mpi_transport.h over Open MPI's (or any MPI's) C API.
// The PMPI_ names, not MPI_: Ipopt's sequential MUMPS (libdmumps_seq), already in the
// program, exports stub MPI_Init, MPI_Comm_rank and MPI_Finalize that would otherwise win.
#include "unthrottled/parallel/mpi_transport.h"

#include <mpi.h>

namespace {

void init(int* rank, int* size) {
  int provided = 0;
  PMPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // Errors end the job (the default handler on MPI_COMM_WORLD is MPI_ERRORS_ARE_FATAL).
  PMPI_Comm_rank(MPI_COMM_WORLD, rank);
  PMPI_Comm_size(MPI_COMM_WORLD, size);
}

void finalize() {
  int finalized = 0;
  PMPI_Finalized(&finalized);
  if (!finalized) PMPI_Finalize();
}

void abort_job(int code) { PMPI_Abort(MPI_COMM_WORLD, code); }

void bcast(void* data, long long bytes) {
  PMPI_Bcast(data, static_cast<int>(bytes), MPI_BYTE, 0, MPI_COMM_WORLD);
}

long long max(long long v) {
  long long out = v;
  PMPI_Allreduce(&v, &out, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

void gather(const long long* send, int n, long long* recv, int everyone) {
  if (everyone)
    PMPI_Allgather(send, n, MPI_LONG_LONG, recv, n, MPI_LONG_LONG, MPI_COMM_WORLD);
  else
    PMPI_Gather(send, n, MPI_LONG_LONG, recv, n, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
}

void gatherv(const char* send, int bytes, char* recv, const int* counts, const int* offsets,
             int everyone) {
  if (everyone)
    PMPI_Allgatherv(send, bytes, MPI_BYTE, recv, counts, offsets, MPI_BYTE, MPI_COMM_WORLD);
  else
    PMPI_Gatherv(send, bytes, MPI_BYTE, recv, counts, offsets, MPI_BYTE, 0, MPI_COMM_WORLD);
}

double min_to_root(double v) {
  double out = v;
  PMPI_Reduce(&v, &out, 1, MPI_DOUBLE, MPI_MIN, 0, MPI_COMM_WORLD);
  return out;
}

const UnthrottledMpi kTable = {unthrottled::parallel::kUnthrottledMpiVersion,
                               init, finalize, abort_job, bcast, max, gather, gatherv,
                               min_to_root};

}  // namespace

extern "C" __attribute__((visibility("default"))) const UnthrottledMpi* unthrottled_mpi() {
  return &kTable;
}
