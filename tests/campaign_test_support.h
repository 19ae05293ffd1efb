// Shared campaign test helper: a Dispersions with every spread zero, from which a test
// switches on the one dispersion it examines.
#pragma once

#include "unthrottled/campaign/dispersions.h"

namespace unthrottled::testing {

/// Every spread zero (a run is then the nominal flight), the full model.
inline Dispersions no_dispersions() {
  Dispersions d;
  d.thrust_scale = d.mass_scale = d.inertia_scale = d.lever_arm_scale = 0.0;
  d.initial_state.setZero();
  d.actuator_natural_frequency_scale = d.actuator_damping_scale = 0.0;
  d.misalignment = 0.0;
  d.wind_force.setZero();
  d.sensor_noise.setZero();
  d.delay_max = 0.0;
  d.motor_thrust_scale = d.burn_time_stretch = d.ignition_delay = 0.0;
  d.model = DispersedModel::kFull;
  return d;
}

}  // namespace unthrottled::testing
