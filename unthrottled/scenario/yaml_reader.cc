#include "unthrottled/scenario/yaml_reader.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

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

bool YamlReader::has(const std::string& key) const { return bool(node_[key]); }

YAML::Node YamlReader::get(const std::string& key, bool required) {
  used_.insert(key);
  const YAML::Node value = node_[key];
  if (!value && required) {
    throw InputError(file_ + ":" + std::to_string(node_.Mark().line + 1) + ": " + path(key) +
                   ": missing key" + (prefix_.empty() ? "" : " in '" + prefix_ + "'"));
  }
  return value;
}

namespace {
double to_number(const YamlReader& reader, const std::string& key, const YAML::Node& value) {
  if (!value.IsScalar()) reader.fail(key, "expected a number");
  double x = 0.0;
  try {
    x = value.as<double>();
  } catch (const YAML::Exception&) {
    reader.fail(key, "expected a number, got '" + value.Scalar() + "'");
  }
  if (!std::isfinite(x)) reader.fail(key, "expected a finite number, got '" + value.Scalar() + "'");
  return x;
}
}  // namespace

double YamlReader::number(const std::string& key) { return to_number(*this, key, get(key, true)); }

double YamlReader::number(const std::string& key, double fallback) {
  const YAML::Node value = get(key, false);
  return value ? to_number(*this, key, value) : fallback;
}

std::string YamlReader::text(const std::string& key) {
  const YAML::Node value = get(key, true);
  if (!value.IsScalar()) fail(key, "expected a word");
  return value.Scalar();
}

std::string YamlReader::text(const std::string& key, const std::string& fallback) {
  if (has(key)) return text(key);
  used_.insert(key);
  return fallback;
}

std::vector<std::string> YamlReader::words(const std::string& key,
                                           const std::vector<std::string>& fallback) {
  const YAML::Node value = get(key, false);
  if (!value) return fallback;
  if (value.IsScalar()) return {value.Scalar()};
  if (!value.IsSequence() || value.size() == 0) fail(key, "expected a non-empty list of words");
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.IsScalar()) fail(key, "expected a non-empty list of words");
    out.push_back(item.Scalar());
  }
  return out;
}

bool YamlReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node value = get(key, false);
  if (!value) return fallback;
  bool b = false;
  try {
    b = value.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got '" + value.Scalar() + "'");
  }
  return b;
}

std::vector<double> YamlReader::numbers(const std::string& key, std::size_t count) {
  const YAML::Node value = get(key, true);
  if (!value.IsSequence() || value.size() != count)
    fail(key, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const auto& item : value) out.push_back(to_number(*this, key, item));
  return out;
}

YamlReader YamlReader::section(const std::string& key) {
  const YAML::Node value = get(key, true);
  if (!value.IsMap()) fail(key, "expected a mapping of keys");
  return YamlReader(file_, value, path(key));
}

std::optional<YamlReader> YamlReader::optional_section(const std::string& key) {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return section(key);
}

void YamlReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!used_.count(key))
      throw InputError(file_ + ":" + std::to_string(it->first.Mark().line + 1) + ": " + path(key) +
                     ": unknown key");
  }
}

void YamlReader::require_above(const std::string& key, double value, double bound) const {
  if (!(value > bound))
    fail(key, "= " + format_number(value) + " must be greater than " + format_number(bound));
}

void YamlReader::require_in_open(const std::string& key, double value, double lo,
                                 double hi) const {
  if (!(value > lo && value < hi))
    fail(key, "= " + format_number(value) + " is outside (" + format_number(lo) + ", " +
                  format_number(hi) + ")");
}

void YamlReader::require_in_closed(const std::string& key, double value, double lo,
                                   double hi) const {
  if (!(value >= lo && value <= hi))
    fail(key, "= " + format_number(value) + " is outside [" + format_number(lo) + ", " +
                  format_number(hi) + "]");
}

}  // namespace unthrottled
