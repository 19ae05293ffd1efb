#include "unthrottled/sim/gimbal_oscillation.h"

#include <string>

namespace unthrottled::spatial {

const char* to_string(Oscillation oscillation) {
  switch (oscillation) {
    case Oscillation::kInnerAxis: return "inner_axis";
    case Oscillation::kOuterAxis: return "outer_axis";
    case Oscillation::kConical: return "conical";
  }
  return "unknown";
}

bool parse_oscillation(const std::string& word, Oscillation* oscillation) {
  if (word == "inner_axis") *oscillation = Oscillation::kInnerAxis;
  else if (word == "outer_axis") *oscillation = Oscillation::kOuterAxis;
  else if (word == "conical") *oscillation = Oscillation::kConical;
  else return false;
  return true;
}

}  // namespace unthrottled::spatial
