// Mean-thrust factor of sinusoidal gimbal oscillation (paper eqs. 21-29).
// Oscillating delta = A sin(w t) + delta_bar scales the mean thrust by a(A) <= 1:
// exactly J0(A) (`kBessel`), or the paper's approximation (1 + cos A)/2 (`kPaper`). A
// conical oscillation of a two-axis gimbal (sim/gimbal_oscillation.h) scales it by cos A
// (`kCosine`) at every instant.
//
// Pitch swing. The paper's factor takes the thrust direction delta - theta to swing by the
// commanded A alone. The oscillating torque (T l / J) sin(delta) also swings the body, in
// antiphase with delta (theta'' = (T l / J) sin(delta)), and the law's feedback on that
// swing changes delta itself; the thrust direction then swings by g A, and the mean thrust
// factor is a(g A). controller/pitch_swing.h gives g of a closed loop; g = 1 is the paper's
// model (docs/model.md).
#pragma once

namespace unthrottled {

/// The function a(.) of the thrust-direction amplitude.
enum class ThrustFactorShape { kPaper, kBessel, kCosine };

/// A mean-thrust factor model: its shape and the amplitude gain g of the thrust direction
/// (1: the paper's model). A bare shape converts to the model with g = 1.
struct ThrustFactorModel {
  static constexpr ThrustFactorShape kPaper = ThrustFactorShape::kPaper;
  static constexpr ThrustFactorShape kBessel = ThrustFactorShape::kBessel;
  static constexpr ThrustFactorShape kCosine = ThrustFactorShape::kCosine;
  constexpr ThrustFactorModel(ThrustFactorShape s = kPaper, double gain = 1.0)  // NOLINT: implicit
      : shape(s), amplitude_gain(gain) {}
  ThrustFactorShape shape;
  double amplitude_gain;  ///< g: thrust-direction amplitude per commanded amplitude, > 0
};

/// s = T l / (J (2 pi nu)^2): the open-loop pitch swing per gimbal amplitude at frequency nu.
double pitch_swing_ratio(double thrust, double lever_arm, double inertia, double nu_hz);

/// a(A) = shape(g A): mean thrust over one period divided by T, for commanded amplitude A
/// in rad (eq. 25).
double thrust_factor(double amplitude, ThrustFactorModel model);

/// da/dA at amplitude A.
double thrust_factor_derivative(double amplitude, ThrustFactorModel model);

/// d^2a/dA^2 at amplitude A.
double thrust_factor_second_derivative(double amplitude, ThrustFactorModel model);

/// A(dT): the amplitude whose mean thrust is T + dT, i.e. a(A) = 1 + dT/T (eq. 26).
/// dT in [thrust_increment_min(T, A_max), 0] maps to A in [0, A_max]; values above 0
/// give 0. For kBessel J0 is inverted by Newton's method to machine precision.
double oscillation_amplitude(double thrust_increment, double thrust, ThrustFactorModel model);

/// dA/d(dT) at dT < 0 (unbounded as dT -> 0-).
double oscillation_amplitude_derivative(double thrust_increment, double thrust,
                                        ThrustFactorModel model);

/// dT_min = T (a(A_max) - 1) <= 0: the most the oscillation can lower the thrust (eq. 27).
double thrust_increment_min(double thrust, double amplitude_max, ThrustFactorModel model);

/// Upper end of the hover-capable thrust-to-weight interval (1, 1/a(A_max)) (eq. 29).
double max_thrust_to_weight(double amplitude_max, ThrustFactorModel model);

}  // namespace unthrottled
