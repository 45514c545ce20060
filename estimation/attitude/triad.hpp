// TRIAD (Black 1964; Shuster & Oh 1981, J. Guid. Control 4(1)): attitude from two directions,
// the first one (the more accurate) exactly matched. With t1 = b1, t2 = b1×b2/|b1×b2|,
// t3 = t1×t2 in B and the same in N: dcm_BN = [t1 t2 t3]_B [t1 t2 t3]_Nᵀ.
// The angle between the two vectors must exceed min_angle_rad in both frames.
#pragma once
#include "common/math/quaternion.hpp"
#include "estimation/attitude/vector_observation.hpp"

namespace adcs::est {

template <class T>
struct TriadSolution {
  math::Quat<T> q_BN;  //!< attitude (identity if not solvable)
  PointSolution status = PointSolution::TooFewVectors;
  bool valid() const { return status == PointSolution::Trusted; }
};

template <class T>
TriadSolution<T> triad(const VectorObservation<T>& primary, const VectorObservation<T>& secondary,
                       T min_angle_rad = T(0.0872664626));  // 5°

}  // namespace adcs::est
