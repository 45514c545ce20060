// Detumble-done detection from |Ḃ|/|B| (no gyro): a fixed inertial field seen from a body
// spinning at known rates (common/math/quaternion.hpp). Expected: |Ḃ|/|B| = |ω⊥|, times the
// SVF's low-frequency gain w_c T_s / (1 − e^{−w_c T_s}) = 1.0354 for the seed filter.
#include <gtest/gtest.h>

#include "tests/unit/bdot/sim_helpers.hpp"

namespace adcs::control::bdot {
namespace {

using testsim::kDeg;
using testsim::Quatd;
using testsim::Vec3d;

// Feeds n samples of B_N = (30, 0, 20) uT seen from a body spinning at rate [deg/s] about axis.
template <class S>
bool spin(Bdot<S>& c, Quatd& q, TimeUs& t, const Vec3d& axis, double rate_deg, int n) {
  const Vec3d b_N(30.0, 0.0, 20.0);  // [uT]
  const Vec3d w = axis.normalized() * rate_deg * kDeg;
  bool done = false;
  for (int k = 0; k < n; ++k) {
    const Vec3d b_B = math::rotate(q, b_N);
    MagSample<S> s;
    for (int i = 0; i < 3; ++i) s.b_B_uT[i] = testsim::from_d<typename Num<S>::Field>(b_B[i]);
    s.valid = true;
    done = c.step(s, t).detumbled.value;
    t += 100000;
    q = math::propagate(q, w, 0.1);
  }
  return done;
}

template <class S>
void hysteresis_sequence() {
  Bdot<S> c;
  BdotConfig<S> cfg = BdotConfig<S>::seed();
  cfg.stuck_samples = 0;  // a slow spin repeats Q16 samples rarely, but keep this test about the detector
  ASSERT_EQ(c.configure(cfg), Status::Ok);
  Quatd q{};
  TimeUs t = 0;
  const Vec3d axis(0.0, 1.0, 0.0);  // perpendicular to b_N's y-free plane: ω⊥ = ω
  // Thresholds (seed preset): enter 0.15 deg/s, leave 0.30 deg/s.
  EXPECT_FALSE(spin(c, q, t, axis, 2.0, 3000));   // tumbling
  EXPECT_FALSE(spin(c, q, t, axis, 0.20, 4000));  // between thresholds, was not done: stays not done
  EXPECT_TRUE(spin(c, q, t, axis, 0.05, 4000));   // slow: done
  EXPECT_TRUE(spin(c, q, t, axis, 0.25, 4000));   // between thresholds, was done: stays done
  EXPECT_FALSE(spin(c, q, t, axis, 0.6, 4000));   // spin-up: leaves done
}

TEST(Detector, HysteresisFloat) { hysteresis_sequence<float>(); }
TEST(Detector, HysteresisFixed) { hysteresis_sequence<QB>(); }

TEST(Detector, MeanSquaresGiveRotationRate) {
  // LP(|Ḃ|²)/LP(|B|²) -> (1.0354 ω)² for a spin perpendicular to the field.
  for (double rate : {0.1, 0.5, 3.0}) {
    Bdot<QB> c;
    BdotConfig<QB> cfg = BdotConfig<QB>::seed();
    cfg.stuck_samples = 0;
    ASSERT_EQ(c.configure(cfg), Status::Ok);
    Quatd q{};
    TimeUs t = 0;
    spin(c, q, t, Vec3d(0, 1, 0), rate, 6000);
    const double ratio = std::sqrt(static_cast<double>(c.detector().mean_bdot2().raw) /
                                   static_cast<double>(c.detector().mean_b2().raw));
    const double a = std::exp(-0.07), g = 0.07 / (1 - a);
    EXPECT_NEAR(ratio, g * rate * kDeg, 0.01 * g * rate * kDeg) << rate;
  }
}

TEST(Detector, SpinAboutFieldIsInvisible) {
  // Documented limitation: ω parallel to B gives Ḃ = 0 (the orbit's field rotation reveals it).
  Bdot<float> c;
  BdotConfig<float> cfg = BdotConfig<float>::seed();
  cfg.stuck_samples = 0;
  ASSERT_EQ(c.configure(cfg), Status::Ok);
  Quatd q{};
  TimeUs t = 0;
  EXPECT_TRUE(spin(c, q, t, Vec3d(30.0, 0.0, 20.0), 5.0, 3000));
}

}  // namespace
}  // namespace adcs::control::bdot
