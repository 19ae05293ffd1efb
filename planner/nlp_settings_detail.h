// Internal to the planner: the settings Ipopt (ipopt_solver.cc) and the planner's own
// interior point (interior_point.cc) share, so both solve the same problem to the same ends.
#pragma once

namespace unthrottled::planner_detail {

/// The rows are held to this max |violation| (Ipopt's constr_viol_tol).
constexpr double kConstraintViolationTolerance = 1e-10;
/// Bounds are relaxed by this factor times max(1, |bound|) (bound_relax_factor); 1e-10 keeps
/// every inequality within 1e-8.
constexpr double kBoundRelaxFactor = 1e-10;
/// A cold start's barrier parameter (mu_init) and the smallest one (mu_min).
constexpr double kColdStartMu = 0.1, kMuMin = 1e-11;
/// The first Hessian regularization delta_w of the unpivoted LDL^T's KKT systems
/// (first_hessian_perturbation with ldl).
constexpr double kFirstHessianPerturbation = 1e-8;
/// The least-squares constraint multipliers start a cold solve only up to this max-norm, else
/// the multipliers start at 0 (constr_mult_init_max with ldl).
constexpr double kMultiplierStartMax = 100.0;

}  // namespace unthrottled::planner_detail
