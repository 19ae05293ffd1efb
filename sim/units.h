// Angle units: the libraries compute in radians; scenario files and reports use degrees.
#pragma once

#include <numbers>

namespace unthrottled {

inline constexpr double kDeg = std::numbers::pi / 180.0;       ///< radians per degree
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;  ///< degrees per radian

}  // namespace unthrottled
