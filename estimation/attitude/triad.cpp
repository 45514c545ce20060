#include "estimation/attitude/triad.hpp"

#include <cmath>

namespace adcs::est {
namespace {

/// Columns t1, t2, t3 of the TRIAD frame; false if the vectors are (anti)parallel.
template <class T>
bool triad_frame(const math::Vec3<T>& a, const math::Vec3<T>& b, T sin_min, math::Mat3<T>& m) {
  const T na = a.norm(), nb = b.norm();
  if (!(na > T(0)) || !(nb > T(0)) || !std::isfinite(na) || !std::isfinite(nb)) {
    return false;
  }
  const math::Vec3<T> t1 = a / na;
  const math::Vec3<T> c = t1.cross(b / nb);
  const T nc = c.norm();
  if (!(nc > sin_min)) {
    return false;
  }
  const math::Vec3<T> t2 = c / nc;
  m.col(0) = t1;
  m.col(1) = t2;
  m.col(2) = t1.cross(t2);
  return true;
}

}  // namespace

template <class T>
TriadSolution<T> triad(const VectorObservation<T>& primary, const VectorObservation<T>& secondary,
                       T min_angle_rad) {
  TriadSolution<T> s;
  if (!primary.valid || !secondary.valid) {
    return s;
  }
  math::Mat3<T> mB, mN;
  const T sin_min = std::sin(min_angle_rad);
  if (!triad_frame(primary.b_B, secondary.b_B, sin_min, mB) ||
      !triad_frame(primary.r_N, secondary.r_N, sin_min, mN)) {
    s.status = PointSolution::Degenerate;
    return s;
  }
  s.q_BN = math::from_dcm<T>(mB * mN.transpose());
  s.status = PointSolution::Trusted;
  return s;
}

template TriadSolution<float> triad(const VectorObservation<float>&, const VectorObservation<float>&, float);
template TriadSolution<double> triad(const VectorObservation<double>&, const VectorObservation<double>&, double);

}  // namespace adcs::est
