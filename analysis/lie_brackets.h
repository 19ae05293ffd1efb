// Lie brackets of vector fields by nested forward automatic differentiation, and the
// Kalman matrix of a linearization: the one mechanism behind the planar and the spatial
// controllability analyses (controllability.h, spatial_controllability.h). A field is a
// functor with `template <typename Scalar> Vec<N, Scalar> operator()(const Vec<N, Scalar>&)`;
// [a, b] = Db a - Da b is itself such a field, so brackets nest, each level adding one level
// of AD to the fields inside it.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <type_traits>

namespace unthrottled::detail {

/// The constant c as Scalar: a double, or a (nested) AutoDiffScalar with zero derivatives
/// (nested AutoDiffScalar has no converting constructor from double beyond one level).
template <typename Scalar>
struct Constant {
  static Scalar make(double c) { return Scalar(c); }
};
template <typename Derivatives>
struct Constant<Eigen::AutoDiffScalar<Derivatives>> {
  static Eigen::AutoDiffScalar<Derivatives> make(double c) {
    using Inner = typename Derivatives::Scalar;
    Derivatives d;
    for (Eigen::Index j = 0; j < d.size(); ++j) d[j] = Constant<Inner>::make(0.0);
    return Eigen::AutoDiffScalar<Derivatives>(Constant<Inner>::make(c), d);
  }
};
template <typename Scalar>
Scalar constant(double c) {
  return Constant<Scalar>::make(c);
}

/// An AutoDiffScalar nested three or more deep: its Real type is itself an AutoDiffScalar
/// that a double does not convert to, so Eigen's double * x overloads do not apply.
template <typename DerType>
using PlainAutoDiff =
    Eigen::AutoDiffScalar<typename Eigen::internal::remove_all<DerType>::type::PlainObject>;
template <typename DerType>
inline constexpr bool kDeepAutoDiff = !std::is_convertible_v<
    double, typename Eigen::NumTraits<typename PlainAutoDiff<DerType>::Scalar>::Real>;

}  // namespace unthrottled::detail

namespace Eigen {
// double (op) x and x (op) double for deeply nested x (third derivatives of full_dynamics, whose constant
// coefficients are doubles): lift the double to a constant of x's type. Found by ADL.
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator*(double a, const AutoDiffScalar<DerType>& b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return unthrottled::detail::constant<Plain>(a) * Plain(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator*(const AutoDiffScalar<DerType>& a, double b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return Plain(a) * unthrottled::detail::constant<Plain>(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator+(double a, const AutoDiffScalar<DerType>& b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return unthrottled::detail::constant<Plain>(a) + Plain(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator+(const AutoDiffScalar<DerType>& a, double b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return Plain(a) + unthrottled::detail::constant<Plain>(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator-(double a, const AutoDiffScalar<DerType>& b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return unthrottled::detail::constant<Plain>(a) - Plain(b);
}
template <typename DerType,
          std::enable_if_t<unthrottled::detail::kDeepAutoDiff<DerType>, int> = 0>
unthrottled::detail::PlainAutoDiff<DerType> operator-(const AutoDiffScalar<DerType>& a, double b) {
  using Plain = unthrottled::detail::PlainAutoDiff<DerType>;
  return Plain(a) - unthrottled::detail::constant<Plain>(b);
}
}  // namespace Eigen

namespace unthrottled::lie {

template <int N, typename Scalar>
using Vec = Eigen::Matrix<Scalar, N, 1>;
template <int N, typename Scalar>
using Mat = Eigen::Matrix<Scalar, N, N>;

/// Value and Jacobian of a field at s by one level of forward AD over Scalar, for a field
/// that depends on the last K coordinates only (the leading N - K columns are 0 and not
/// differentiated: fewer derivatives, so nested levels stay within Eigen's stack limit).
template <int N, int K = N, class Field, typename Scalar>
void value_and_jacobian(const Field& field, const Vec<N, Scalar>& s, Vec<N, Scalar>* value,
                        Mat<N, Scalar>* jacobian) {
  static_assert(K >= 1 && K <= N);
  constexpr int kFirst = N - K;
  using Dual = Eigen::AutoDiffScalar<Vec<K, Scalar>>;
  Vec<N, Dual> sd;
  for (int i = 0; i < N; ++i) {
    Vec<K, Scalar> seed;
    for (int j = 0; j < K; ++j) seed[j] = detail::constant<Scalar>(i == kFirst + j ? 1.0 : 0.0);
    sd[i] = Dual(s[i], seed);
  }
  const Vec<N, Dual> fd = field(sd);
  for (int i = 0; i < N; ++i) {
    (*value)[i] = fd[i].value();
    for (int j = 0; j < kFirst; ++j) (*jacobian)(i, j) = detail::constant<Scalar>(0.0);
    for (int j = 0; j < K; ++j) (*jacobian)(i, kFirst + j) = fd[i].derivatives()[j];
  }
}

/// [a, b](s) = Db(s) a(s) - Da(s) b(s) on R^N, a and b depending on the last K coordinates
/// only (then so does the bracket).
template <int N, int K, class A, class B>
struct Bracket {
  A a;
  B b;
  template <typename Scalar>
  Vec<N, Scalar> operator()(const Vec<N, Scalar>& s) const {
    Vec<N, Scalar> va, vb;
    Mat<N, Scalar> ja, jb;
    value_and_jacobian<N, K>(a, s, &va, &ja);
    value_and_jacobian<N, K>(b, s, &vb, &jb);
    return jb * va - ja * vb;
  }
};

template <int N, int K = N, class A, class B>
Bracket<N, K, A, B> bracket(const A& a, const B& b) {
  return Bracket<N, K, A, B>{a, b};
}

/// The constant field e_k.
template <int N>
struct UnitField {
  int k = 0;
  template <typename Scalar>
  Vec<N, Scalar> operator()(const Vec<N, Scalar>& /*s*/) const {
    Vec<N, Scalar> g;
    for (int i = 0; i < N; ++i) g[i] = detail::constant<Scalar>(i == k ? 1.0 : 0.0);
    return g;
  }
};

/// The Kalman matrix [B, AB, ..., A^(N-1) B] (column blocks of M, one per power).
template <int N, int M>
Eigen::Matrix<double, N, N * M> kalman_matrix(const Mat<N, double>& a,
                                              const Eigen::Matrix<double, N, M>& b) {
  Eigen::Matrix<double, N, N * M> k;
  Eigen::Matrix<double, N, M> block = b;
  for (int i = 0; i < N; ++i) {
    k.template middleCols<M>(i * M) = block;
    block = a * block;
  }
  return k;
}

}  // namespace unthrottled::lie
