// The monodromy matrix M = d x(Pi) / d x(0) of a periodic orbit of the RK4 one-period map,
// three ways (paper Sec. 1.4.2, 3.3), and its Floquet multipliers mu = eig(M) and exponents
// ln(mu) / Pi. Templated on the system (6-state full/averaged loops, 8-state actuator loop).
#pragma once

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "unthrottled/analysis/periodic_orbit.h"

namespace unthrottled {

enum class MonodromyMethod {
  kPaper,        ///< forward differences, eps = 0.1 of each coordinate's peak-to-peak
  kCentral,      ///< central differences with a small step
  kVariational,  ///< exact Jacobian of the RK4 map (variational_map)
};

const char* to_string(MonodromyMethod method);
/// Parses "paper" | "central" | "variational"; returns false on anything else.
bool parse_monodromy_method(const std::string& word, MonodromyMethod* method);

/// max - min of each coordinate over the samples of one period.
template <class Vector>
Vector peak_to_peak(const std::vector<Vector>& samples) {
  Vector lo = samples.front(), hi = samples.front();
  for (const Vector& s : samples) {
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  return hi - lo;
}

/// The paper's monodromy: column i = (P(x0 + d_i e_i) - P(x0)) / d_i with
/// d_i = eps * peak_to_peak_i. A coordinate whose peak-to-peak is below
/// 1e-8 (1 + |x0_i|) (e.g. every coordinate of an equilibrium) uses
/// d_i = fallback * (1 + |x0_i|) instead. First-order accurate in d_i.
template <class System>
typename System::Matrix monodromy_paper(const System& system, const PeriodGrid& grid,
                                        const typename System::Vector& x0,
                                        const typename System::Vector& peak_to_peak,
                                        double eps = 0.1, double fallback = 1e-4) {
  using Vector = typename System::Vector;
  using Matrix = typename System::Matrix;
  const Vector base = stroboscopic_map(system, grid, x0);
  Matrix m;
  for (int i = 0; i < System::kDim; ++i) {
    const double scale = 1.0 + std::abs(x0[i]);
    const double d = peak_to_peak[i] > 1e-8 * scale ? eps * peak_to_peak[i] : fallback * scale;
    Vector xp = x0;
    xp[i] += d;
    m.col(i) = (stroboscopic_map(system, grid, xp) - base) / d;
  }
  return m;
}

/// Central differences: column i = (P(x0 + d_i e_i) - P(x0 - d_i e_i)) / (2 d_i),
/// d_i = eps (1 + |x0_i|). Error O(d^2) from truncation plus O(1e-16 / d) from rounding;
/// eps = 1e-5 balances them near 1e-9 relative for this lander.
template <class System>
typename System::Matrix monodromy_central(const System& system, const PeriodGrid& grid,
                                          const typename System::Vector& x0,
                                          double eps = 1e-5) {
  using Vector = typename System::Vector;
  using Matrix = typename System::Matrix;
  Matrix m;
  for (int i = 0; i < System::kDim; ++i) {
    const double d = eps * (1.0 + std::abs(x0[i]));
    Vector xp = x0, xm = x0;
    xp[i] += d;
    xm[i] -= d;
    m.col(i) = (stroboscopic_map(system, grid, xp) - stroboscopic_map(system, grid, xm)) /
               (2.0 * d);
  }
  return m;
}

/// The exact Jacobian of the RK4 one-period map at x0 (variational_map).
template <class System>
typename System::Matrix monodromy_variational(const System& system, const PeriodGrid& grid,
                                              const typename System::Vector& x0) {
  typename System::Matrix m;
  variational_map(system, grid, x0, &m);
  return m;
}

/// M by `method`; `peak_to_peak` is only used by kPaper.
template <class System>
typename System::Matrix monodromy_matrix(const System& system, const PeriodGrid& grid,
                                         const typename System::Vector& x0,
                                         const typename System::Vector& peak_to_peak,
                                         MonodromyMethod method) {
  switch (method) {
    case MonodromyMethod::kPaper: return monodromy_paper(system, grid, x0, peak_to_peak);
    case MonodromyMethod::kCentral: return monodromy_central(system, grid, x0);
    case MonodromyMethod::kVariational: break;
  }
  return monodromy_variational(system, grid, x0);
}

/// Floquet multipliers eig(M), sorted by magnitude, descending (ties: by imaginary part,
/// descending, so conjugate pairs come out as +i, -i).
Eigen::VectorXcd floquet_multipliers(const Eigen::MatrixXd& monodromy);

/// Floquet exponents ln(mu) / Pi (principal branch of the complex logarithm), 1/s.
Eigen::VectorXcd floquet_exponents(const Eigen::VectorXcd& multipliers, double period);

}  // namespace unthrottled
