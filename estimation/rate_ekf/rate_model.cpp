#include "estimation/rate_ekf/rate_model.hpp"

#include <cmath>

namespace adcs::est::rate {

using math::Mat3f;
using math::Vec3f;

Vec3f euler_rate(const Vec3f& J, const Vec3f& w) {
  return {(J.y() - J.z()) / J.x() * w.y() * w.z(), (J.z() - J.x()) / J.y() * w.z() * w.x(),
          (J.x() - J.y()) / J.z() * w.x() * w.y()};
}

Mat3f euler_jacobian(const Vec3f& J, const Vec3f& w) {
  const float a = (J.y() - J.z()) / J.x(), b = (J.z() - J.x()) / J.y(), c = (J.x() - J.y()) / J.z();
  Mat3f f;
  f << 0.0f, a * w.z(), a * w.y(),
       b * w.z(), 0.0f, b * w.x(),
       c * w.y(), c * w.x(), 0.0f;
  return f;
}

Vec3f propagate_rate(const Vec3f& J, const Vec3f& w, float dt) {
  const Vec3f k1 = euler_rate(J, w);
  const Vec3f k2 = euler_rate(J, w + 0.5f * dt * k1);
  const Vec3f k3 = euler_rate(J, w + 0.5f * dt * k2);
  const Vec3f k4 = euler_rate(J, w + dt * k3);
  return w + dt / 6.0f * (k1 + 2.0f * k2 + 2.0f * k3 + k4);
}

void cayley_vector(const Vec3f& w, float dt, Vec3f& g, Mat3f& G) {
  const float n = w.norm();
  const float h = 0.5f * n * dt;  // half the step angle
  float f, fp_over_n;             // f = tan(h)/|ω|, (df/d|ω|)/|ω|
  if (h < 1e-2f) {
    f = 0.5f * dt * (1.0f + h * h / 3.0f);
    fp_over_n = dt * dt * dt / 12.0f;
  } else {
    const float t = std::tan(h);
    const float sec2 = 1.0f + t * t;
    f = t / n;
    fp_over_n = (0.5f * dt * sec2 * n - t) / (n * n * n);
  }
  g = f * w;
  G = f * Mat3f::Identity() + fp_over_n * (w * w.transpose());
}

}  // namespace adcs::est::rate
