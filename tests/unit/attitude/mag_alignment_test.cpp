// est::MagAlignment (estimation/attitude/mag_alignment.hpp): the Sun–field-angle estimate of
// a magnetometer misalignment δ, against a synthetic truth m = (I + [δ×]) A b_N + b with the
// seed's 3° magnetometer noise (§6.3.3), a tumbling body and the Sun–field geometry of an
// orbit arc. Reference: the δ the samples were made with.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/math/quaternion.hpp"
#include "estimation/attitude/mag_alignment.hpp"

namespace {

using namespace adcs;
using math::Vec3f;

constexpr float kDeg = 0.0174532925f;

struct Truth {
  Vec3f delta = Vec3f(0.7f, -0.5f, 0.3f) * kDeg;
  Vec3f bias_nT = Vec3f(5000.0f, 1000.0f, -3000.0f);
  float mag_sigma_rad = 3.0f * kDeg;
};

/// Feeds n samples (1 s apart) of a body tumbling at ~2°/s under an inertial field that turns
/// 0.12°/s (twice the orbit rate, as along a polar orbit). bias_err: error of the bias estimate.
int feed(est::MagAlignment& a, const Truth& tr, int n, const Vec3f& bias_err, std::uint32_t seed, bool parallel = false) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  const Vec3f s_N = Vec3f(0.3f, -0.8f, 0.52f).normalized();
  const Vec3f w = Vec3f(1.1f, -0.6f, 1.4f) * kDeg;
  math::Quatf q = math::Quatf::identity();
  int used = 0;
  for (int k = 0; k < n; ++k) {
    const float th = 0.12f * kDeg * float(k);
    const Vec3f b_N = parallel ? Vec3f(s_N * 30000.0f)
                               : Vec3f(30000.0f * Vec3f(std::cos(th), 0.4f * std::sin(th), std::sin(th)).normalized());
    const Vec3f b_B = math::rotate(q, b_N);
    Vec3f m = b_B + tr.delta.cross(b_B);
    const Vec3f noise(g(rng), g(rng), g(rng));
    m += noise * (std::sin(tr.mag_sigma_rad) * b_B.norm());  // per axis, as host_sim magnetometer_model
    m += tr.bias_nT;
    const Vec3f s_B = math::rotate(q, s_N);
    if (a.add(m, tr.bias_nT + bias_err, b_N, s_B, s_N)) ++used;
    a.solve(TimeUs(k) * 1000000u);
    q = math::normalized(math::propagate(q, w, 1.0f));
  }
  return used;
}

TEST(MagAlignment, RecoversTheMisalignmentFromTheSunFieldAngle) {
  est::MagAlignment a;
  const Truth tr;
  const int used = feed(a, tr, 4000, Vec3f::Zero(), 1u);
  ASSERT_TRUE(a.delta().valid);
  EXPECT_GT(used, 2000);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.delta().value[i], tr.delta[i], 0.1f * kDeg) << i;  // 1σ reported ≤ 0.2°
    EXPECT_LE(a.sigma_rad()[i], 0.0035f) << i;
  }
}

TEST(MagAlignment, NotValidBeforeEnoughSamples) {
  est::MagAlignment a;
  (void)feed(a, Truth{}, 300, Vec3f::Zero(), 2u);
  EXPECT_FALSE(a.delta().valid);
  const Vec3f m(20000.0f, -10000.0f, 15000.0f);
  EXPECT_EQ(a.correct(m, Vec3f::Zero()), m);  // nothing applied while not valid
}

TEST(MagAlignment, SunParallelToTheFieldGivesNoInformation) {
  est::MagAlignment a;
  EXPECT_EQ(feed(a, Truth{}, 2000, Vec3f::Zero(), 3u, true), 0);
  EXPECT_FALSE(a.delta().valid);
}

TEST(MagAlignment, BiasErrorOfAFewHundredNanoteslaKeepsItWithinAThirdOfADegree) {
  est::MagAlignment a;
  const Truth tr;
  (void)feed(a, tr, 4000, Vec3f(300.0f, -200.0f, 250.0f), 4u);
  ASSERT_TRUE(a.delta().valid);
  EXPECT_LT((a.delta().value - tr.delta).norm(), 0.3f * kDeg);  // measured 0.21° (a 450 nT bias error)
}

TEST(MagAlignment, CorrectionUndoesTheRotationAboutTheBiasFreeField) {
  est::MagAlignment a;
  const Truth tr;
  (void)feed(a, tr, 4000, Vec3f::Zero(), 5u);
  ASSERT_TRUE(a.delta().valid);
  const Vec3f b_B(21000.0f, -18000.0f, 9000.0f);
  const Vec3f m = b_B + tr.delta.cross(b_B) + tr.bias_nT;
  const Vec3f c = a.correct(m, tr.bias_nT) - tr.bias_nT;
  const float ang = std::atan2(c.cross(b_B).norm(), c.dot(b_B));
  EXPECT_LT(ang, 0.15f * kDeg);  // of the 1° misalignment the estimate error is left (0.10° measured)
}

}  // namespace
