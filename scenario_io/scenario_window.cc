#include "unthrottled/scenario/scenario_window.h"

#include <cmath>
#include <string>

#include "unthrottled/scenario/scenario_dispersions.h"

namespace unthrottled {
namespace {

void read_range(YamlReader& r, const std::string& key, double* lo, double* hi, double floor) {
  const auto v = r.numbers(key);
  if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && v[0] < v[1]))
    r.fail(key, "= [" + format_number(v[0]) + ", " + format_number(v[1]) +
                    "] must be two finite numbers, the first below the second");
  if (!(v[0] > floor))
    r.fail(key, "= [" + format_number(v[0]) + ", " + format_number(v[1]) + "] must start above " +
                    format_number(floor));
  *lo = v[0];
  *hi = v[1];
}

}  // namespace

WindowSettings read_window_settings(YamlReader reader) {
  WindowSettings w;
  WindowGrid& g = w.grid;
  read_range(reader, "ignition_error_s", &g.ignition_error_min, &g.ignition_error_max, -1e3);
  g.ignition_points = reader.integer("ignition_points");
  read_range(reader, "thrust_scale", &g.thrust_scale_min, &g.thrust_scale_max, 0.0);
  g.thrust_points = reader.integer("thrust_points");
  if (auto t = reader.optional_section("touchdown")) w.criteria = read_touchdown_criteria(*t);
  reader.finish();
  return w;
}

}  // namespace unthrottled
