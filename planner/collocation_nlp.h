// The sparse NLP  min J(z)  s.t.  g_lo <= g(z) <= g_hi,  z_lo <= z <= z_hi  that a
// collocation of the landing problem poses to Ipopt: the interface the planner's Ipopt
// adapter solves. Implemented by Transcription (planner/transcription.h: separated
// Hermite-Simpson, trapezoidal) and CompressedTranscription (compressed Hermite-Simpson).
//
// Plan layout: a PlanResult's iterate (z, z_lower, z_upper, lambda) and a GuessTrajectory's
// raw iterate are in the separated layout of transcription.h (8 values per collocation
// point, then tf) whatever form was solved, so a plan looks the same to every user;
// nlp_guess() and to_plan_layout() convert between it and the NLP's own layout.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "unthrottled/planner/motor_phase.h"
#include "unthrottled/planner/plan_problem.h"

namespace unthrottled {

/// The dynamics at every collocation point for one z, shared by the constraint values, the
/// Jacobian and the Hessian at that z (Ipopt asks for them at the same iterate).
struct PointValues {
  using JacobianBlock = Eigen::Matrix<double, kStateDim, kStateDim + kInputDim>;
  std::vector<PropulsionDerivatives> propulsion;  ///< T, m, J and their tau derivatives
  std::vector<State> f;                           ///< averaged dynamics
  std::vector<JacobianBlock> jacobian;            ///< df/d[x, u], if asked for
  std::vector<State> f_tau;                       ///< df/dtau (motor only), with the Jacobian
  /// Compressed Hermite-Simpson only: the separated iterate (midpoint states from the
  /// nodes), and with the Jacobian the separated form's Jacobian values there and the
  /// derivatives of the separated iterate by the compressed one.
  std::vector<double> separated_z, separated_jacobian, chain;
  /// A model's own per-z values in its own layout (the spatial transcription's dynamics
  /// and their jets: spatial_transcription.h, evaluate_points).
  std::vector<double> model;
};

class CollocationNlp {
 public:
  virtual ~CollocationNlp() = default;

  virtual int variables() const = 0;
  virtual int constraints() const = 0;
  virtual void variable_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const = 0;
  virtual void constraint_bounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const = 0;

  virtual double objective(const double* z) const = 0;
  /// `points`: the point values at z with the Jacobian (or null: evaluated where needed).
  virtual void objective_gradient(const double* z, double* gradient,
                                  const PointValues* points = nullptr) const = 0;

  /// The point values at z: f always, the Jacobian blocks (and what the Jacobian and
  /// Hessian share) if `jacobian`.
  virtual void evaluate_points(const double* z, bool jacobian, PointValues* points) const = 0;
  /// g(z); `points` (from evaluate_points at this z) or evaluated here.
  virtual void constraint_values(const double* z, double* g,
                                 const PointValues* points = nullptr) const = 0;

  virtual int jacobian_nonzeros() const = 0;
  virtual void jacobian_structure(int* rows, int* cols) const = 0;
  /// `points` must hold the Jacobian at z (or be null: evaluated here).
  virtual void jacobian_values(const double* z, double* values,
                               const PointValues* points = nullptr) const = 0;

  /// Lower triangle of the Hessian of sigma J + lambda^T g.
  virtual int hessian_nonzeros() const = 0;
  virtual void hessian_structure(int* rows, int* cols) const = 0;
  /// `points` must hold the Jacobian at z (or be null: evaluated here).
  virtual void hessian_values(const double* z, double sigma, const double* lambda,
                              double* values, const PointValues* points = nullptr) const = 0;

  /// Starting point from a guess: its raw iterate (plan layout) if it has one of this
  /// problem's size, otherwise the samples interpolated at the points.
  virtual Eigen::VectorXd initial_point(const GuessTrajectory& guess) const = 0;

  virtual PlannedTrajectory trajectory(const double* z) const = 0;
  virtual double max_defect(const double* z) const = 0;
  /// Largest violation of a bound or constraint at z, and a readable name for it.
  double max_violation(const double* z, std::string* name) const;
  virtual std::string variable_name(int index, const double* z) const = 0;
  virtual std::string constraint_name(int row, const double* z) const = 0;

  /// The guess with its raw iterate and multipliers in this NLP's layout: `guess` itself
  /// where the layouts agree, else a converted copy in *storage.
  virtual const GuessTrajectory& nlp_guess(const GuessTrajectory& guess,
                                           GuessTrajectory* /*storage*/) const {
    return guess;
  }
  /// Converts a result's iterate and multipliers from this NLP's layout to the plan layout.
  virtual void to_plan_layout(PlanResult* /*result*/) const {}
};

class CompressedScheduleCache;  // compressed_transcription.h

/// The collocation the settings choose: Transcription, or CompressedTranscription for
/// Hermite-Simpson in the compressed form (planner/compressed_transcription.h), its
/// derivative schedules from `schedules` (the caller's, kept over the problems it builds;
/// null: built for this one). Throws std::invalid_argument for settings that cannot define
/// a problem.
std::unique_ptr<CollocationNlp> make_collocation(const PlanProblem& problem,
                                                 CompressedScheduleCache* schedules = nullptr);

}  // namespace unthrottled
