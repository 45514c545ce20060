// Rate-EKF models: Euler Jacobian (seed 000 §5.1) and the Cayley vector against finite
// differences; the Cayley relation b_{k+1} − b_k = [(b_k + b_{k+1})×] g against Rodrigues.
#include <gtest/gtest.h>

#include <cmath>

#include "common/math/quaternion.hpp"
#include "estimation/rate_ekf/rate_model.hpp"

namespace {

using namespace adcs;
using namespace adcs::est::rate;
using math::Mat3f;
using math::Vec3f;

TEST(RateModel, EulerJacobianMatchesFiniteDifference) {
  const Vec3f J(2.0e-3f, 2.4e-3f, 2.9e-3f);
  const Vec3f w(0.7f, -1.1f, 0.4f);
  const Mat3f F = euler_jacobian(J, w);
  for (int k = 0; k < 3; ++k) {
    Vec3f d = Vec3f::Zero();
    d[k] = 1e-3f;
    const Vec3f col = (euler_rate(J, w + d) - euler_rate(J, w - d)) / 2e-3f;
    EXPECT_LT((col - F.col(k)).norm(), 1e-4f) << k;
  }
}

TEST(RateModel, CayleyJacobianMatchesFiniteDifference) {
  const float dt = 0.1f;
  for (const Vec3f& w : {Vec3f(0.001f, 0.002f, -0.001f), Vec3f(1.0f, -0.5f, 0.8f), Vec3f(-10.0f, 5.0f, 3.0f)}) {
    Vec3f g;
    Mat3f G;
    cayley_vector(w, dt, g, G);
    for (int k = 0; k < 3; ++k) {
      Vec3f d = Vec3f::Zero();
      d[k] = 1e-3f;
      Vec3f gp, gm;
      Mat3f tmp;
      cayley_vector(w + d, dt, gp, tmp);
      cayley_vector(w - d, dt, gm, tmp);
      EXPECT_LT(((gp - gm) / 2e-3f - G.col(k)).norm(), 2e-3f * G.norm()) << k;
    }
  }
}

// An inertially fixed vector seen from a body turning at constant ω for dt (exact
// propagation of common/math/quaternion.hpp) obeys the Cayley relation exactly.
TEST(RateModel, CayleyRelationIsExactForConstantRate) {
  const math::Vec3d w(1.2, -0.9, 0.6);  // 89 °/s
  const double dt = 0.1;
  const math::Quatd q0 = math::from_axis_angle<double>(math::Vec3d(0, 0, 1), 0.3);
  const math::Quatd q1 = math::propagate(q0, w, dt);
  const math::Vec3d v_N = math::Vec3d(0.2, 0.5, -0.8).normalized();
  const math::Vec3d b0 = math::rotate(q0, v_N), b1 = math::rotate(q1, v_N);
  Vec3f g;
  Mat3f G;
  cayley_vector(w.cast<float>(), static_cast<float>(dt), g, G);
  const math::Vec3d lhs = b1 - b0;
  const math::Vec3d rhs = (b0 + b1).cross(g.cast<double>());
  EXPECT_LT((lhs - rhs).norm(), 1e-6);
  // The seed's linearisation [b0×] ω Δt misses by O(θ²) at 8.9° per step.
  EXPECT_GT((lhs - b0.cross(w) * dt).norm(), 1e-3);
}

}  // namespace
