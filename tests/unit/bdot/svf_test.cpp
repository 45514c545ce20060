// State-variable filter (seed 001 Eq. 7.13–7.14): coefficients, ramp gain, sinusoid
// gain/phase against the analytic z-domain response and the continuous filter.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "control/bdot/bdot.hpp"

namespace adcs::control::bdot {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Least-squares amplitude and phase of y relative to sin(Ω t) over samples [k0, k1).
template <class F>
std::complex<double> fit_phasor(F y_of_k, double omega, double ts, int k0, int k1) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (int k = k0; k < k1; ++k) {
    const double s = std::sin(omega * k * ts), c = std::cos(omega * k * ts), y = y_of_k(k);
    ss += s * s; sc += s * c; cc += c * c; ys += y * s; yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  const double p = (ys * cc - yc * sc) / det;  // coefficient of sin
  const double q = (yc * ss - ys * sc) / det;  // coefficient of cos
  return {p, q};                               // y = Im(A e^{jΩt}) with A = p + j q
}

TEST(Svf, SeedCoefficients) {
  Bdot<float> f;
  ASSERT_EQ(f.configure(BdotConfig<float>::seed()), Status::Ok);
  EXPECT_NEAR(f.svf_pole(), std::exp(-0.07), 1e-7);  // a = e^{-w_c T_s}, Eq. 7.14
  EXPECT_NEAR(f.svf_gain(), 0.7, 1e-7);               // numerator w_c, Eq. 7.14
  Bdot<QB> q;
  ASSERT_EQ(q.configure(BdotConfig<QB>::seed()), Status::Ok);
  // Integer exp: within one Q24 step plus the Q16 rounding of w_c·T_s (0.07 -> 4588/65536).
  const double x_q = (4588.0 / 65536.0);
  EXPECT_NEAR(q.svf_pole().to_double(), std::exp(-x_q), 1.0 / (1 << 24));
  EXPECT_NEAR(q.svf_pole().to_double(), std::exp(-0.07), 1e-5);
}

TEST(Svf, FixedExpMatchesLibmOverRange) {
  for (double x = 0.0; x < 25.0; x += 0.0371) {
    const auto e = Num<QB>::exp_neg(QB::from_double(x));
    const double xq = QB::from_double(x).to_double();
    EXPECT_NEAR(e.to_double(), std::exp(-xq), 1.0 / (1 << 24)) << x;
  }
}

TEST(Svf, RampGainIsZohValue) {
  // x_k = r k T: steady state y = r w_c T / (1 − a) (= 1.0354 r for the seed).
  Svf<float> s;
  const double a = std::exp(-0.07);
  s.set_coefficients(static_cast<float>(a), 0.7f);
  const float r = 3.0f;  // [uT/s]
  Vec3T<float> y{};
  for (int k = 0; k < 400; ++k) {
    y = s.step({r * 0.1f * static_cast<float>(k), 0.0f, -r * 0.1f * static_cast<float>(k)});
  }
  const double expect = 3.0 * 0.07 / (1.0 - a);
  EXPECT_NEAR(expect / 3.0, 1.03536, 1e-4);
  EXPECT_NEAR(y.x, expect, 1e-4);
  EXPECT_NEAR(y.z, -expect, 1e-4);
}

void check_sinusoid(bool unit_dc, double omega) {
  BdotConfig<float> cfg = BdotConfig<float>::seed();
  cfg.svf_unit_dc = unit_dc;
  Bdot<float> b;
  ASSERT_EQ(b.configure(cfg), Status::Ok);
  const double ts = 0.1, wc = 0.7, amp = 20.0;  // [s], [rad/s], [uT]
  Svf<float> s;
  s.set_coefficients(b.svf_pole(), b.svf_gain());
  const int n = static_cast<int>(40.0 * 2 * kPi / omega / ts);
  std::vector<double> ys(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const float x = static_cast<float>(amp * std::sin(omega * k * ts) + 30.0);
    ys[static_cast<size_t>(k)] = s.step({x, x, x}).x;
  }
  const std::complex<double> A = fit_phasor([&](int k) { return ys[static_cast<size_t>(k)]; }, omega, ts, n / 4, n);
  // Analytic discrete response H(e^{jθ}) = b (1 − e^{−jθ}) / (1 − a e^{−jθ}).
  const double a = std::exp(-wc * ts), bn = unit_dc ? (1 - a) / ts : wc;
  const std::complex<double> zi = std::polar(1.0, -omega * ts);
  const std::complex<double> H = bn * (1.0 - zi) / (1.0 - a * zi);
  EXPECT_NEAR(std::abs(A) / amp, std::abs(H), 2e-4 * std::abs(H));
  EXPECT_NEAR(std::arg(A), std::arg(H), 1e-3);
  // Against the true derivative (gain Ω, phase +90°): continuous-filter attenuation
  // |w_c/(jΩ + w_c)| and lag atan(Ω/w_c); the discrete one adds half a sample of lead θ/2
  // (exact for the ZOH form: arg(1 − e^{−jθ}) = π/2 − θ/2 ... + the pole) and the DC factor.
  const double dc = unit_dc ? 1.0 : wc * ts / (1 - a);
  const double cont_gain = omega * wc / std::hypot(omega, wc);
  EXPECT_NEAR(std::abs(A) / amp / (cont_gain * dc), 1.0, 0.01);
  EXPECT_NEAR(std::arg(A), kPi / 2 - std::atan(omega / wc), 0.02);
}

TEST(Svf, SinusoidSeedForm) { check_sinusoid(false, 0.1); }
TEST(Svf, SinusoidUnitDcForm) { check_sinusoid(true, 0.1); }
TEST(Svf, SinusoidLowFrequencyUnitDcIsDerivative) {
  check_sinusoid(true, 0.02);  // |H| / Ω -> 1 at low frequency
}

}  // namespace
}  // namespace adcs::control::bdot
