// The description of every key a scenario file may hold: section, name, type, unit,
// default, bounds or allowed values, one line of meaning, and the struct field it reads
// into (key_field.h). It is the single source of the scenario reader and reference: the
// generic section reader (read_keys, yaml_reader.h) walks a section's rows, takes absent
// keys' defaults, checks the simple bounds and allowed words and stores each value in its
// row's field; the bounds that depend on other keys are checked by the sections' check
// functions and stated here in `constraint`. A key that is not described cannot be read.
// `unthrottled scenario-keys` prints the table (docs/scenarios.md is its output).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "unthrottled/scenario/key_field.h"

namespace unthrottled {

enum class KeyType {
  kSection,  ///< a nested mapping of keys
  kNumber,   ///< a finite number
  kInteger,  ///< a whole number (bound: the closed range it must lie in)
  kBoolean,  ///< true or false
  kWord,     ///< a word: one of `choices`, or free text (a name, a file) when there are none
  kNumbers,  ///< a list of `count` finite numbers (the bound holds for each)
  kWords,    ///< a non-empty list of words from `choices` (a single word is a list of one)
};

const char* to_string(KeyType type);

/// A bound checked on every number read from the key (each entry of a list).
struct KeyBound {
  /// > lo, >= lo, (lo, hi), [lo, hi], (lo, hi]
  enum class Kind { kNone, kAbove, kAtLeast, kOpen, kClosed, kOpenClosed };
  Kind kind = Kind::kNone;
  double lo = 0.0;
  double hi = 0.0;
};

/// What an absent key takes: nothing (required, or see `default_note`) or a value.
using KeyDefault = KeyValue;

struct ScenarioKey {
  std::string section;  ///< dotted path of the mapping holding the key ("" at the top level)
  std::string name;
  KeyType type = KeyType::kNumber;
  std::string unit;         ///< "" when dimensionless or not a number
  bool required = false;
  KeyDefault value;         ///< the default of an optional key, when it is a plain value
  std::string default_note; ///< what an absent key means when the default is not a plain value
  KeyBound bound;
  int count = 0;            ///< kNumbers: number of entries
  /// kWord, kWords: the allowed words (empty: any text); a word field's words when it has one
  std::vector<std::string> choices;
  std::string constraint;   ///< further bounds, checked by the section reader in context
  std::string none_means;   ///< kNumber: the word `none` is accepted and means this ("": not)
  std::string meaning;
  /// Where the value goes (empty: read in context by the section's check function).
  KeyField field;

  /// "section.name", or "name" at the top level.
  std::string path() const;
};

/// Every key, sections before their keys, in the order of a scenario file.
const std::vector<ScenarioKey>& scenario_keys();

/// The key `name` of the mapping at `section`, or nullptr.
const ScenarioKey* find_scenario_key(const std::string& section, const std::string& name);

/// The bound, allowed words and constraint as one line, e.g. "> 0", "whole, in [2, 2000]",
/// "one of: paper, bessel", "(1, 1/a(delta_max)) (eq. 29); ...".
std::string bound_text(const ScenarioKey& key);

/// The default as shown: "required", the value (lists as [a, b]), or the note.
std::string default_text(const ScenarioKey& key);

/// The violation message of `value` against `bound` ("= v must be greater than lo", ...),
/// or "" when it holds.
std::string bound_violation(const KeyBound& bound, double value);

}  // namespace unthrottled
