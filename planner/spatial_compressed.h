// The compressed Hermite-Simpson form (compressed_transcription.h) of the spatial
// transcription (spatial_transcription.h): the midpoint states [p, v, s, psi, w] from the
// Hermite interpolant of the nodes, the Simpson defects and the midpoint inputs kept; the
// separated form's pz >= 0 on the midpoints becomes a row, the tilt cone stays a row on x_m.
#pragma once

#include <vector>

#include "unthrottled/planner/compressed_transcription.h"
#include "unthrottled/planner/spatial_transcription.h"

namespace unthrottled {

template <>
struct CompressionModel<spatial::Transcription> {
  using Problem = spatial::PlanProblem;
  static constexpr int kState = spatial::kPlanStateDim;
  static constexpr int kInputs = spatial::Transcription::kPlanInputs;
  static spatial::PlanProblem separated_problem(const spatial::PlanProblem& problem);
  static std::vector<int> dynamics_columns(const spatial::Transcription& separated, int row) {
    return separated.dynamics_columns(row);
  }
  static void begin_points(const spatial::Transcription& separated, const double* y, int node_stride, bool jacobian,
                           PointValues* points, std::vector<double>* f_nodes);
  static void finish_points(const spatial::Transcription& separated, const std::vector<double>& z, bool jacobian,
                            PointValues* points) {
    separated.evaluate_points(z.data(), jacobian, points);
  }
  static double node_jacobian(const spatial::Transcription& separated, const PointValues& points, int point, int row,
                              int col) {
    return separated.dynamics_derivative(points, point, row, col);
  }
  static const char* state_name(int component) { return spatial::plan_state::kNames[component]; }
};

extern template class CompressedForm<spatial::Transcription>;

namespace spatial {
using CompressedTranscription = CompressedForm<Transcription>;
}  // namespace spatial

}  // namespace unthrottled
