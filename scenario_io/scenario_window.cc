#include "unthrottled/scenario/scenario_window.h"

#include <cmath>
#include <string>


namespace unthrottled {
namespace {

void check_range(YamlReader& r, const std::string& key, double lo, double hi, double floor) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
    r.fail(key, "= [" + format_number(lo) + ", " + format_number(hi) +
                    "] must be two finite numbers, the first below the second");
  if (!(lo > floor))
    r.fail(key, "= [" + format_number(lo) + ", " + format_number(hi) + "] must start above " +
                    format_number(floor));
}

}  // namespace

void check_window_settings(YamlReader& reader, const WindowGrid& g) {
  check_range(reader, "ignition_error_s", g.ignition_error_min, g.ignition_error_max, -1e3);
  check_range(reader, "thrust_scale", g.thrust_scale_min, g.thrust_scale_max, 0.0);
}

}  // namespace unthrottled
