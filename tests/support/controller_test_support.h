// The LQR weights the controller tests design their laws with: Q on
// [px, pz, vx, vz, theta, q] (attitude weighted 100), R on [delta_bar, dT].
#pragma once

#include "unthrottled/sim/state.h"

namespace unthrottled::testing {

inline const State kQ = (State() << 1, 1, 1, 100, 1, 0.1).finished();
inline const Input kR(10, 1);

}  // namespace unthrottled::testing
