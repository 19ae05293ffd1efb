// The compressed Hermite-Simpson form of the spatial transcription (spatial_compressed.h).
#include "unthrottled/planner/spatial_compressed.h"

#include "unthrottled/planner/compressed_form_impl.h"

namespace unthrottled {

spatial::PlanProblem CompressionModel<spatial::Transcription>::separated_problem(const spatial::PlanProblem& problem) {
  if (problem.settings.transcription != TranscriptionMethod::kHermiteSimpson)
    throw std::invalid_argument("planner: the compressed form is a Hermite-Simpson form");
  if (problem.motor)
    throw std::invalid_argument(
        "planner: the compressed Hermite-Simpson form has no motor phase (use hermite_simpson with a motor)");
  spatial::PlanProblem p = problem;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  return p;
}

void CompressionModel<spatial::Transcription>::begin_points(const spatial::Transcription& separated, const double* y,
                                                            int node_stride, bool /*jacobian*/,
                                                            PointValues* /*points*/, std::vector<double>* f_nodes) {
  // The nodes' f only: finish_points evaluates every point of z, as the separated form does.
  const int segments = separated.segments();
  f_nodes->resize(kState * (segments + 1));
  for (int k = 0; k <= segments; ++k)
    Eigen::Map<spatial::PlanState>(f_nodes->data() + kState * k) = separated.point_rate(y + node_stride * k);
}

template class CompressedForm<spatial::Transcription>;

}  // namespace unthrottled
