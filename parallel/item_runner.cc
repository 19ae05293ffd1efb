#include "unthrottled/parallel/item_runner.h"


#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "unthrottled/parallel/comm.h"
#include "unthrottled/parallel/progress.h"
#include "unthrottled/parallel/world.h"
#include "unthrottled/parallel/worker_pool.h"

namespace unthrottled::parallel {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- stop signals: a flag read between rounds; a second signal ends the process ----

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal) { g_stop_signal = signal; }

class StopSignals {
 public:
  explicit StopSignals(bool install) : installed_(install) {
    g_stop_signal = 0;
    if (!installed_) return;
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = on_stop_signal;
    action.sa_flags = SA_RESETHAND;  // the second one takes the default action
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &action, &previous_[i]);
  }
  ~StopSignals() {
    if (installed_)
      for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &previous_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr int kSignals[3] = {SIGINT, SIGTERM, SIGUSR1};
  bool installed_;
  struct sigaction previous_[3];
};

const char* signal_name(int s) {
  return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : s == SIGUSR1 ? "SIGUSR1" : "a signal";
}

// ---- one chunk on this rank's threads ----

void append_record(std::string* blob, const std::string& record) {
  const std::int64_t n = static_cast<std::int64_t>(record.size());
  blob->append(reinterpret_cast<const char*>(&n), sizeof n);
  blob->append(record);
}

// The framed records of `chunks` (items computed together on `threads` threads, so a rank
// with small chunks keeps every thread busy); on failure *error names the first item that threw.
std::vector<std::string> compute_chunks(const ItemJob& job, const CampaignIdentity& id,
                                        const std::vector<std::int64_t>& chunks, int threads,
                                        std::string* error) {
  std::vector<std::int64_t> starts{0};  // position of each chunk's first item in `records`
  for (std::int64_t c : chunks)
    starts.push_back(starts.back() + std::min(id.chunk_items, id.items - c * id.chunk_items));
  const std::int64_t count = starts.back();
  std::vector<std::string> records(static_cast<std::size_t>(count));
  auto item_at = [&](std::int64_t k) {
    const auto c = static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end(), k) - starts.begin() - 1);
    return chunks[c] * id.chunk_items + (k - starts[c]);
  };
  std::vector<std::string> blobs(chunks.size());
  std::int64_t failed_k = -1;
  try {
    for_each_item(
        count, threads,
        [&](std::int64_t k) { records[static_cast<std::size_t>(k)] = job.run(item_at(k)); },
        &failed_k);
  } catch (const std::exception& e) {
    *error = "item " + std::to_string(item_at(failed_k)) + ": " + e.what();
    return blobs;
  }
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    std::size_t bytes = 0;
    for (std::int64_t k = starts[c]; k < starts[c + 1]; ++k) bytes += records[k].size() + sizeof(std::int64_t);
    blobs[c].reserve(bytes);
    for (std::int64_t k = starts[c]; k < starts[c + 1]; ++k) append_record(&blobs[c], records[k]);
  }
  return blobs;
}

// What a rank sends for a round: the chunk count, each chunk's size, then the chunks.
std::string pack(const std::vector<std::string>& blobs) {
  std::string packed;
  auto put = [&packed](std::int64_t v) { packed.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(static_cast<std::int64_t>(blobs.size()));
  for (const auto& b : blobs) put(static_cast<std::int64_t>(b.size()));
  for (const auto& b : blobs) packed += b;
  return packed;
}

std::vector<std::string_view> unpack(std::string_view packed) {
  std::int64_t n = 0;
  std::memcpy(&n, packed.data(), sizeof n);
  std::vector<std::string_view> blobs;
  std::size_t at = sizeof n * static_cast<std::size_t>(n + 1);
  for (std::int64_t c = 0; c < n; ++c) {
    std::int64_t size = 0;
    std::memcpy(&size, packed.data() + sizeof n * static_cast<std::size_t>(c + 1), sizeof size);
    blobs.push_back(packed.substr(at, static_cast<std::size_t>(size)));
    at += static_cast<std::size_t>(size);
  }
  return blobs;
}

enum Status { kBytes, kFailed, kSignal, kUnused };

}  // namespace

std::int64_t default_chunk_items(std::int64_t items) {
  return std::clamp<std::int64_t>(items / 100, 1, 1000);
}

void Records::for_each(const std::function<void(std::int64_t, std::string_view)>& f) const {
  const CampaignIdentity& id = store_->identity();
  std::int64_t item = 0;
  for (std::int64_t c = 0; c < id.chunks(); ++c) {
    const std::string blob = store_->read(c);
    std::size_t at = 0;
    while (at < blob.size()) {
      std::int64_t n = 0;
      if (blob.size() - at < sizeof n) throw JobError("chunk " + std::to_string(c) + ": truncated", 1);
      std::memcpy(&n, blob.data() + at, sizeof n);
      at += sizeof n;
      if (n < 0 || static_cast<std::size_t>(n) > blob.size() - at)
        throw JobError("chunk " + std::to_string(c) + ": truncated", 1);
      f(item++, std::string_view(blob).substr(at, static_cast<std::size_t>(n)));
      at += static_cast<std::size_t>(n);
    }
  }
  if (item != id.items)
    throw JobError(id.job + ": " + std::to_string(item) + " records for " +
                       std::to_string(id.items) + " items",
                   1);
}

std::vector<std::string> Records::to_vector() const {
  std::vector<std::string> all;
  all.reserve(static_cast<std::size_t>(size()));
  for_each([&](std::int64_t, std::string_view r) { all.emplace_back(r); });
  return all;
}

std::optional<Records> run_items(const ItemJob& job, const RunOptions& options) {
  if (job.items < 0 || !job.run) throw std::invalid_argument("run_items: needs items >= 0 and run");
  if (options.all_ranks && !options.checkpoint_dir.empty())
    throw std::invalid_argument("run_items: all_ranks keeps records in memory (no checkpoint_dir)");
  const auto start = Clock::now();
  Comm comm;
  comm.mpi_ = mpi_transport();
  comm.rank = world_rank();
  comm.size = world_size();
  const bool root = comm.rank == 0;
  CampaignIdentity identity{job.name, job.identity, job.items,
                            options.chunk_items > 0 ? options.chunk_items : default_chunk_items(job.items)};
  if (identity.items == 0) identity.chunk_items = 1;

  // Every rank must run the same campaign: compare with rank 0's identity.
  std::string root_hash = identity.hash();
  comm.bcast_text(&root_hash);
  const long long odd_rank = comm.max(root_hash != identity.hash() ? comm.rank : -1);
  if (odd_rank >= 0)
    throw JobError(job.name + ": rank " + std::to_string(odd_rank) +
                       " runs another campaign than rank 0 (different scenario, seed, item count "
                       "or options); every rank must get the same arguments",
                   2);

  // Rank 0 opens the store (a resume may change the chunk size) and tells the others.
  std::shared_ptr<ChunkStore> store;
  std::string failure;
  long long setup[3] = {0, identity.chunk_items, 0};  // exit code, chunk size, resumed items
  if (root) {
    try {
      store = options.checkpoint_dir.empty()
                  ? std::make_shared<ChunkStore>(identity)
                  : std::make_shared<ChunkStore>(identity, options.checkpoint_dir, options.resume);
      setup[1] = store->identity().chunk_items;
      setup[2] = store->committed_items();
      if (options.resume && !store->resumed())
        std::fprintf(stderr, "%s: --resume %s: no campaign to resume there, starting it\n",
                     job.name.c_str(), options.checkpoint_dir.c_str());
    } catch (const JobError& e) {
      setup[0] = e.exit_code();
      failure = e.what();
    }
  }
  comm.bcast(setup, 3);
  if (setup[0] != 0) {
    comm.bcast_text(&failure);
    throw JobError(failure, static_cast<int>(setup[0]));
  }
  identity.chunk_items = setup[1];
  if (!root && options.all_ranks) store = std::make_shared<ChunkStore>(identity);
  // Which chunks are left: rank 0 knows; the list goes out as text.
  std::string pending_text;
  if (root)
    for (std::int64_t c : store->pending()) pending_text += std::to_string(c) + " ";
  comm.bcast_text(&pending_text);
  std::vector<std::int64_t> pending;
  for (const char* p = pending_text.c_str(); *p;) {
    char* end = nullptr;
    pending.push_back(std::strtoll(p, &end, 10));
    p = end + 1;
  }

  const int threads = options.threads > 0 ? options.threads : usable_cpus();
  StopSignals signals(options.stop_on_signals && !options.checkpoint_dir.empty());
  Progress progress(job.name, identity.items, setup[2], root && options.progress);
  RunStats stats;
  stats.ranks = comm.size;
  stats.threads = threads;
  stats.resumed_items = setup[2];
  std::int64_t done = setup[2];
  // Each round, every rank takes `group` consecutive pending chunks: enough items to keep
  // its threads busy (8 per thread) when chunks are small. Ranks may have different counts.
  const long long my_group = std::max<long long>(1, (8LL * threads + identity.chunk_items - 1) / identity.chunk_items);
  const std::vector<long long> groups = comm.allgather(my_group);
  long long per_round = 0, my_offset = 0;
  for (int r = 0; r < comm.size; ++r) {
    if (r < comm.rank) my_offset += groups[r];
    per_round += groups[r];
  }
  const auto pending_count = static_cast<std::int64_t>(pending.size());
  const std::int64_t rounds = (pending_count + per_round - 1) / per_round;
  std::vector<long long> statuses;
  std::string blobs;
  for (std::int64_t round = 0; round < rounds; ++round) {
    long long status[4] = {0, 0, 0, 0};
    std::vector<std::int64_t> mine;
    for (long long k = 0; k < my_group; ++k) {
      const std::int64_t slot = round * per_round + my_offset + k;
      if (slot < pending_count) mine.push_back(pending[static_cast<std::size_t>(slot)]);
    }
    std::string error;
    std::string blob = pack(compute_chunks(job, identity, mine, threads, &error));
    if (!error.empty()) {
      blob = error;
      status[kFailed] = 1;
    }
    status[kBytes] = static_cast<long long>(blob.size());
    status[kSignal] = g_stop_signal;
    comm.gather(status, blob, options.all_ranks, &statuses, &blobs);

    // Rank 0 decides: fail (an item threw, a commit failed), stop (a signal) or go on.
    long long decision[2] = {0, 0};  // exit code, signal
    std::string message;
    if (root || options.all_ranks) {
      std::size_t at = 0;
      for (int r = 0; r < comm.size && decision[0] == 0; ++r) {
        const long long* st = &statuses[4 * static_cast<std::size_t>(r)];
        if (st[kFailed]) {
          message = job.name + ": rank " + std::to_string(r) + ", " + blobs.substr(at, st[kBytes]);
          decision[0] = 1;
        }
        at += static_cast<std::size_t>(st[kBytes]);
      }
      const auto commit_start = Clock::now();
      at = 0;
      std::int64_t slot = round * per_round;
      for (int r = 0; r < comm.size && decision[0] == 0; ++r) {
        const long long* st = &statuses[4 * static_cast<std::size_t>(r)];
        const auto theirs = unpack(std::string_view(blobs).substr(at, static_cast<std::size_t>(st[kBytes])));
        for (std::size_t c = 0; c < theirs.size() && decision[0] == 0; ++c) {
          const std::int64_t chunk = pending[static_cast<std::size_t>(slot + static_cast<std::int64_t>(c))];
          try {
            store->commit(chunk, std::string(theirs[c]));
          } catch (const JobError& e) {
            message = e.what();
            decision[0] = e.exit_code();
          }
          done += std::min<std::int64_t>(identity.chunk_items, identity.items - chunk * identity.chunk_items);
        }
        slot += groups[r];
        at += static_cast<std::size_t>(st[kBytes]);
        decision[1] = std::max(decision[1], st[kSignal]);
      }
      stats.commit_seconds += seconds_since(commit_start);
      if (root) progress.update(done, round + 1 == rounds);
    }
    if (!options.all_ranks) {
      comm.bcast(decision, 2);
      if (decision[0] != 0) comm.bcast_text(&message);
    }
    if (decision[0] != 0) throw JobError(message, static_cast<int>(decision[0]));
    if (decision[1] != 0 && round + 1 < rounds) {
      const int s = static_cast<int>(decision[1]);
      if (root) progress.update(done, true);
      char text[512];
      std::snprintf(text, sizeof text,
                    "%s: stopped by %s after committing %lld of %lld items; continue with --resume %s",
                    job.name.c_str(), signal_name(s), static_cast<long long>(done),
                    static_cast<long long>(identity.items), options.checkpoint_dir.c_str());
      throw JobError(text, 128 + s);
    }
  }
  stats.computed_items = done - stats.resumed_items;
  stats.communication_seconds = comm.min_over_ranks(comm.seconds);
  stats.seconds = seconds_since(start);
  if (root && progress.shown()) {
    std::fprintf(stderr,
                 "%s: %lld items in %.3f s on %d rank(s) x %d thread(s); communication %.4f s "
                 "(%.2f us per item), commits %.4f s\n",
                 job.name.c_str(), static_cast<long long>(stats.computed_items), stats.seconds,
                 stats.ranks, stats.threads, stats.communication_seconds,
                 stats.computed_items > 0 ? 1e6 * stats.communication_seconds / stats.computed_items : 0.0,
                 stats.commit_seconds);
    std::fflush(stderr);
  }
  if (!root && !options.all_ranks) return std::nullopt;
  return Records(store, stats);
}

}  // namespace unthrottled::parallel
