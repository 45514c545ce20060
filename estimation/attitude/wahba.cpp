#include "estimation/attitude/wahba.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace adcs::est {
namespace {

template <class T>
bool usable(const math::Vec3<T>& v) {
  return v.allFinite() && v.squaredNorm() > T(1e-20);
}

}  // namespace

template <class T>
WahbaSolution<T> wahba_svd(const VectorObservation<T>* obs, int count, T trust_threshold) {
  WahbaSolution<T> s;
  if (obs == nullptr || count < 0) {
    return s;
  }
  const int n = count < kWahbaMaxObservations ? count : kWahbaMaxObservations;
  math::Mat3<T> B = math::Mat3<T>::Zero();
  T a_sum = T(0);
  for (int i = 0; i < n; ++i) {
    const VectorObservation<T>& o = obs[i];
    if (!o.valid || !usable(o.b_B) || !usable(o.r_N) || !(o.weight > T(0)) ||
        !std::isfinite(o.weight)) {
      continue;
    }
    B += o.weight * o.b_B.normalized() * o.r_N.normalized().transpose();  // Eq. 6.7
    a_sum += o.weight;
    ++s.n_used;
  }
  if (s.n_used < 2) {
    s.status = PointSolution::TooFewVectors;
    return s;
  }
  const Eigen::JacobiSVD<math::Mat3<T>> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);  // Eq. 6.8
  const math::Mat3<T>& U = svd.matrixU();
  const math::Mat3<T>& V = svd.matrixV();
  // A copy on purpose: with a reference gcc 12 -O3 reports -Wmaybe-uninitialized inside Eigen.
  const math::Vec3<T> sig = svd.singularValues();  // NOLINT(performance-unnecessary-copy-initialization)
  const T d = U.determinant() * V.determinant();  // ±1
  const T s1 = sig(0), s2 = sig(1), s3 = d * sig(2);
  const math::Vec3<T> den(s2 + s3, s3 + s1, s1 + s2);
  const math::Mat3<T> A = U * math::Vec3<T>(T(1), T(1), d).asDiagonal() * V.transpose();  // Eq. 6.9
  if (!A.allFinite() || !(den.minCoeff() > T(0))) {
    s.status = PointSolution::Degenerate;  // P infinite: attitude unobservable about one axis
    s.p_sum = s.p_max = T(INFINITY);
    return s;
  }
  const math::Vec3<T> ev = den.cwiseInverse();
  s.P = U * ev.asDiagonal() * U.transpose();  // Eq. 5.7
  s.p_sum = s.P.sum();
  s.p_max = ev.maxCoeff();
  s.loss = a_sum - (A * B.transpose()).trace();
  s.q_BN = math::from_dcm(A);
  s.status = (s.p_sum > trust_threshold || s.p_max > trust_threshold || !std::isfinite(s.p_sum))
                 ? PointSolution::NotTrusted
                 : PointSolution::Trusted;
  return s;
}

template WahbaSolution<float> wahba_svd(const VectorObservation<float>*, int, float);
template WahbaSolution<double> wahba_svd(const VectorObservation<double>*, int, double);

}  // namespace adcs::est
