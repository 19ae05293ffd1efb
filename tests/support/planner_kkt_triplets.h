// The KKT tests' input: a symmetric matrix as MA27 triplets, listed in either triangle with
// split duplicates, and the dense matrix they stand for.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <random>
#include <vector>

namespace unthrottled::kkt {

// A symmetric matrix as MA27 triplets (1-based), plus the dense matrix they stand for.
struct Triplets {
  int n = 0;
  std::vector<int> irn, jcn;
  std::vector<double> a;
  Eigen::MatrixXd dense;
  int nz() const { return static_cast<int>(a.size()); }
  // Adds v at (i, j) and (j, i) of the dense matrix, listed in a random triangle, and
  // sometimes split into two duplicate triplets.
  void add(int i, int j, double v, std::mt19937& rng) {
    const bool upper = std::bernoulli_distribution(0.5)(rng);
    const bool split = std::bernoulli_distribution(0.2)(rng);
    const int r = upper ? std::min(i, j) : std::max(i, j), c = i + j - r;
    for (double part : split ? std::vector<double>{0.3 * v, 0.7 * v} : std::vector<double>{v}) {
      irn.push_back(r + 1);
      jcn.push_back(c + 1);
      a.push_back(part);
    }
    dense(i, j) += v;
    if (i != j) dense(j, i) += v;
  }
};

}  // namespace unthrottled::kkt
