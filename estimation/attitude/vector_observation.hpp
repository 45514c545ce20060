// A pair of directions for single-point attitude determination (Wahba, TRIAD):
// the measured direction in the body frame B and the modelled one in the inertial frame N.
#pragma once
#include <cstdint>

#include "common/math/types.hpp"

namespace adcs::est {

template <class T>
struct VectorObservation {
  math::Vec3<T> b_B = math::Vec3<T>::Zero();  //!< [any unit] measured direction, B components
  math::Vec3<T> r_N = math::Vec3<T>::Zero();  //!< [any unit] modelled direction, N components
  T weight = T(1);                            //!< [1/rad^2] a_i = σ_i^-2 (seed 001 §6.2.2)
  bool valid = false;                         //!< false: not available (eclipse, sensor fault)
};

/// Why a single-point solution is absent or not to be trusted (telemetry code).
enum class PointSolution : std::uint8_t {
  Trusted = 0,      //!< covariance test passed
  NotTrusted,       //!< solved, but covariance too large (near-parallel vectors)
  TooFewVectors,    //!< fewer than two valid, finite, non-zero vectors (e.g. eclipse)
  Degenerate,       //!< vectors (anti)parallel or SVD failed: no unique attitude
};

}  // namespace adcs::est
