#include "unthrottled/parallel/chunk_store.h"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "unthrottled/parallel/atomic_file.h"

namespace unthrottled::parallel {
namespace fs = std::filesystem;
namespace {

constexpr int kFormat = 1;

bool read_whole(const std::string& path, std::string* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *bytes = std::move(s).str();
  return static_cast<bool>(in) || in.eof();
}

std::string field_text(const nlohmann::ordered_json& j) {
  return j.is_string() ? j.get<std::string>() : j.dump();
}

}  // namespace

std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, h);
  return text;
}

std::string file_hash(const std::string& path) {
  std::string bytes;
  if (!read_whole(path, &bytes)) throw JobError(path + ": cannot read", 2);
  return content_hash(bytes);
}

std::string CampaignIdentity::hash() const {
  std::string text = job + '\n';
  for (const auto& [name, value] : fields) text += name + '=' + value + '\n';
  text += "items=" + std::to_string(items) + "\nchunk_items=" + std::to_string(chunk_items) + '\n';
  return content_hash(text);
}

void write_file_atomic_raw(const std::string& path, std::string_view bytes) {
  try {
    write_file_atomic(path, bytes);
  } catch (const FileWriteError& e) {
    throw JobError(e.what(), 1);
  }
}

ChunkStore::ChunkStore(const CampaignIdentity& identity)
    : identity_(identity),
      committed_(static_cast<std::size_t>(identity.chunks()), 0),
      memory_(static_cast<std::size_t>(identity.chunks())) {}

ChunkStore::ChunkStore(const CampaignIdentity& identity, const std::string& dir, bool resume)
    : identity_(identity), dir_(dir + "/chunks") {
  const std::string manifest_path = dir_ + "/manifest.json";
  const std::string where = "--resume " + dir + ": ";
  std::string text;
  if (resume && read_whole(manifest_path, &text)) {
    const auto m = nlohmann::ordered_json::parse(text, nullptr, false);
    if (m.is_discarded() || !m.is_object() || m.value("format", 0) != kFormat ||
        !m.contains("fields") || !m["fields"].is_object() || !m.contains("items") ||
        !m.contains("chunk_items") || !m["chunk_items"].is_number_integer() ||
        m["chunk_items"].get<std::int64_t>() < 1)
      throw JobError(where + manifest_path + " is not a campaign manifest", 2);
    auto differs = [&](const std::string& name, const std::string& there, const std::string& here) {
      throw JobError(where + "the campaign there has " + name + " " + there + ", this one " + here +
                         "; refusing to mix two campaigns (leave out --resume to start afresh)",
                     2);
    };
    const std::string job_there = m.value("job", "");
    if (job_there != identity.job) differs("command", job_there, identity.job);
    for (const auto& [name, value] : identity.fields) {
      const std::string there = m["fields"].contains(name) ? field_text(m["fields"][name]) : "(none)";
      if (there != value) differs(name, there, value);
    }
    if (m["items"].get<std::int64_t>() != identity.items)
      differs("items", std::to_string(m["items"].get<std::int64_t>()), std::to_string(identity.items));
    identity_.chunk_items = m["chunk_items"].get<std::int64_t>();
    resumed_ = true;
  } else {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    fs::create_directories(dir_, ec);
    if (ec) throw JobError(dir_ + ": cannot create the chunk directory: " + ec.message(), 2);
    nlohmann::ordered_json m;
    m["format"] = kFormat;
    m["job"] = identity.job;
    nlohmann::ordered_json fields = nlohmann::ordered_json::object();
    for (const auto& [name, value] : identity.fields) fields[name] = value;
    m["fields"] = fields;
    m["items"] = identity.items;
    m["chunk_items"] = identity.chunk_items;
    m["chunks"] = identity.chunks();
    m["hash"] = identity.hash();
    write_file_atomic_raw(manifest_path, m.dump(2) + "\n");
  }
  committed_.assign(static_cast<std::size_t>(identity_.chunks()), 0);
  if (resumed_) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir_, ec))
      if (entry.path().filename().string().find(".tmp.") != std::string::npos)
        fs::remove(entry.path(), ec);
    for (std::int64_t c = 0; c < identity_.chunks(); ++c) committed_[c] = intact(c);
  }
}

std::string ChunkStore::chunk_path(std::int64_t chunk) const {
  char name[32];
  std::snprintf(name, sizeof name, "/chunk_%08" PRId64, chunk);
  return dir_ + name;
}

std::string ChunkStore::header(std::int64_t chunk, std::size_t bytes) const {
  const std::int64_t first = chunk * identity_.chunk_items;
  const std::int64_t count = std::min(identity_.chunk_items, identity_.items - first);
  return "unthrottled-chunk " + identity_.hash() + " " + std::to_string(chunk) + " " +
         std::to_string(first) + " " + std::to_string(count) + " " + std::to_string(bytes) + "\n";
}

bool ChunkStore::intact(std::int64_t chunk) const {
  std::string bytes;
  if (!read_whole(chunk_path(chunk), &bytes)) return false;
  const std::size_t eol = bytes.find('\n');
  if (eol == std::string::npos) return false;
  return bytes.compare(0, eol + 1, header(chunk, bytes.size() - eol - 1)) == 0;
}

std::vector<std::int64_t> ChunkStore::pending() const {
  std::vector<std::int64_t> chunks;
  for (std::int64_t c = 0; c < identity_.chunks(); ++c)
    if (!committed_[c]) chunks.push_back(c);
  return chunks;
}

std::int64_t ChunkStore::committed_items() const {
  std::int64_t n = 0;
  for (std::int64_t c = 0; c < identity_.chunks(); ++c)
    if (committed_[c])
      n += std::min(identity_.chunk_items, identity_.items - c * identity_.chunk_items);
  return n;
}

void ChunkStore::commit(std::int64_t chunk, std::string records) {
  if (on_disk()) write_file_atomic_raw(chunk_path(chunk), header(chunk, records.size()) + records);
  else memory_[chunk] = std::move(records);
  committed_[chunk] = 1;
}

std::string ChunkStore::read(std::int64_t chunk) const {
  if (!on_disk()) return memory_[chunk];
  std::string bytes;
  const std::size_t eol = read_whole(chunk_path(chunk), &bytes) ? bytes.find('\n') : std::string::npos;
  if (eol == std::string::npos || bytes.compare(0, eol + 1, header(chunk, bytes.size() - eol - 1)) != 0)
    throw JobError(chunk_path(chunk) + ": chunk file damaged or missing (resume to recompute it)", 1);
  return bytes.substr(eol + 1);
}

void ChunkStore::discard() {
  if (on_disk()) {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  memory_.clear();
  memory_.shrink_to_fit();
}

}  // namespace unthrottled::parallel
