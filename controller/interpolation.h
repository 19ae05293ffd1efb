// The interpolation of sampled references, shared by the planar and the spatial lander: the
// segment holding a time, cubic Hermite between samples with their derivatives (the
// planner's Hermite-Simpson representation of the state), linear between samples (its
// input). Templated on the vector so both models' states and inputs use one copy.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace unthrottled {

/// Index k of the segment [t_k, t_k+1] holding `time` (clamped to the first/last segment).
std::size_t segment_index(const std::vector<double>& t, double time);

/// Where `time` falls in the sample times: segment k, its length h and s = (time - t_k) / h.
struct SegmentPosition {
  std::size_t k = 0;
  double h = 0.0;
  double s = 0.0;
};

SegmentPosition segment_position(const std::vector<double>& t, double time);

/// The cubic Hermite interpolant of samples x with derivatives xdot at `p`.
template <class Vector>
Vector cubic_hermite(const std::vector<Vector>& x, const std::vector<Vector>& xdot,
                     const SegmentPosition& p) {
  const std::size_t k = p.k;
  const double h = p.h, s = p.s, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * x[k] + (s3 - 2 * s2 + s) * h * xdot[k] +
         (-2 * s3 + 3 * s2) * x[k + 1] + (s3 - s2) * h * xdot[k + 1];
}

/// The linear interpolant of samples u at `p`.
template <class Vector>
Vector linear_between(const std::vector<Vector>& u, const SegmentPosition& p) {
  return (1 - p.s) * u[p.k] + p.s * u[p.k + 1];
}

/// Throws std::invalid_argument ("reference: ...") when the state and input samples do not
/// match the times in number, there are fewer than 2, or time is not strictly increasing.
void check_reference_samples(const std::vector<double>& t, std::size_t states, std::size_t inputs);

}  // namespace unthrottled
