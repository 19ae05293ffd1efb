// Mean-thrust factor of sinusoidal gimbal oscillation (paper eqs. 21-29).
// Oscillating delta = A sin(w t) + delta_bar scales the mean thrust by a(A) <= 1:
// exactly J0(A) (`kBessel`), or the paper's approximation (1 + cos A)/2 (`kPaper`).
#pragma once

namespace unthrottled {

enum class ThrustFactorModel { kPaper, kBessel };

/// a(A): mean thrust over one period divided by T, for amplitude A in rad (eq. 25).
double thrust_factor(double amplitude, ThrustFactorModel model);

/// da/dA at amplitude A.
double thrust_factor_derivative(double amplitude, ThrustFactorModel model);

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
