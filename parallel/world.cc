#include "parallel/world.h"

#include <mpi.h>
#include <sched.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <thread>

// LeakSanitizer's switches, present only in sanitizer builds (weak: null otherwise).
extern "C" void __lsan_disable() __attribute__((weak));
extern "C" void __lsan_enable() __attribute__((weak));

namespace unthrottled::parallel {
namespace {

// Open MPI keeps (and, unloading its plugins, loses track of) allocations made in
// MPI_Init and MPI_Finalize; a sanitizer build should not report them as our leaks.
struct MpiAllocationsNotLeaks {
  MpiAllocationsNotLeaks() {
    if (__lsan_disable) __lsan_disable();
  }
  ~MpiAllocationsNotLeaks() {
    if (__lsan_enable) __lsan_enable();
  }
};

bool g_initialized = false;
int g_rank = 0;
int g_size = 1;

void finalize_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized) return;
  MpiAllocationsNotLeaks ignore;
  MPI_Finalize();
}

}  // namespace

bool launched_as_rank() {
  if (const char* forced = std::getenv("UNTHROTTLED_MPI")) return std::strcmp(forced, "0") != 0;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

void init_world() {
  if (g_initialized || !launched_as_rank()) return;
  int provided = 0;
  {
    MpiAllocationsNotLeaks ignore;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  // Errors end the job (the default handler on MPI_COMM_WORLD is MPI_ERRORS_ARE_FATAL).
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_initialized = true;
  std::atexit(finalize_at_exit);
}

int world_rank() { return g_rank; }
int world_size() { return g_size; }

int usable_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void abort_job(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (g_initialized) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void exit_rank(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::exit(code);
}

}  // namespace unthrottled::parallel
