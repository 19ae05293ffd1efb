// The settings of in-flight guidance (the scenario's `guidance:` section): how often the
// landing is re-planned, how long a re-plan takes to become active, when re-planning
// stops, and the estimator. SI units.
#pragma once

#include "unthrottled/guidance/ignition_estimator.h"
#include "unthrottled/guidance/thrust_estimator.h"

namespace unthrottled {

struct GuidanceSettings {
  double rate_hz = 2.0;          ///< re-plans per second
  /// s, first re-plan (the estimator needs some flight first); with a solid motor the first
  /// re-plan is instead at the ignition fit (in_flight_guidance.h)
  double start_time = 0.5;
  /// s: a re-plan started at t_r from the state measured then becomes the law's reference
  /// at t_r + latency, from the state predicted for that moment. A fixed, configured
  /// figure: the flight never depends on the measured solve time.
  double latency = 0.05;
  int segments = 20;             ///< N of each re-plan
  int max_iterations = 60;       ///< a re-plan not solved within this many fails
  double tolerance = 1e-6;       ///< Ipopt tol of a re-plan
  double min_altitude = 0.3;     ///< m: no re-plan below this measured altitude
  double min_time_to_go = 0.5;   ///< s: no re-plan closer than this to the planned touchdown
  /// s: a re-plan may move the touchdown by at most this from the pre-flight plan's (the
  /// horizon shrinks with flight time; it never slides forward as a receding one would).
  double touchdown_slack = 0.5;
  bool estimate = true;          ///< false: re-plan with the nominal model
  /// Solid motors: the pre-flight plan, whose ignition the flight commands, is solved for
  /// the motor's T(t) scaled by this (< 1: a weak design motor lit earlier, leaving the
  /// nominal one thrust to shed, which the law can, where a weak one has none to gain); the
  /// law, the estimator and the re-plans keep the nominal motor.
  double design_thrust_scale = 1.0;
  EstimatorSettings estimator;
  IgnitionSettings ignition;  ///< solid motors: when the motor lit, from the measured vz
};

}  // namespace unthrottled
