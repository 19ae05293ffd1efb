// The compressed Hermite-Simpson form of the planar transcription (compressed_transcription.h):
// its model hooks, the instantiation, and what every compressed form shares (the schedule
// cache, the numbering of a sparse pattern).
#include "unthrottled/planner/compressed_transcription.h"

#include "unthrottled/planner/compressed_form_impl.h"
#include "unthrottled/planner/transcription_detail.h"

namespace unthrottled {

using namespace planner_detail;  // NOLINT: the per-point functions of transcription_detail.h

PlanProblem CompressionModel<Transcription>::separated_problem(const PlanProblem& problem) {
  if (problem.settings.transcription != TranscriptionMethod::kHermiteSimpson)
    throw std::invalid_argument("planner: the compressed form is a Hermite-Simpson form");
  if (problem.motor)
    throw std::invalid_argument(
        "planner: the compressed Hermite-Simpson form has no motor phase (use "
        "hermite_simpson_separated or hermite_simpson with a motor)");
  PlanProblem p = problem;
  p.settings.hermite_simpson_form = HermiteSimpsonForm::kSeparated;
  return p;
}

std::vector<int> CompressionModel<Transcription>::dynamics_columns(const Transcription& separated, int row) {
  const Vehicle& v = separated.problem().vehicle;
  const JacobianBlock jac = point_jacobian(generic_state(), generic_input(), v, constant_propulsion(v));
  std::vector<int> columns;
  for (int j = 0; j < Transcription::kStride; ++j)
    if (jac(row, j) != 0.0) columns.push_back(j);
  return columns;
}

// The dynamics at a point, as the separated form evaluates them (transcription.cc), into
// the point values it reads: f, and the Jacobian blocks with `jacobian`.
namespace {
void evaluate_point(const Transcription& separated, int j, const double* block, bool jacobian, PointValues* points) {
  const Vehicle& v = separated.problem().vehicle;
  const PropulsionDerivatives& p = points->propulsion[j];
  const Eigen::Map<const State> x(block);
  const Eigen::Map<const Input> u(block + kStateDim);
  points->f[j] = averaged_dynamics<double, double>(x, u, v, {p.thrust, p.mass, p.inertia});
  if (jacobian) points->jacobian[j] = point_jacobian(x, u, v, p);
}
}  // namespace

void CompressionModel<Transcription>::begin_points(const Transcription& separated, const double* y, int node_stride,
                                                   bool jacobian, PointValues* points, std::vector<double>* f_nodes) {
  const int segments = separated.segments(), point_count = 2 * segments + 1;
  points->propulsion.assign(point_count, constant_propulsion(separated.problem().vehicle));
  points->f.resize(point_count);
  points->jacobian.resize(jacobian ? point_count : 0);
  points->f_tau.clear();
  f_nodes->resize(kStateDim * (segments + 1));
  for (int k = 0; k <= segments; ++k) {
    evaluate_point(separated, 2 * k, y + node_stride * k, jacobian, points);
    Eigen::Map<State>(f_nodes->data() + kStateDim * k) = points->f[2 * k];
  }
}

void CompressionModel<Transcription>::finish_points(const Transcription& separated, const std::vector<double>& z,
                                                    bool jacobian, PointValues* points) {
  for (int k = 0; k < separated.segments(); ++k)
    evaluate_point(separated, 2 * k + 1, z.data() + Transcription::kStride * (2 * k + 1), jacobian, points);
}

template class CompressedForm<Transcription>;

std::shared_ptr<const CompressedSchedules> CompressedScheduleCache::find_or_build(
    const std::vector<int>& key, const std::function<std::shared_ptr<const CompressedSchedules>()>& build) {
  constexpr std::size_t kKept = 4;
  const auto hit = std::find_if(kept_.begin(), kept_.end(), [&](const Entry& e) { return e.key == key; });
  if (hit != kept_.end()) {
    std::rotate(hit, hit + 1, kept_.end());
    return kept_.back().schedules;
  }
  if (kept_.size() == kKept) kept_.erase(kept_.begin());
  kept_.push_back({key, build()});
  return kept_.back().schedules;
}

namespace planner_detail {

// Keys bucketed by row (counting sort), each row's few sorted by column.
std::vector<int> number_keys(const std::vector<std::pair<int, int>>& keys, std::vector<int>* rows,
                             std::vector<int>* cols) {
  int row_count = 0;
  for (const auto& k : keys) row_count = std::max(row_count, k.first + 1);
  std::vector<int> start(row_count + 1, 0);
  for (const auto& k : keys) ++start[k.first + 1];
  for (int r = 0; r < row_count; ++r) start[r + 1] += start[r];
  std::vector<int> order(keys.size()), next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < keys.size(); ++i) order[next[keys[i].first]++] = static_cast<int>(i);
  std::vector<int> number(keys.size());
  rows->clear();
  cols->clear();
  for (int r = 0; r < row_count; ++r) {
    const auto first = order.begin() + start[r], last = order.begin() + start[r + 1];
    std::stable_sort(first, last, [&](int a, int b) { return keys[a].second < keys[b].second; });
    for (auto it = first; it != last; ++it) {
      if (it == first || keys[*it].second != keys[*(it - 1)].second) {
        rows->push_back(r);
        cols->push_back(keys[*it].second);
      }
      number[*it] = static_cast<int>(rows->size()) - 1;
    }
  }
  return number;
}

}  // namespace planner_detail
}  // namespace unthrottled
