#include "unthrottled/mission/c_export_text.h"

#include <cstdio>

namespace unthrottled::c_text {

const char* const kDoubleMath = R"(#include "unthrottled_law.h"

#include <math.h>

#define UT_SIN(x) sin(x)
#define UT_ACOS(x) acos(x)
#define UT_LIT(x) x

)";

const char* const kFloatMath = R"(#include "unthrottled_law.h"

#include <math.h>

#define UT_SIN(x) sinf(x)
#define UT_ACOS(x) acosf(x)
#define UT_LIT(x) x##f

)";

const char* const kHelpers = R"(
/* floor(x) without libm's floor: truncate, then one down for negative non-integers. */
static ut_real ut_floor(ut_real x) {
  const ut_real i = (ut_real)(long long)x;
  return i > x ? i - UT_LIT(1.0) : i;
}

/* lo when v < lo, hi when hi < v, else v (std::clamp). */
static ut_real ut_clamp(ut_real v, ut_real lo, ut_real hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

static ut_real ut_dot(const ut_real k[UT_STATE_DIM], const ut_real e[UT_STATE_DIM]) {
  ut_real sum = k[0] * e[0];
  int i;
  for (i = 1; i < UT_STATE_DIM; ++i) sum += k[i] * e[i];
  return sum;
}

ut_real ut_phase_sin(ut_real t) {
  const ut_real cycles = t * kCyclesPerSecond;
  return UT_SIN(kTwoPi * (cycles - ut_floor(cycles)));
}

ut_real ut_oscillation_amplitude(ut_real thrust_increment, ut_real thrust) {
  if (thrust_increment >= UT_LIT(0.0)) return UT_LIT(0.0);
  return UT_ACOS(ut_clamp(UT_LIT(1.0) + UT_LIT(2.0) * thrust_increment / thrust, UT_LIT(-1.0),
                          UT_LIT(1.0))) / kAmplitudeGain;
}
)";

const char* const kConstantThrust = R"(
ut_real ut_nominal_thrust(ut_real t) {
  (void)t;
  return kThrust;
}

static ut_real ut_thrust_increment_min(ut_real thrust) {
  (void)thrust;
  return kThrustIncrementMin;
}
)";

const char* const kMotorThrust = R"(
static ut_real ut_slope(int k) {
  return (kKnotThrust[k + 1] - kKnotThrust[k]) / (kKnotTime[k + 1] - kKnotTime[k]);
}

/* The piece k of the curve with knot k <= tau < knot k + 1 (0 <= tau < burn time). */
static int ut_piece(ut_real tau) {
  int lo = 0, hi = UT_MOTOR_KNOTS;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (tau < kKnotTime[mid]) hi = mid;
    else lo = mid + 1;
  }
  return lo - 1;
}

ut_real ut_nominal_thrust(ut_real t) {
  const ut_real tau = t - kIgnitionTime;
  int k;
  if (tau < UT_LIT(0.0) || tau >= kKnotTime[UT_MOTOR_KNOTS - 1]) return UT_LIT(0.0);
  k = ut_piece(tau);
  return kKnotThrust[k] + ut_slope(k) * (tau - kKnotTime[k]);
}

static ut_real ut_thrust_increment_min(ut_real thrust) {
  return thrust * (kFactorAtMax - UT_LIT(1.0));
}
)";

const char* const kRegulation = R"(
static void ut_guidance(ut_real t, ut_real x_ref[UT_STATE_DIM], ut_real u_ref[2],
                        ut_real k[2][UT_STATE_DIM]) {
  int i;
  (void)t;
  for (i = 0; i < UT_STATE_DIM; ++i) {
    x_ref[i] = kSetpoint[i];
    k[0][i] = kGain[0][i];
    k[1][i] = kGain[1][i];
  }
  u_ref[0] = kFeedForward[0];
  u_ref[1] = kFeedForward[1];
}
)";

const char* const kHoverAfterPlan = R"(
/* After the plan: hover at its final state, u = [0, m g - T]. */
static ut_real ut_hover_thrust_increment(ut_real t) {
  (void)t;
  return kRefMass * kGravity - kRefThrust;
}
)";

const char* const kHoverAfterPlanMotor = R"(
/* I(t), N s delivered by flight time t. */
static ut_real ut_motor_impulse(ut_real t) {
  const ut_real tau = t - kIgnitionTime;
  int k;
  ut_real s;
  if (tau <= UT_LIT(0.0)) return UT_LIT(0.0);
  if (tau >= kKnotTime[UT_MOTOR_KNOTS - 1]) return kKnotImpulse[UT_MOTOR_KNOTS - 1];
  k = ut_piece(tau);
  s = tau - kKnotTime[k];
  return kKnotImpulse[k] + s * (kKnotThrust[k] + UT_LIT(0.5) * ut_slope(k) * s);
}

/* After the plan: hover at its final state, u = [0, m(t) g - T(t)]. */
static ut_real ut_hover_thrust_increment(ut_real t) {
  const ut_real mass = kRefMass - kBurnPerImpulse * ut_motor_impulse(t);
  return mass * kGravity - ut_nominal_thrust(t);
}
)";

const char* const kGainSchedule = R"(
/* Gains at `time`: linear between knots, held outside them. */
static void ut_gains_at(ut_real time, ut_real k[2][UT_STATE_DIM]) {
  int r, i;
  if (time <= kGainTime[0] || time >= kGainTime[UT_GAIN_KNOTS - 1]) {
    const int end = time <= kGainTime[0] ? 0 : UT_GAIN_KNOTS - 1;
    for (r = 0; r < 2; ++r)
      for (i = 0; i < UT_STATE_DIM; ++i) k[r][i] = kGainK[end][r][i];
    return;
  }
  {
    const int j = ut_segment(kGainTime, UT_GAIN_KNOTS, time);
    const ut_real s = (time - kGainTime[j]) / (kGainTime[j + 1] - kGainTime[j]);
    for (r = 0; r < 2; ++r)
      for (i = 0; i < UT_STATE_DIM; ++i)
        k[r][i] = (UT_LIT(1.0) - s) * kGainK[j][r][i] + s * kGainK[j + 1][r][i];
  }
}
)";

const char* const kConstantGains = R"(
/* A schedule of one knot: the same gains at all times. */
static void ut_gains_at(ut_real time, ut_real k[2][UT_STATE_DIM]) {
  int i;
  (void)time;
  for (i = 0; i < UT_STATE_DIM; ++i) {
    k[0][i] = kGain[0][i];
    k[1][i] = kGain[1][i];
  }
}
)";

const char* const kTracking = R"(
/* k with t[k] <= time < t[k + 1], clamped to the first and the last of the n - 1 pieces. */
static int ut_segment(const ut_real *t, int n, ut_real time) {
  int lo = 0, hi = n;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (time < t[mid]) hi = mid;
    else lo = mid + 1;
  }
  lo = lo == 0 ? 0 : lo - 1;
  return lo < n - 2 ? lo : n - 2;
}

/* The reference at `time`: cubic Hermite in the state, linear in the input; the first
   sample before the start, hover at the final state after the end. */
static void ut_reference_at(ut_real time, ut_real x[UT_STATE_DIM], ut_real u[2]) {
  int i;
  if (time <= kRefTime[0] || time >= kRefTime[UT_REF_SAMPLES - 1]) {
    const int end = time <= kRefTime[0] ? 0 : UT_REF_SAMPLES - 1;
    for (i = 0; i < UT_STATE_DIM; ++i) x[i] = kRefX[end][i];
    u[0] = end == 0 ? kRefU[0][0] : UT_LIT(0.0);
    u[1] = end == 0 ? kRefU[0][1] : ut_hover_thrust_increment(time);
    return;
  }
  {
    const int k = ut_segment(kRefTime, UT_REF_SAMPLES, time);
    const ut_real h = kRefTime[k + 1] - kRefTime[k];
    const ut_real s = (time - kRefTime[k]) / h, s2 = s * s, s3 = s2 * s;
    const ut_real c0 = UT_LIT(2.0) * s3 - UT_LIT(3.0) * s2 + UT_LIT(1.0);
    const ut_real c1 = (s3 - UT_LIT(2.0) * s2 + s) * h;
    const ut_real c2 = UT_LIT(-2.0) * s3 + UT_LIT(3.0) * s2;
    const ut_real c3 = (s3 - s2) * h;
    for (i = 0; i < UT_STATE_DIM; ++i)
      x[i] = c0 * kRefX[k][i] + c1 * kRefXdot[k][i] + c2 * kRefX[k + 1][i] +
             c3 * kRefXdot[k + 1][i];
    for (i = 0; i < 2; ++i) u[i] = (UT_LIT(1.0) - s) * kRefU[k][i] + s * kRefU[k + 1][i];
  }
}

)";

const char* const kTrackingGuidance = R"(
/* The reference and the gains at t. */
static void ut_guidance(ut_real t, ut_real x_ref[UT_STATE_DIM], ut_real u_ref[2],
                        ut_real k[2][UT_STATE_DIM]) {
  ut_reference_at(t, x_ref, u_ref);
  ut_gains_at(t, k);
}
)";

// The law of eqs. 41-46, shared by both step functions.
const char* const kCommand = R"(
/* e = x_ref - y, dT = sat(dT_ref + K_dT e), A = A(dT), delta_bar = delta_bar_ref + K_delta e,
   delta = clip(A sin(w t) + delta_bar, +/- delta_max) (eqs. 41-46). */
static void ut_command_at(ut_real t, const ut_real y[UT_STATE_DIM],
                          const ut_real x_ref[UT_STATE_DIM], const ut_real u_ref[2],
                          ut_real k[2][UT_STATE_DIM], ut_command *out) {
  ut_real e[UT_STATE_DIM], thrust, dT_raw, oscillation;
  int i;
  for (i = 0; i < UT_STATE_DIM; ++i) e[i] = x_ref[i] - y[i];
  thrust = ut_nominal_thrust(t);
  dT_raw = u_ref[1] + ut_dot(k[1], e);
  out->thrust_increment = ut_clamp(dT_raw, ut_thrust_increment_min(thrust), UT_LIT(0.0));
  out->thrust_increment_saturated = out->thrust_increment != dT_raw;
  out->amplitude = ut_oscillation_amplitude(out->thrust_increment, thrust);
  out->delta_bar = u_ref[0] + ut_dot(k[0], e);
  oscillation = out->amplitude * ut_phase_sin(t) + out->delta_bar;
  out->delta = ut_clamp(oscillation, -kDeltaMax, kDeltaMax);
  out->delta_limited = out->delta != oscillation;
}

void ut_law_init(ut_law_state *state) {
  state->xi[0] = UT_LIT(0.0);
  state->xi[1] = UT_LIT(0.0);
}
)";

const char* const kPlainStep = R"(
void ut_law_step(ut_law_state *state, ut_real t, const ut_real y[UT_STATE_DIM],
                 ut_command *out) {
  ut_real x_ref[UT_STATE_DIM], u_ref[2], k[2][UT_STATE_DIM];
  (void)state;
  ut_guidance(t, x_ref, u_ref, k);
  ut_command_at(t, y, x_ref, u_ref, k, out);
}
)";

const char* const kIntegralStep = R"(
/* Integral action: the feed-forward shifted by -K_xi xi; then xi integrates the position
   errors by forward Euler, xi_px while |delta_bar| + A <= delta_max, xi_pz while dT is not
   saturated. */
void ut_law_step(ut_law_state *state, ut_real t, const ut_real y[UT_STATE_DIM],
                 ut_command *out) {
  ut_real x_ref[UT_STATE_DIM], u_ref[2], k[2][UT_STATE_DIM], magnitude;
  ut_guidance(t, x_ref, u_ref, k);
  u_ref[0] -= kIntegralGain[0][0] * state->xi[0] + kIntegralGain[0][1] * state->xi[1];
  u_ref[1] -= kIntegralGain[1][0] * state->xi[0] + kIntegralGain[1][1] * state->xi[1];
  ut_command_at(t, y, x_ref, u_ref, k, out);
  magnitude = out->delta_bar < UT_LIT(0.0) ? -out->delta_bar : out->delta_bar;
  if (magnitude + out->amplitude <= kDeltaMax)
    state->xi[0] += kControlPeriod * (kSetpoint[UT_PX] - y[UT_PX]);
  if (!out->thrust_increment_saturated)
    state->xi[1] += kControlPeriod * (kSetpoint[UT_PZ] - y[UT_PZ]);
}
)";

std::string header(const std::string& name, const std::string& rate, bool single, bool integral) {
  std::string s = "/* unthrottled_law.h: the oscillatory-TVC law of scenario " + name +
                  ", generated by `unthrottled export`.\n"
                  "   Call ut_law_init once, then ut_law_step at UT_CONTROL_RATE_HZ; see README.md. */\n";
  s += R"(#ifndef UNTHROTTLED_LAW_H
#define UNTHROTTLED_LAW_H

#ifdef __cplusplus
extern "C" {
#endif

)";
  s += std::string("typedef ") + (single ? "float" : "double") + " ut_real;\n\n";
  s += "#define UT_CONTROL_RATE_HZ " + rate + "\n";
  s += R"(#define UT_STATE_DIM 6

/* State layout (SI units, angles in rad): x horizontal, z up. */
enum ut_state_index { UT_PX = 0, UT_PZ, UT_VX, UT_VZ, UT_THETA, UT_Q };

/* What the law keeps between calls: owned by the caller, set by ut_law_init. */
typedef struct ut_law_state {
  ut_real xi[2]; /* integrals of the px, pz errors, m s)";
  s += integral ? " (integral action)" : " (unused: no integral action)";
  s += R"( */
} ut_law_state;

/* One evaluation of the law. */
typedef struct ut_command {
  ut_real delta;            /* gimbal angle to command, rad, within +/- delta_max */
  ut_real delta_bar;        /* mean angle from the state feedback, rad */
  ut_real thrust_increment; /* dT, N, within [dT_min(t), 0] */
  ut_real amplitude;        /* oscillation amplitude A(dT), rad */
  int delta_limited;        /* delta was clipped to +/- delta_max */
  int thrust_increment_saturated;
} ut_command;

void ut_law_init(ut_law_state *state);
/* The command at flight time t (s) from the measured state y. */
void ut_law_step(ut_law_state *state, ut_real t, const ut_real y[UT_STATE_DIM],
                 ut_command *out);
/* A(dT): the amplitude whose mean thrust is thrust + thrust_increment (N). */
ut_real ut_oscillation_amplitude(ut_real thrust_increment, ut_real thrust);
/* The law's nominal thrust T(t), N. */
ut_real ut_nominal_thrust(ut_real t);
/* sin(w t) of the oscillation, with w t reduced to one period. */
ut_real ut_phase_sin(ut_real t);

#ifdef __cplusplus
}
#endif

#endif
)";
  return s;
}

std::string example(const std::string& name, const std::vector<std::string>& x0) {
  std::string s = "/* main.c: calls the law of scenario " + name +
                  " at its control rate from the scenario's initial state (held: no plant\n"
                  "   here) and prints the commands. Build: cc -std=c99 main.c unthrottled_law.c -lm */\n";
  s += R"(#include <stdio.h>

#include "unthrottled_law.h"

int main(void) {
  ut_law_state state;
  const ut_real y[UT_STATE_DIM] = {)";
  for (std::size_t i = 0; i < x0.size(); ++i) s += (i ? ", " : "") + x0[i];
  s += R"(};
  int n;
  ut_law_init(&state);
  for (n = 0; n < 50; ++n) {
    const ut_real t = (ut_real)n / (ut_real)UT_CONTROL_RATE_HZ;
    ut_command c;
    ut_law_step(&state, t, y, &c);
    printf("t = %.4f s  delta = %+.5f rad  delta_bar = %+.5f rad  dT = %+.4f N  A = %.5f rad\n",
           (double)t, (double)c.delta, (double)c.delta_bar, (double)c.thrust_increment,
           (double)c.amplitude);
  }
  return 0;
}
)";
  return s;
}

std::string readme(const std::string& name, double rate_hz, bool single, bool integral,
                   bool tracking, bool motor) {
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.6g Hz (period %.6g s)", rate_hz, 1.0 / rate_hz);
  std::string s = "# The oscillatory-TVC law of scenario `" + name + "`\n\n";
  s += "Generated by `unthrottled export`. Freestanding C99: `unthrottled_law.h` and "
       "`unthrottled_law.c`, no heap, no global mutable state (everything the law keeps is in "
       "the caller's `ut_law_state`), only `";
  s += single ? "sinf` and `acosf" : "sin` and `acos";
  s += "` from libm. Arithmetic in `" + std::string(single ? "float" : "double") + "` (`ut_real`).\n\n";
  s += "## What it holds\n\n";
  s += tracking ? "- the planned reference (states, inputs and their Hermite slopes) and the "
                  "tracking gain schedule, interpolated as unthrottled's tracker does; after the "
                  "plan's end, hover at its final state\n"
                : "- the hover LQR gains and the setpoint (regulation)\n";
  s += motor ? "- the solid motor's thrust curve T(t) (flight time; ignition at the plan's time)\n"
             : "- the constant nominal thrust\n";
  s += "- A(dT) = acos(1 + 2 dT / T) / g, the inverse of the mean-thrust factor "
       "a(A) = (1 + cos(g A)) / 2; the saturations dT in [dT_min(t), 0] and "
       "|delta| <= delta_max; the oscillation phase sin(w t)\n";
  if (integral) s += "- integral action on px and pz (forward Euler at the control period, "
                     "conditional integration)\n";
  s += "\n## Units and state layout\n\n"
       "SI, angles in radians. `y[UT_STATE_DIM]` is the measured state, indices `UT_PX, UT_PZ, "
       "UT_VX, UT_VZ, UT_THETA, UT_Q`: horizontal and vertical position (m, z up), velocities "
       "(m/s), pitch angle (rad) and pitch rate (rad/s). `t` is flight time in s from the start "
       "of the scenario (the plan's t = 0); the oscillation phase is w t, so keep the clock "
       "running.\n\n";
  s += "## Call sequence\n\n"
       "```c\nut_law_state state;\nut_law_init(&state);\n"
       "every 1/UT_CONTROL_RATE_HZ s:  /* " + std::string(rate) + " */\n"
       "  ut_command c;\n  ut_law_step(&state, t, y, &c);\n"
       "  servo_write(c.delta);        /* rad, held until the next call */\n```\n\n"
       "`c.delta` is the gimbal angle to command and hold until the next call. `main.c` is a "
       "minimal example: `cc -std=c99 main.c unthrottled_law.c -lm`.\n";
  return s;
}

}  // namespace unthrottled::c_text
