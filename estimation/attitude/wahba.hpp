// Wahba's problem by the SVD method with its covariance (seed 001 §5.2 Eq. 5.1–5.7, §6.2
// Eq. 6.7–6.9; Markley 1988, "Attitude determination using vector observations and the
// singular value decomposition", J. Astronaut. Sci. 36(3)).
//
//   B = Σ a_i b_i r_iᵀ = U Σ Vᵀ                               (Eq. 5.2/5.3, 6.7/6.8)
//   dcm_BN = A_opt = U diag(1, 1, det U det V) Vᵀ             (Eq. 5.6, 6.9)
//   P = U diag(1/(s2+s3), 1/(s3+s1), 1/(s1+s2)) Uᵀ            (Eq. 5.7) [rad^2]
//   s1 = Σ11, s2 = Σ22, s3 = det U det V Σ33
//
// Trust test (§6.2.3): not trusted when the sum of the elements of P exceeds 0.1. That sum
// is 3× the variance about the single axis (1,1,1)/√3, so it can miss an unobservable axis
// orthogonal to it; this implementation therefore also requires the largest eigenvalue of P
// (the largest diagonal entry above) to be ≤ the same threshold. Unlike the seed (which
// outputs the identity quaternion) an untrusted result keeps the computed q_BN and says so.
//
// Eigen's JacobiSVD on a fixed 3×3 matrix allocates nothing (EIGEN_NO_MALLOC holds).
#pragma once
#include <cstdint>

#include "common/math/quaternion.hpp"
#include "estimation/attitude/vector_observation.hpp"

namespace adcs::est {

template <class T>
struct WahbaSolution {
  math::Quat<T> q_BN;                           //!< attitude (identity only if not solvable)
  math::Mat3<T> P = math::Mat3<T>::Identity();  //!< [rad^2] rotation-error covariance, B axes
  T p_sum = T(0);          //!< sum of the elements of P (seed trust metric) [rad^2]
  T p_max = T(0);          //!< largest eigenvalue of P [rad^2]
  T loss = T(0);           //!< J(A_opt) = Σ a_i − trace(A Bᵀ) (Eq. 5.2) [-]
  std::uint8_t n_used = 0; //!< observations that entered B
  PointSolution status = PointSolution::TooFewVectors;
  bool trusted() const { return status == PointSolution::Trusted; }
};

constexpr int kWahbaMaxObservations = 8;  //!< bound on the loop (flight rule: bounded loops)

/// Solves Wahba's problem for up to kWahbaMaxObservations observations (invalid, zero or
/// non-finite ones are skipped; each vector is normalised). Not solvable with fewer than two.
template <class T>
WahbaSolution<T> wahba_svd(const VectorObservation<T>* obs, int count,
                           T trust_threshold = T(0.1));

}  // namespace adcs::est
