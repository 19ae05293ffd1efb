// The collective operations of parallel::run_items over the MPI plugin, each timed, and
// their one-process versions (local copies) in a plain run. Only the main thread calls them.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "unthrottled/parallel/mpi_transport.h"
#include "unthrottled/parallel/world.h"

namespace unthrottled::parallel {

struct Comm {
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const UnthrottledMpi* mpi_ = nullptr;  ///< the MPI plugin; null in a plain run
  int rank = 0, size = 1;
  double seconds = 0.0;  ///< time spent in MPI calls on this rank

  bool mpi() const { return size > 1; }

  void bcast_text(std::string* text) {
    if (!mpi()) return;
    const auto t0 = Clock::now();
    long long n = static_cast<long long>(text->size());
    mpi_->bcast(&n, sizeof n);
    text->resize(static_cast<std::size_t>(n));
    mpi_->bcast(text->data(), n);
    seconds += seconds_since(t0);
  }
  void bcast(long long* values, int n) {
    if (!mpi()) return;
    const auto t0 = Clock::now();
    mpi_->bcast(values, static_cast<long long>(sizeof(long long)) * n);
    seconds += seconds_since(t0);
  }
  long long max(long long v) {
    if (!mpi()) return v;
    const auto t0 = Clock::now();
    const long long out = mpi_->max(v);
    seconds += seconds_since(t0);
    return out;
  }
  std::vector<long long> allgather(long long v) {
    std::vector<long long> all(static_cast<std::size_t>(size), v);
    if (mpi()) mpi_->gather(&v, 1, all.data(), 1);
    return all;
  }
  /// Root (or every rank with `everyone`) gets each rank's `status` and `blob`.
  void gather(const long long status[4], const std::string& blob, bool everyone,
              std::vector<long long>* statuses, std::string* blobs) {
    if (!mpi()) {
      statuses->assign(status, status + 4);
      *blobs = blob;
      return;
    }
    const auto t0 = Clock::now();
    statuses->resize(4 * static_cast<std::size_t>(size));
    mpi_->gather(status, 4, statuses->data(), everyone);
    std::vector<int> counts(static_cast<std::size_t>(size)), offsets(counts.size());
    long long total = 0;
    if (everyone || rank == 0)
      for (int r = 0; r < size; ++r) {
        counts[r] = static_cast<int>((*statuses)[4 * r]);
        offsets[r] = static_cast<int>(total);
        total += counts[r];
      }
    if (total > 2147483647LL) {  // MPI counts are int
      std::fprintf(stderr, "unthrottled: a round's results exceed 2 GiB: use smaller chunks\n");
      abort_job(1);
    }
    blobs->resize(static_cast<std::size_t>(total));
    mpi_->gatherv(blob.data(), static_cast<int>(blob.size()), blobs->data(), counts.data(),
                  offsets.data(), everyone);
    seconds += seconds_since(t0);
  }
  double min_over_ranks(double v) { return mpi() ? mpi_->min_to_root(v) : v; }
};

}  // namespace unthrottled::parallel
