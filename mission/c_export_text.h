// The fixed text of an export (mission/c_export.h): the C functions around the generated
// tables, the header, the example main and the README. Internal to the mission library.
#pragma once

#include <string>
#include <vector>

namespace unthrottled::c_text {

extern const char* const kDoubleMath;  ///< includes, ut_real math names for double
extern const char* const kFloatMath;   ///< the same for float
extern const char* const kHelpers;     ///< floor, clamp, dot, phase, A(dT)
extern const char* const kConstantThrust;  ///< ut_law_thrust without a motor
extern const char* const kMotorThrust;     ///< ut_law_thrust, impulse and mass of a motor
extern const char* const kRegulation;      ///< guidance: setpoint and constant gains
extern const char* const kHoverAfterPlan;       ///< hover feed-forward after the plan
extern const char* const kHoverAfterPlanMotor;  ///< the same with m(t), T(t)
extern const char* const kGainSchedule;    ///< ut_gains_at: TVLQR knots, interpolated
extern const char* const kConstantGains;   ///< ut_gains_at: one knot
extern const char* const kTracking;        ///< ut_reference_at: the planned reference at t
extern const char* const kTrackingGuidance;  ///< guidance: reference and gains at t
extern const char* const kCommand;         ///< the law of eqs. 41-46, ut_law_init
extern const char* const kPlainStep;       ///< ut_law_init, ut_law_step
extern const char* const kIntegralStep;    ///< the same with integral action

/// unthrottled_law.h; `rate` is the control rate as a C literal.
std::string header(const std::string& name, const std::string& rate, bool single, bool integral);
/// main.c: fifty calls from `initial_state` (six C literals).
std::string example(const std::string& name, const std::vector<std::string>& initial_state);
/// README.md of the export folder.
std::string readme(const std::string& name, double rate_hz, bool single, bool integral,
                   bool tracking, bool motor);

}  // namespace unthrottled::c_text
