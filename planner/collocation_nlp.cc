// What every collocation shares: the choice of form, and the largest violation at a point.
#include "unthrottled/planner/collocation_nlp.h"

#include <algorithm>

#include "unthrottled/planner/compressed_transcription.h"
#include "unthrottled/planner/transcription.h"

namespace unthrottled {

std::unique_ptr<CollocationNlp> make_collocation(const PlanProblem& problem,
                                                 CompressedScheduleCache* schedules) {
  const PlannerSettings& s = problem.settings;
  const bool compressed =
      s.transcription == TranscriptionMethod::kHermiteSimpson &&
      (s.hermite_simpson_form == HermiteSimpsonForm::kCompressed ||
       (s.hermite_simpson_form == HermiteSimpsonForm::kAuto && !problem.motor));
  if (compressed) return std::make_unique<CompressedTranscription>(problem, schedules);
  return std::make_unique<Transcription>(problem);
}

double CollocationNlp::max_violation(const double* z, std::string* name) const {
  Eigen::VectorXd zl, zu, gl, gu;
  variable_bounds(&zl, &zu);
  constraint_bounds(&gl, &gu);
  std::vector<double> g(constraints());
  constraint_values(z, g.data());
  double worst = 0.0;
  int worst_index = -1;
  bool worst_is_row = false;
  for (int i = 0; i < variables(); ++i) {
    const double e = std::max(zl[i] - z[i], z[i] - zu[i]);
    if (e > worst) worst = e, worst_index = i, worst_is_row = false;
  }
  for (int r = 0; r < constraints(); ++r) {
    const double e = std::max(gl[r] - g[r], g[r] - gu[r]);
    if (e > worst) worst = e, worst_index = r, worst_is_row = true;
  }
  if (name) {
    if (worst_index < 0) *name = "none";
    else *name = worst_is_row ? constraint_name(worst_index, z) : variable_name(worst_index, z);
  }
  return worst;
}

}  // namespace unthrottled
