// One work item's result as bytes, so it can travel between ranks and sit in a chunk file:
// a RecordWriter appends numbers and strings, a RecordReader takes them back in the same
// order. Doubles keep every bit (they are copied, not printed); ranks share a byte order.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace unthrottled::parallel {

class RecordWriter {
 public:
  RecordWriter& f64(double v) { return raw(&v, sizeof v); }
  RecordWriter& i64(std::int64_t v) { return raw(&v, sizeof v); }
  RecordWriter& boolean(bool v) { return i64(v ? 1 : 0); }
  RecordWriter& text(std::string_view s) {
    i64(static_cast<std::int64_t>(s.size()));
    bytes_.append(s.data(), s.size());
    return *this;
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  RecordWriter& raw(const void* p, std::size_t n) {
    bytes_.append(static_cast<const char*>(p), n);
    return *this;
  }
  std::string bytes_;
};

/// Reads what a RecordWriter wrote; throws std::out_of_range past the end.
class RecordReader {
 public:
  explicit RecordReader(std::string_view bytes) : bytes_(bytes) {}
  double f64() {
    double v;
    raw(&v, sizeof v);
    return v;
  }
  std::int64_t i64() {
    std::int64_t v;
    raw(&v, sizeof v);
    return v;
  }
  bool boolean() { return i64() != 0; }
  std::string_view text() {
    const auto n = static_cast<std::size_t>(i64());
    if (n > bytes_.size() - at_) throw std::out_of_range("record: text past the end");
    const std::string_view s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void raw(void* p, std::size_t n) {
    if (n > bytes_.size() - at_) throw std::out_of_range("record: read past the end");
    std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace unthrottled::parallel
