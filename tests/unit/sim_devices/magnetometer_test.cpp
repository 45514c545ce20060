// Magnetometer error model: configured noise statistics (10^5 samples, mean and σ within 5 %),
// bias, I + G, displacement, saturation, quantisation, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/devices/magnetometer_model.hpp"
#include "stats.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;
using test::kSamples;
using test::Stats;

TEST(Magnetometer, AngularNoiseReproducesThreeDegreesPerAxis) {
  MagnetometerParams p;
  p.bias_S = Vec3d(1e-6, -2e-6, 0.5e-6);
  MagnetometerModel m(p, Rng(42));
  const Vec3d b(30e-6, -10e-6, 20e-6);
  const double sigma = b.norm() * std::sin(math::deg2rad(3.0));  // docs/DEVICES.md conversion
  Stats s[3];
  Stats ang;  // angle between measured-minus-bias and truth, one perpendicular direction
  const Vec3d u = b.normalized();
  const Vec3d e1 = u.cross(Vec3d::UnitZ()).normalized();
  for (int k = 0; k < kSamples; ++k) {
    const Vec3d y = m.measure(b);
    for (int i = 0; i < 3; ++i) s[i].add(y[i] - b[i]);
    const Vec3d d = y - p.bias_S;
    ang.add(std::atan2(d.dot(e1), d.dot(u)));
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i].mean(), p.bias_S[i], 0.05 * sigma) << i;  // mean within 5 % of σ
    EXPECT_NEAR(s[i].stddev(), sigma, 0.05 * sigma) << i;
  }
  EXPECT_NEAR(ang.mean(), 0.0, 0.05 * math::deg2rad(3.0));
  EXPECT_NEAR(ang.stddev(), math::deg2rad(3.0), 0.05 * math::deg2rad(3.0));
}

TEST(Magnetometer, FixedSigmaOverride) {
  MagnetometerParams p;
  p.noise_sigma_T = 100e-9;
  MagnetometerModel m(p, Rng(7));
  Stats s;
  for (int k = 0; k < kSamples; ++k) s.add(m.measure(Vec3d(40e-6, 0, 0)).y());
  EXPECT_NEAR(s.mean(), 0.0, 0.05 * 100e-9);
  EXPECT_NEAR(s.stddev(), 100e-9, 0.05 * 100e-9);
}

TEST(Magnetometer, ScaleMisalignmentDisplacementNoiseFree) {
  MagnetometerParams p;
  p.noise_angle_rad = 0.0;
  p.gain_G << 0.01, 0.002, 0, 0, -0.02, 0.001, 0.003, 0, 0;
  p.dcm_SB = displacement_dcm(math::deg2rad(1.0), math::deg2rad(-0.5));
  MagnetometerModel m(p, Rng(1));
  const Vec3d b(20e-6, 5e-6, -30e-6);
  const Vec3d expect = (math::Mat3d::Identity() + p.gain_G) * p.dcm_SB * b;
  EXPECT_LT((m.measure(b) - expect).norm(), 1e-18);
  // displacement of 1° heading: angle between sensor and body readings of a field in the xy plane
  MagnetometerParams q;
  q.noise_angle_rad = 0.0;
  q.dcm_SB = displacement_dcm(math::deg2rad(1.0), 0.0);
  MagnetometerModel mq(q, Rng(1));
  const Vec3d bx(30e-6, 0, 0);
  const Vec3d y = mq.measure(bx);
  EXPECT_NEAR(std::acos(y.normalized().dot(bx.normalized())), math::deg2rad(1.0), 1e-12);
}

TEST(Magnetometer, SaturationAndQuantisation) {
  MagnetometerParams p;
  p.noise_angle_rad = 0.0;
  MagnetometerModel m(p, Rng(1));
  std::int16_t c[3];
  m.measure_counts(Vec3d(12.34e-6, -5e-3, 0.0), c);
  EXPECT_EQ(c[0], 123);      // 12.34 µT / 0.1 µT per count, rounded
  EXPECT_EQ(c[1], -2000);    // saturated at −2 G
  EXPECT_EQ(c[2], 0);
}

TEST(Magnetometer, SameSeedSameStream) {
  MagnetometerParams p;
  MagnetometerModel a(p, Rng(123)), b(p, Rng(123)), c(p, Rng(124));
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    const Vec3d x(30e-6, 1e-6 * k, -5e-6);
    const Vec3d ya = a.measure(x), yb = b.measure(x), yc = c.measure(x);
    ASSERT_EQ(ya, yb);  // bit-identical
    differs = differs || ya != yc;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace adcs::sim
