#include "unthrottled/scenario/scenario_keys.h"

#include <cmath>
#include <stdexcept>

#include "unthrottled/scenario/scenario_key_rows_detail.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled {
namespace {

std::vector<ScenarioKey> build_table() {
  std::vector<ScenarioKey> t;
  key_rows::add_vehicle_and_flight(t);
  key_rows::add_planner(t);
  key_rows::add_campaigns(t);
  key_rows::add_spatial(t);
  for (ScenarioKey& k : t) {  // a word field's words are the row's allowed words
    if (k.field.words.empty()) continue;
    if (!k.choices.empty()) throw std::logic_error("scenario key " + k.path() + ": words given twice");
    k.choices = k.field.words;
  }
  return t;
}

std::string list_text(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}

}  // namespace

const char* to_string(KeyType type) {
  switch (type) {
    case KeyType::kSection: return "section";
    case KeyType::kNumber: return "number";
    case KeyType::kInteger: return "integer";
    case KeyType::kBoolean: return "boolean";
    case KeyType::kWord: return "word";
    case KeyType::kNumbers: return "numbers";
    case KeyType::kWords: return "words";
  }
  return "?";
}

std::string ScenarioKey::path() const { return section.empty() ? name : section + "." + name; }

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> table = build_table();
  return table;
}

const ScenarioKey* find_scenario_key(const std::string& section, const std::string& name) {
  for (const ScenarioKey& k : scenario_keys())
    if (k.section == section && k.name == name) return &k;
  return nullptr;
}

std::string bound_violation(const KeyBound& b, double v) {
  const std::string value = "= " + format_number(v);
  switch (b.kind) {
    case KeyBound::Kind::kNone: return "";
    case KeyBound::Kind::kAbove:
      return v > b.lo ? "" : value + " must be greater than " + format_number(b.lo);
    case KeyBound::Kind::kAtLeast:
      return v >= b.lo ? "" : value + " must be >= " + format_number(b.lo);
    case KeyBound::Kind::kOpen:
      return v > b.lo && v < b.hi ? ""
                                  : value + " is outside (" + format_number(b.lo) + ", " +
                                        format_number(b.hi) + ")";
    case KeyBound::Kind::kClosed:
      return v >= b.lo && v <= b.hi ? ""
                                    : value + " is outside [" + format_number(b.lo) + ", " +
                                          format_number(b.hi) + "]";
    case KeyBound::Kind::kOpenClosed:
      return v > b.lo && v <= b.hi ? ""
                                   : value + " is outside (" + format_number(b.lo) + ", " +
                                         format_number(b.hi) + "]";
  }
  return "";
}

std::string bound_text(const ScenarioKey& k) {
  std::string text;
  const KeyBound& b = k.bound;
  const std::string lo = format_number(b.lo), hi = format_number(b.hi);
  if (k.type == KeyType::kInteger) {
    text = "whole, in [" + std::to_string(std::llround(b.lo)) + ", " +
           std::to_string(std::llround(b.hi)) + "]";
  } else {
    switch (b.kind) {
      case KeyBound::Kind::kNone: break;
      case KeyBound::Kind::kAbove: text = "> " + lo; break;
      case KeyBound::Kind::kAtLeast: text = ">= " + lo; break;
      case KeyBound::Kind::kOpen: text = "in (" + lo + ", " + hi + ")"; break;
      case KeyBound::Kind::kClosed: text = "in [" + lo + ", " + hi + "]"; break;
      case KeyBound::Kind::kOpenClosed: text = "in (" + lo + ", " + hi + "]"; break;
    }
    if (!text.empty() && k.type == KeyType::kNumbers) text = "each " + text;
  }
  if (!k.choices.empty()) {
    text = k.type == KeyType::kWords ? "each one of: " : "one of: ";
    for (std::size_t i = 0; i < k.choices.size(); ++i) text += (i ? ", " : "") + k.choices[i];
  }
  if (!k.none_means.empty()) text += (text.empty() ? "" : ", ") + std::string("or none: ") + k.none_means;
  if (!k.constraint.empty()) text += (text.empty() ? "" : "; ") + k.constraint;
  return text;
}

std::string default_text(const ScenarioKey& k) {
  if (k.required) return "required";
  if (const auto* d = std::get_if<double>(&k.value)) return format_number(*d);
  if (const auto* b = std::get_if<bool>(&k.value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&k.value)) return s->empty() ? "\"\"" : *s;
  if (const auto* v = std::get_if<std::vector<double>>(&k.value)) return list_text(*v);
  if (const auto* w = std::get_if<std::vector<std::string>>(&k.value)) {
    std::string s = "[";
    for (std::size_t i = 0; i < w->size(); ++i) s += (i ? ", " : "") + (*w)[i];
    return s + "]";
  }
  return k.default_note.empty() ? (k.type == KeyType::kSection ? "absent" : "unset") : k.default_note;
}

}  // namespace unthrottled
