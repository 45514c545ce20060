// Fixed-size Cholesky factorisation and solve with plain bounded loops. Eigen's LLT::solve
// with a matrix right-hand side and its GEMM kernels keep a heap fallback for their blocking
// workspace (they reference malloc even for fixed sizes on arm-none-eabi), so the UKF uses
// these instead: A = Lo Loᵀ (lower), then X = A⁻¹ B by forward/back substitution.
#pragma once
#include <cmath>

#include "common/math/types.hpp"

namespace adcs::est {

/// Lower Cholesky factor of the symmetric matrix A (only the lower triangle is read).
/// Returns false (Lo unspecified) if A is not positive definite or not finite.
template <class T, int N>
bool cholesky_lower(const math::Mat<T, N, N>& A, math::Mat<T, N, N>& Lo) {
  Lo.setZero();
  for (int j = 0; j < N; ++j) {
    T d = A(j, j);
    for (int k = 0; k < j; ++k) d -= Lo(j, k) * Lo(j, k);
    if (!(d > T(0)) || !std::isfinite(d)) return false;
    const T ljj = std::sqrt(d);
    Lo(j, j) = ljj;
    for (int i = j + 1; i < N; ++i) {
      T s = A(i, j);
      for (int k = 0; k < j; ++k) s -= Lo(i, k) * Lo(j, k);
      Lo(i, j) = s / ljj;
    }
  }
  return true;
}

/// X = (Lo Loᵀ)⁻¹ B, column by column.
template <class T, int N, int K>
math::Mat<T, N, K> cholesky_solve(const math::Mat<T, N, N>& Lo, const math::Mat<T, N, K>& B) {
  math::Mat<T, N, K> X = B;
  for (int c = 0; c < K; ++c) {
    for (int i = 0; i < N; ++i) {  // Lo y = b
      T s = X(i, c);
      for (int k = 0; k < i; ++k) s -= Lo(i, k) * X(k, c);
      X(i, c) = s / Lo(i, i);
    }
    for (int i = N - 1; i >= 0; --i) {  // Loᵀ x = y
      T s = X(i, c);
      for (int k = i + 1; k < N; ++k) s -= Lo(k, i) * X(k, c);
      X(i, c) = s / Lo(i, i);
    }
  }
  return X;
}

}  // namespace adcs::est
