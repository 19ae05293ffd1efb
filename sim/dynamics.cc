#include "unthrottled/sim/dynamics.h"

namespace unthrottled {

void full_dynamics_jacobian(const State& x, double delta, const Vehicle& v, StateMatrix* a,
                            State* b) {
  const double angle = delta - x[state::kTheta];
  const double accel = v.thrust / v.mass;
  const double s = std::sin(angle);
  const double c = std::cos(angle);
  a->setZero();
  (*a)(state::kPx, state::kVx) = 1.0;
  (*a)(state::kPz, state::kVz) = 1.0;
  (*a)(state::kVx, state::kTheta) = -accel * c;
  (*a)(state::kVz, state::kTheta) = accel * s;
  (*a)(state::kTheta, state::kQ) = 1.0;
  b->setZero();
  (*b)[state::kVx] = accel * c;
  (*b)[state::kVz] = -accel * s;
  (*b)[state::kQ] = (v.thrust * v.lever_arm / v.inertia) * std::cos(delta);
}

void averaged_dynamics_jacobian(const State& x, const Input& u, const Vehicle& v,
                                StateMatrix* a, InputMatrix* b) {
  const double delta_bar = u[input::kDeltaBar];
  const double mean_thrust = v.thrust + u[input::kThrustIncrement];
  const double angle = delta_bar - x[state::kTheta];
  const double s = std::sin(angle);
  const double c = std::cos(angle);
  const double accel = mean_thrust / v.mass;
  a->setZero();
  (*a)(state::kPx, state::kVx) = 1.0;
  (*a)(state::kPz, state::kVz) = 1.0;
  (*a)(state::kVx, state::kTheta) = -accel * c;
  (*a)(state::kVz, state::kTheta) = accel * s;
  (*a)(state::kTheta, state::kQ) = 1.0;
  b->setZero();
  (*b)(state::kVx, input::kDeltaBar) = accel * c;
  (*b)(state::kVz, input::kDeltaBar) = -accel * s;
  (*b)(state::kQ, input::kDeltaBar) = (mean_thrust * v.lever_arm / v.inertia) * std::cos(delta_bar);
  (*b)(state::kVx, input::kThrustIncrement) = s / v.mass;
  (*b)(state::kVz, input::kThrustIncrement) = c / v.mass;
  (*b)(state::kQ, input::kThrustIncrement) = (v.lever_arm / v.inertia) * std::sin(delta_bar);
}

}  // namespace unthrottled
