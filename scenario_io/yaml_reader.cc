#include "unthrottled/scenario/yaml_reader.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "unthrottled/scenario/input_error.h"

namespace unthrottled {

std::string format_number(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

YAML::Node load_yaml_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return load_yaml_text(text.str(), file);
}

YAML::Node load_yaml_text(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(source + ":1: the file must be a YAML mapping of keys");
  return root;
}

YamlReader::YamlReader(std::string file, YAML::Node node, std::string prefix)
    : file_(std::move(file)), node_(std::move(node)), prefix_(std::move(prefix)) {}

std::string YamlReader::path(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

int YamlReader::line_of(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.Scalar() == key) return it->first.Mark().line + 1;
  return node_.Mark().line + 1;
}

void YamlReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(file_ + ":" + std::to_string(line_of(key)) + ": " + path(key) + ": " + message);
}

const ScenarioKey& YamlReader::spec(const std::string& key, KeyType type) const {
  const ScenarioKey* k = find_scenario_key(prefix_, key);
  if (!k)
    throw std::logic_error("scenario key " + path(key) +
                           " is read but not described in the key table (scenario_key_rows*.cc)");
  if (k->type != type)
    throw std::logic_error("scenario key " + path(key) + " is read as a " + to_string(type) +
                           " but described as a " + to_string(k->type));
  return *k;
}

bool YamlReader::has(const std::string& key) const {
  if (!find_scenario_key(prefix_, key))
    throw std::logic_error("scenario key " + path(key) + " is not described in the key table");
  return bool(node_[key]);
}

YAML::Node YamlReader::get(const ScenarioKey& k) {
  used_.insert(k.name);
  const YAML::Node value = node_[k.name];
  if (!value && k.required) {
    throw InputError(file_ + ":" + std::to_string(node_.Mark().line + 1) + ": " + path(k.name) +
                     ": missing key" + (prefix_.empty() ? "" : " in '" + prefix_ + "'"));
  }
  return value;
}

template <class T>
T YamlReader::table_default(const ScenarioKey& k) const {
  if (const T* v = std::get_if<T>(&k.value)) return *v;
  throw std::logic_error("scenario key " + k.path() +
                         " has no default in the key table: read it with a fallback");
}

double YamlReader::checked_number(const ScenarioKey& k, const YAML::Node& value) const {
  const std::string expected = k.none_means.empty() ? "expected a number" : "expected a number or none";
  if (!value.IsScalar()) fail(k.name, expected);
  double x = 0.0;
  try {
    x = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(k.name, expected + ", got '" + value.Scalar() + "'");
  }
  if (!std::isfinite(x)) fail(k.name, "expected a finite number, got '" + value.Scalar() + "'");
  return x;
}

void YamlReader::check_word(const ScenarioKey& k, const std::string& word) const {
  if (k.choices.empty()) return;
  std::string list;
  for (const std::string& c : k.choices) {
    if (c == word) return;
    list += (list.empty() ? "" : ", ") + c;
  }
  fail(k.name, "'" + word + "' is not one of " + list);
}

double YamlReader::number(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kNumber);
  const YAML::Node value = get(k);
  if (!value) return table_default<double>(k);
  const double x = checked_number(k, value);
  const std::string violation = bound_violation(k.bound, x);
  if (!violation.empty()) fail(key, violation);
  return x;
}

bool YamlReader::is_none(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kNumber);
  if (k.none_means.empty())
    throw std::logic_error("scenario key " + k.path() + " is not described as accepting none");
  used_.insert(key);
  const YAML::Node value = node_[key];
  return value && value.IsScalar() && value.Scalar() == "none";
}

int YamlReader::integer(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kInteger);
  const YAML::Node value = get(k);
  if (!value) return static_cast<int>(table_default<double>(k));
  const double n = checked_number(k, value);
  if (!(n == std::floor(n) && n >= k.bound.lo && n <= k.bound.hi))
    fail(key, "= " + format_number(n) + " must be a whole number in [" +
                  std::to_string(std::llround(k.bound.lo)) + ", " +
                  std::to_string(std::llround(k.bound.hi)) + "]");
  return static_cast<int>(n);
}

std::string YamlReader::text(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kWord);
  const YAML::Node value = get(k);
  if (!value) return table_default<std::string>(k);
  if (!value.IsScalar()) fail(key, "expected a word");
  check_word(k, value.Scalar());
  return value.Scalar();
}

std::vector<std::string> YamlReader::words(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kWords);
  const YAML::Node value = get(k);
  if (!value) return table_default<std::vector<std::string>>(k);
  std::vector<std::string> out;
  if (value.IsScalar()) {
    out.push_back(value.Scalar());
  } else {
    if (!value.IsSequence() || value.size() == 0) fail(key, "expected a non-empty list of words");
    for (const auto& item : value) {
      if (!item.IsScalar()) fail(key, "expected a non-empty list of words");
      out.push_back(item.Scalar());
    }
  }
  for (const std::string& w : out) check_word(k, w);
  return out;
}

bool YamlReader::boolean(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kBoolean);
  const YAML::Node value = get(k);
  if (!value) return table_default<bool>(k);
  bool b = false;
  try {
    b = value.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got '" + value.Scalar() + "'");
  }
  return b;
}

std::vector<double> YamlReader::numbers(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kNumbers);
  const YAML::Node value = get(k);
  if (!value) return table_default<std::vector<double>>(k);
  const std::size_t count = static_cast<std::size_t>(k.count);
  if (!value.IsSequence() || value.size() != count)
    fail(key, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const auto& item : value) {
    out.push_back(checked_number(k, item));
    const std::string violation = bound_violation(k.bound, out.back());
    if (!violation.empty()) fail(key, "entry " + std::to_string(out.size()) + " " + violation);
  }
  return out;
}

YamlReader& YamlReader::section(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kSection);
  auto known = sections_.find(key);
  if (known != sections_.end()) return *known->second;
  const YAML::Node value = get(k);
  if (!value) throw std::logic_error("scenario section " + k.path() + " is optional: use optional_section");
  if (!value.IsMap()) fail(key, "expected a mapping of keys");
  auto& nested = sections_[key];
  nested = std::make_unique<YamlReader>(file_, value, path(key));
  return *nested;
}

YamlReader* YamlReader::optional_section(const std::string& key) {
  const ScenarioKey& k = spec(key, KeyType::kSection);
  if (k.required) throw std::logic_error("scenario section " + k.path() + " is required: use section");
  if (!has(key)) {
    used_.insert(key);
    return nullptr;
  }
  return &section(key);
}

KeyValue YamlReader::value(const ScenarioKey& k) {
  if (!k.required && !node_[k.name] && std::holds_alternative<std::monostate>(k.value)) {
    used_.insert(k.name);
    return {};
  }
  switch (k.type) {
    case KeyType::kNumber:
      if (!k.none_means.empty() && is_none(k.name)) return std::numeric_limits<double>::infinity();
      return number(k.name);
    case KeyType::kInteger: return static_cast<double>(integer(k.name));
    case KeyType::kBoolean: return boolean(k.name);
    case KeyType::kWord: return text(k.name);
    case KeyType::kNumbers: return numbers(k.name);
    case KeyType::kWords: return words(k.name);
    case KeyType::kSection: break;
  }
  throw std::logic_error("scenario key " + k.path() + ": a section has no value");
}

void YamlReader::refuse_unknown() const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (!find_scenario_key(prefix_, it->first.Scalar()))
      throw InputError(file_ + ":" + std::to_string(it->first.Mark().line + 1) + ": " +
                       path(it->first.Scalar()) + ": unknown key");
}

void YamlReader::finish() const {
  refuse_unknown();
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (!used_.count(it->first.Scalar()))
      throw std::logic_error("scenario key " + path(it->first.Scalar()) + " is described but never read");
  for (const auto& [key, nested] : sections_) nested->finish();
}

void read_bound_keys(YamlReader& reader, const std::type_info& type, void* object) {
  for (const ScenarioKey& k : scenario_keys()) {
    if (k.section != reader.prefix() || !k.field) continue;
    if (*k.field.target != type)
      throw std::logic_error("scenario key " + k.path() + " binds a field of " + k.field.target->name() +
                             ", read into a " + type.name());
    if (k.type == KeyType::kSection) {
      YamlReader* nested = k.required ? &reader.section(k.name) : reader.optional_section(k.name);
      if (nested) read_bound_keys(*nested, *k.field.inner, k.field.open(object));
      continue;
    }
    const KeyValue value = reader.value(k);
    if (std::holds_alternative<std::monostate>(value)) continue;  // the struct's default stays
    try {
      k.field.store(object, value, reader);
    } catch (const KeyValueError& e) {
      reader.fail(k.name, e.message);
    }
  }
  reader.refuse_unknown();  // a misspelt key first, before the checks its absence may fail
}

namespace fields {

std::string resolve_scenario_file(const std::string& file, const std::string& scenario) {
  std::filesystem::path path(file);
  if (path.is_relative()) path = std::filesystem::path(scenario).parent_path() / path;
  if (!std::ifstream(path)) throw KeyValueError{"cannot open '" + path.string() + "'"};
  return path.string();
}

const std::string& scenario_path(const YamlReader& reader) { return reader.file(); }

}  // namespace fields

}  // namespace unthrottled
