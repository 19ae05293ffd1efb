// Validated reading of one YAML mapping of a scenario file. Every key is looked up in the
// scenario key table (scenario_keys.h) by its section and name before it is read: a key the
// table does not describe, or read as another type, is a programming error
// (std::logic_error). From the table the reader takes the defaults of absent keys and
// checks the simple bounds and allowed words; unknown keys in the file are rejected. Each
// failure of the file is `FILE:LINE: key: what is wrong` (an InputError, exit code 2).
// read_keys reads every key of a section that its row binds to a field (key_field.h); the
// typed getters read the rest, the keys a section's check function reads in context.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <typeinfo>
#include <vector>

#include "unthrottled/scenario/scenario_keys.h"

namespace unthrottled {

class YamlReader {
 public:
  /// `node` must be a mapping; `prefix` is its dotted path ("" at the top level).
  YamlReader(std::string file, YAML::Node node, std::string prefix);

  bool has(const std::string& key) const;
  /// Typed getters: the value in the file (bound or allowed words checked), else the
  /// table's default; a required key that is absent fails with "missing key".
  double number(const std::string& key);
  int integer(const std::string& key);
  std::string text(const std::string& key);
  bool boolean(const std::string& key);
  std::vector<double> numbers(const std::string& key);
  std::vector<std::string> words(const std::string& key);
  /// True when `key` holds the word `none`, which the table must allow for it
  /// (ScenarioKey::none_means; logic_error otherwise). Read the number only when false.
  bool is_none(const std::string& key);
  /// The value of `key` as its row's type: the file's (checked), else the table's default,
  /// else (absent, no default) monostate; `none` is +infinity.
  KeyValue value(const ScenarioKey& key);
  /// A nested mapping, the same reader each time it is asked for (it remembers the keys read).
  YamlReader& section(const std::string& key);
  /// nullptr when the optional section is absent.
  YamlReader* optional_section(const std::string& key);

  /// Fails (`FILE:LINE: key: unknown key`) if the mapping has a key the table does not describe.
  void refuse_unknown() const;
  /// refuse_unknown for this mapping and each nested one read; a described key present but
  /// not read is a logic_error.
  void finish() const;

  /// Fails with `FILE:LINE: key: message` at the line of `key` (or of this mapping).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }
  std::string path(const std::string& key) const;
  int line_of(const std::string& key) const;

 private:
  /// The table's description of `key`, which must have `type` (logic_error otherwise).
  const ScenarioKey& spec(const std::string& key, KeyType type) const;
  /// The node of `key` (marked as read); fails when a required key is absent.
  YAML::Node get(const ScenarioKey& spec);
  /// The table's default of an absent key (logic_error when it has none of type T).
  template <class T>
  T table_default(const ScenarioKey& spec) const;
  double checked_number(const ScenarioKey& spec, const YAML::Node& value) const;
  void check_word(const ScenarioKey& spec, const std::string& word) const;

  std::string file_;
  YAML::Node node_;
  std::string prefix_;
  std::set<std::string> used_;
  std::map<std::string, std::unique_ptr<YamlReader>> sections_;
};

/// Reads every key of `reader`'s section whose row has a field into `object`, a `type`
/// (the rows' target; logic_error otherwise): each present key checked and converted, each
/// absent one its default, nested sections with fields recursively. Rows without a field
/// are left to the section's check function.
void read_bound_keys(YamlReader& reader, const std::type_info& type, void* object);

template <class S>
void read_keys(YamlReader& reader, S& object) {
  read_bound_keys(reader, typeid(S), &object);
}

/// Loads a YAML file's top mapping, turning parse errors into `FILE:LINE: ...`.
YAML::Node load_yaml_file(const std::string& file);
/// The same for YAML (or JSON) text; `source` names it in errors.
YAML::Node load_yaml_text(const std::string& text, const std::string& source);

/// Formats a number for messages: shortest form that round-trips, e.g. 1.2 or 1.0718.
std::string format_number(double value, int digits = 6);

}  // namespace unthrottled
