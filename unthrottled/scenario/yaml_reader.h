// Validated reading of one YAML mapping of a scenario file: every key is looked up by its
// dotted path, typed, range-checked, and unknown keys are rejected, each failure as
// `FILE:LINE: key: what is wrong` (a InputError with exit code 2).
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace unthrottled {

class YamlReader {
 public:
  /// `node` must be a mapping; `prefix` is its dotted path ("" at the top level).
  YamlReader(std::string file, YAML::Node node, std::string prefix);

  bool has(const std::string& key) const;
  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  std::string text(const std::string& key);
  std::string text(const std::string& key, const std::string& fallback);
  bool boolean(const std::string& key, bool fallback);
  std::vector<double> numbers(const std::string& key, std::size_t count);
  /// A non-empty list of words (a single word is a list of one).
  std::vector<std::string> words(const std::string& key, const std::vector<std::string>& fallback);
  /// A nested mapping; `finish()` it when done.
  YamlReader section(const std::string& key);
  std::optional<YamlReader> optional_section(const std::string& key);

  /// Fails if the mapping has a key none of the getters asked for.
  void finish() const;

  /// Fails with `FILE:LINE: key: message` at the line of `key` (or of this mapping).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Range checks on a value already read from `key`.
  void require_above(const std::string& key, double value, double bound) const;
  void require_in_open(const std::string& key, double value, double lo, double hi) const;
  void require_in_closed(const std::string& key, double value, double lo, double hi) const;

  const std::string& file() const { return file_; }
  std::string path(const std::string& key) const;
  int line_of(const std::string& key) const;

 private:
  YAML::Node get(const std::string& key, bool required);

  std::string file_;
  YAML::Node node_;
  std::string prefix_;
  std::set<std::string> used_;
};

/// Loads a YAML file's top mapping, turning parse errors into `FILE:LINE: ...`.
YAML::Node load_yaml_file(const std::string& file);
/// The same for YAML (or JSON) text; `source` names it in errors.
YAML::Node load_yaml_text(const std::string& text, const std::string& source);

/// Formats a number for messages: shortest form that round-trips, e.g. 1.2 or 1.0718.
std::string format_number(double value, int digits = 6);

}  // namespace unthrottled
