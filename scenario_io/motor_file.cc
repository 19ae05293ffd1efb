#include "unthrottled/scenario/motor_file.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "unthrottled/scenario/input_error.h"
#include "unthrottled/scenario/yaml_reader.h"

namespace unthrottled {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!field.empty()) fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  if (!field.empty()) fields.push_back(field);
  return fields;
}

bool parse_number(const std::string& text, double* value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
  }

  double number(int line, const std::string& field, const std::string& what) const {
    double value;
    if (!parse_number(field, &value)) fail(line, what + " '" + field + "' is not a number");
    return value;
  }

  ThrustCurve header(int line, const std::vector<std::string>& f) const {
    if (f.size() != 7)
      fail(line, "motor header has " + std::to_string(f.size()) +
                     " fields, expected 7 (name diameter_mm length_mm delays propellant_kg "
                     "total_kg manufacturer)");
    ThrustCurve c;
    c.name = f[0];
    c.diameter = number(line, f[1], "diameter") * 1e-3;
    c.length = number(line, f[2], "length") * 1e-3;
    std::string token;
    std::istringstream delays(f[3]);
    while (std::getline(delays, token, f[3].find(',') != std::string::npos ? ',' : '-')) {
      if (token == "P" || token == "p") c.plugged = true;
      else if (!token.empty()) c.delays.push_back(number(line, token, "delay"));
    }
    c.propellant_mass = number(line, f[4], "propellant mass");
    c.loaded_mass = number(line, f[5], "total mass");
    c.manufacturer = f[6];
    if (!(c.diameter > 0.0)) fail(line, "diameter must be > 0 mm");
    if (!(c.length > 0.0)) fail(line, "length must be > 0 mm");
    for (double d : c.delays)
      if (d < 0.0) fail(line, "delay " + f[3] + " is negative");
    if (!(c.propellant_mass >= 0.0)) fail(line, "propellant mass must be >= 0 kg");
    if (!(c.loaded_mass > 0.0)) fail(line, "total mass must be > 0 kg");
    if (c.propellant_mass > c.loaded_mass)
      fail(line, "propellant mass " + f[4] + " kg exceeds the total mass " + f[5] + " kg");
    return c;
  }

  void point(int line, const std::vector<std::string>& f, ThrustCurve* c) const {
    if (f.size() != 2)
      fail(line, "expected 'time thrust', found " + std::to_string(f.size()) + " fields");
    const double t = number(line, f[0], "time");
    const double thrust = number(line, f[1], "thrust");
    if (t < 0.0) fail(line, "time " + f[0] + " s is negative");
    if (!c->points.empty() && !(t > c->points.back().time))
      fail(line, "time " + f[0] + " s is not after the previous point's");
    if (thrust < 0.0) fail(line, "thrust " + f[1] + " N is negative");
    c->points.push_back({t, thrust});
  }

  // Checks a finished motor; `header_line` and `last_line` locate the messages.
  void finish(int header_line, int last_line, const ThrustCurve& c) const {
    if (c.points.empty()) fail(header_line, "motor '" + c.name + "' has no thrust points");
    if (c.points.back().thrust != 0.0)
      fail(last_line, "the last thrust of motor '" + c.name +
                          "' must be 0 (burnout), found " + format_number(c.points.back().thrust) + " N");
    if (!(total_impulse(c) > 0.0))
      fail(last_line, "motor '" + c.name + "' has no impulse (all thrusts 0)");
  }

 private:
  std::string file_;
};

}  // namespace

std::vector<ThrustCurve> parse_motor_text(const std::string& text, const std::string& file) {
  const Parser parser(file);
  std::vector<ThrustCurve> motors;
  int header_line = 0, last_line = 0, line_number = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t comment = line.find(';');
    if (comment != std::string::npos) line.erase(comment);
    const std::vector<std::string> fields = split_fields(line);  // drops \r and blanks
    if (fields.empty()) continue;
    double ignored;
    // A pair whose time is garbled (`O.5 10`) is a bad point, not a 2-field header.
    if (parse_number(fields[0], &ignored) || (fields.size() == 2 && !motors.empty())) {
      if (motors.empty())
        parser.fail(line_number,
                    "thrust data before a motor header (name diameter_mm length_mm delays "
                    "propellant_kg total_kg manufacturer)");
      parser.point(line_number, fields, &motors.back());
      last_line = line_number;
    } else {
      if (!motors.empty()) parser.finish(header_line, last_line, motors.back());
      motors.push_back(parser.header(line_number, fields));
      header_line = last_line = line_number;
    }
  }
  if (motors.empty()) parser.fail(std::max(line_number, 1), "no motor header found");
  parser.finish(header_line, last_line, motors.back());
  return motors;
}

std::vector<ThrustCurve> read_motor_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open motor file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_motor_text(text.str(), file);
}

ThrustCurve load_motor(const std::string& file, const std::string& name) {
  const std::vector<ThrustCurve> motors = read_motor_file(file);
  if (name.empty()) return motors.front();
  std::string names;
  for (const ThrustCurve& m : motors) {
    if (lower(m.name) == lower(name)) return m;
    names += (names.empty() ? "" : ", ") + m.name;
  }
  throw InputError(file + ": no motor named '" + name + "' (the file has: " + names + ")");
}

}  // namespace unthrottled
