// Where a campaign's results are committed, one chunk of consecutive items at a time: on
// disk, DIR/chunks/manifest.json (which campaign this is) and DIR/chunks/chunk_NNNNNNNN
// (its records), each written through a temporary file and a rename, so a killed campaign
// keeps every chunk it committed and nothing half-written; or in memory.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace unthrottled::parallel {

/// An error every rank of a job knows about and reports alike (bad resume directory, failed
/// item, stop signal); exit_code is the program's exit code for it.
class JobError : public std::runtime_error {
 public:
  JobError(const std::string& message, int exit_code)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

/// 16 hex digits of the 64-bit FNV-1a hash of `bytes` (identifies, does not protect).
std::string content_hash(std::string_view bytes);
/// content_hash of a file's bytes; throws JobError (exit 2) when it cannot be read.
std::string file_hash(const std::string& path);

/// What makes two campaigns the same: the job's name, its identifying fields (scenario
/// hash, seed, options: any name = value pairs), the item count and the chunk size.
struct CampaignIdentity {
  std::string job;
  std::vector<std::pair<std::string, std::string>> fields;
  std::int64_t items = 0;
  std::int64_t chunk_items = 1;
  std::int64_t chunks() const { return (items + chunk_items - 1) / chunk_items; }
  /// content_hash of every field above, in order.
  std::string hash() const;
};

/// Writes `bytes` to `path` through `path.tmp.<pid>` and a rename; throws JobError (exit 1).
void write_file_atomic_raw(const std::string& path, std::string_view bytes);

class ChunkStore {
 public:
  /// Chunks kept in memory.
  explicit ChunkStore(const CampaignIdentity& identity);
  /// Chunks in DIR/chunks. Without `resume`, or when DIR/chunks holds no manifest, any old
  /// chunks are removed and a new manifest written. With `resume`, the manifest there must
  /// describe the same campaign (JobError exit 2 naming the first difference otherwise);
  /// its chunk size is kept and every intact chunk file counts as committed.
  ChunkStore(const CampaignIdentity& identity, const std::string& dir, bool resume);

  const CampaignIdentity& identity() const { return identity_; }
  bool on_disk() const { return !dir_.empty(); }
  /// True when --resume found a campaign to continue.
  bool resumed() const { return resumed_; }
  /// Chunk indices not committed yet, ascending.
  std::vector<std::int64_t> pending() const;
  std::int64_t committed_items() const;
  /// Stores the records of `chunk` (atomically on disk).
  void commit(std::int64_t chunk, std::string records);
  /// The records of a committed chunk.
  std::string read(std::int64_t chunk) const;
  /// Removes DIR/chunks (after the final files are written); frees memory otherwise.
  void discard();

 private:
  std::string chunk_path(std::int64_t chunk) const;
  std::string header(std::int64_t chunk, std::size_t bytes) const;
  bool intact(std::int64_t chunk) const;

  CampaignIdentity identity_;
  std::string dir_;  ///< DIR/chunks, empty in memory
  bool resumed_ = false;
  std::vector<char> committed_;
  std::vector<std::string> memory_;
};

}  // namespace unthrottled::parallel
