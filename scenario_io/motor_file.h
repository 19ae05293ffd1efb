// Reading RASP `.eng` motor files (the format of thrustcurve.org and OpenRocket).
//
//   ; comment lines (a `;` anywhere starts a comment)
//   NAME DIAMETER_MM LENGTH_MM DELAYS PROPELLANT_KG TOTAL_KG MANUFACTURER
//   TIME THRUST            (s, N; one pair a line; the last thrust is 0)
//   ...                    (further motors: another header, more pairs)
//
// Lenient where real files are: CRLF line endings, leading and trailing blanks, an explicit
// `0.0 T0` first point, delays written `5-10-15`, `4,8`, `0` or `P` (plugged). Strict where
// they are wrong: a missing header, a header without exactly 7 fields, a non-numeric field,
// times not strictly increasing (or negative), negative thrust, a last thrust other than 0,
// a motor without points, propellant heavier than the loaded motor. Each failure is a
// InputError `FILE:LINE: what` with exit code 2. Lengths come out in m (the file has mm).
#pragma once

#include <string>
#include <vector>

#include "unthrottled/sim/motor.h"

namespace unthrottled {

/// All motors of the text of a `.eng` file, in file order; `file` only labels messages.
std::vector<ThrustCurve> parse_motor_text(const std::string& text, const std::string& file);

/// All motors of a `.eng` file; throws InputError if it cannot be read or is malformed.
std::vector<ThrustCurve> read_motor_file(const std::string& file);

/// The motor called `name` (case-insensitive; empty: the first) of a `.eng` file. An
/// unknown name is a InputError listing the names the file has.
ThrustCurve load_motor(const std::string& file, const std::string& name = "");

}  // namespace unthrottled
