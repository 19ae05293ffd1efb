#include "unthrottled/parallel/world.h"

#include <dlfcn.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "unthrottled/parallel/chunk_store.h"
#include "unthrottled/parallel/mpi_transport.h"

// LeakSanitizer's switches, present only in sanitizer builds (weak: null otherwise).
extern "C" void __lsan_disable() __attribute__((weak));
extern "C" void __lsan_enable() __attribute__((weak));

namespace unthrottled::parallel {
namespace {

const UnthrottledMpi* g_mpi = nullptr;
int g_rank = 0;
int g_size = 1;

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

void finalize_at_exit() {
  MpiAllocationsNotLeaks ignore;
  g_mpi->finalize();
}

std::string executable_dir() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return ".";
  const std::string exe(path, static_cast<std::size_t>(n));
  return exe.substr(0, exe.rfind('/'));
}

// libunthrottled_mpi.so: $UNTHROTTLED_MPI_PLUGIN, else beside the executable, else where
// the build put it, else where it is installed. RTLD_GLOBAL: Open MPI's own plugins look up
// libmpi's symbols. Throws JobError (exit 1) naming every place tried.
const UnthrottledMpi* load_plugin() {
  std::string tried;
  const char* from_env = std::getenv("UNTHROTTLED_MPI_PLUGIN");
  const std::string candidates[4] = {from_env ? from_env : "",
                                     executable_dir() + "/libunthrottled_mpi.so",
                                     UNTHROTTLED_MPI_PLUGIN_PATH, UNTHROTTLED_MPI_PLUGIN_INSTALLED};
  for (const std::string& path : candidates) {
    if (path.empty()) continue;
    if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
      using Entry = const UnthrottledMpi* (*)();
      auto entry = reinterpret_cast<Entry>(dlsym(handle, "unthrottled_mpi"));
      const UnthrottledMpi* table = entry ? entry() : nullptr;
      if (table && table->version == kUnthrottledMpiVersion) return table;
      tried += "\n  " + path + ": not an unthrottled MPI plugin of this version";
    } else {
      tried += "\n  " + std::string(dlerror());
    }
  }
  if (tried.empty()) tried = "\n  (built without MPI: no plugin)";
  throw JobError(
      "launched as an MPI rank, but libunthrottled_mpi.so does not load (UNTHROTTLED_MPI=0 "
      "runs plainly):" + tried,
      1);
}

}  // namespace

const UnthrottledMpi* mpi_transport() { return g_mpi; }

bool launched_as_rank() {
  if (const char* forced = std::getenv("UNTHROTTLED_MPI")) return std::strcmp(forced, "0") != 0;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

void init_world() {
  if (g_mpi || !launched_as_rank()) return;
  const UnthrottledMpi* mpi = load_plugin();
  {
    MpiAllocationsNotLeaks ignore;
    mpi->init(&g_rank, &g_size);
  }
  g_mpi = mpi;
  std::atexit(finalize_at_exit);
}

int world_rank() { return g_rank; }
int world_size() { return g_size; }

void abort_job(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (g_mpi) g_mpi->abort(code);
  std::exit(code);
}

void exit_rank(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  std::exit(code);
}

}  // namespace unthrottled::parallel
