// ADCS2 DIAGNOSTICS sensor checks (firmware/adcs2/sensor_diag.hpp) on synthetic 3 s windows
// (30 samples, ModeCore::kDiagSamples): a healthy gyro (seed 001 §4.6.3: 0.2 °/s noise) at up
// to the 30 °/s rate guard and sun panels lit on three faces pass; each injected failure sets
// exactly its bit (DiagGyroBits / DiagSunBits, firmware/common/mode_core.hpp) and only it.
// The counts/rate relation is the ADC's (sim_board.hpp: 1.35 V + 15 mV/(°/s), 16 bit, 3.3 V).
#include "firmware/adcs2/sensor_diag.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using adcs::Stamped;
using adcs::drivers::GyroSample;
using adcs::drivers::SunPanelsSample;
using adcs::fw::SensorDiag;
using adcs::fw::SensorDiagResult;
namespace fw = adcs::fw;

constexpr double kDeg = 3.14159265358979 / 180.0;
constexpr int kWindow = 30;

struct Gen {
  double rate_dps[3] = {5.0, -3.0, 1.0};
  double sigma_dps[3] = {0.2, 0.2, 0.2};
  bool frozen[3] = {false, false, false};
  std::uint8_t unreadable = 0;
  std::mt19937_64 rng{11};
  std::normal_distribution<double> n{0.0, 1.0};
  double last_v[3] = {1.35, 1.35, 1.35};
  Stamped<GyroSample> gyro() {
    Stamped<GyroSample> g;
    g.valid = true;
    for (int a = 0; a < 3; ++a) {
      const auto bit = static_cast<std::uint8_t>(1U << a);
      if ((unreadable & bit) != 0) continue;
      if (!frozen[a]) last_v[a] = 1.35 + 0.015 * (rate_dps[a] + sigma_dps[a] * n(rng));
      const auto counts = static_cast<std::uint16_t>(std::lround(last_v[a] / 3.3 * 65535.0 + n(rng)));
      g.value.counts[a] = counts;
      g.value.omega_B[a] = static_cast<float>((counts * 3.3 / 65535.0 - 1.35) / 0.015 * kDeg);
      g.value.axis_read = static_cast<std::uint8_t>(g.value.axis_read | bit);
      g.value.axis_valid = static_cast<std::uint8_t>(g.value.axis_valid | bit);
    }
    g.valid = g.value.axis_valid == 0x7;
    return g;
  }
};

/// Photodiode currents for the Sun along s (body axes), 170 µA at normal incidence, 1.7 µA
/// dark, faces +x −x +y −y +z −z, 28 °C.
Stamped<SunPanelsSample> panels(const double s[3], double scale = 1.0) {
  Stamped<SunPanelsSample> p;
  for (int f = 0; f < 6; ++f) {
    const double c = (f % 2 == 0 ? 1.0 : -1.0) * s[f / 2];
    p.value.i_A[f] = static_cast<float>(scale * (c > 0.0 ? c : 0.0) * 170e-6 + 1.7e-6);
    p.value.t_C[f] = 28.0f;
    p.value.valid_mask = static_cast<std::uint8_t>(p.value.valid_mask | (1U << f));
  }
  p.valid = true;
  return p;
}

const double kSun[3] = {0.6, 0.5, 0.62};  // three lit faces (+x +y +z)

SensorDiagResult run(Gen& g, Stamped<SunPanelsSample> (*sun)(int)) {
  SensorDiag d;
  d.start();
  for (int k = 0; k < kWindow; ++k) {
    d.gyro(g.gyro());
    d.sun(sun(k));
  }
  return d.result();
}

Stamped<SunPanelsSample> lit(int) { return panels(kSun); }

TEST(SensorDiag, HealthyGyroAndLitPanelsPass) {
  for (double rate : {0.0, 5.0, 29.0, -29.0}) {
    Gen g;
    for (double& r : g.rate_dps) r = rate;
    const SensorDiagResult r = run(g, &lit);
    EXPECT_EQ(r.gyro, fw::kDiagGyroRan) << rate;
    EXPECT_EQ(r.sun, fw::kDiagSunRan) << rate;
    for (auto f : r.gyro_fault) EXPECT_EQ(f, adcs::modes::SensorFault::None);
  }
}

TEST(SensorDiag, EclipseAllDarkPasses) {
  Gen g;
  const SensorDiagResult r = run(g, [](int) { const double z[3] = {0, 0, 0}; return panels(z); });
  EXPECT_EQ(r.sun, fw::kDiagSunRan);
}

TEST(SensorDiag, NoSamplesMeansNotRun) {
  SensorDiag d;
  EXPECT_EQ(d.result().gyro, 0);
  EXPECT_EQ(d.result().sun, 0U);
}

TEST(SensorDiag, StuckAxisSetsItsBitAndLatchesStuck) {
  Gen g;
  g.frozen[0] = true;  // x output frozen at 1.35 V + 5 °/s, the ADC adds 1 count σ
  const SensorDiagResult r = run(g, &lit);
  EXPECT_EQ(r.gyro, fw::kDiagGyroRan | (1U << 9));
  EXPECT_EQ(r.gyro_fault[0], adcs::modes::SensorFault::Stuck);
}

TEST(SensorDiag, NoisyAxisSetsItsBit) {
  Gen g;
  g.sigma_dps[1] = 2.0;  // 10× the datasheet noise
  const SensorDiagResult r = run(g, &lit);
  EXPECT_EQ(r.gyro, fw::kDiagGyroRan | (1U << 7));
  EXPECT_EQ(r.gyro_fault[1], adcs::modes::SensorFault::Noisy);
}

TEST(SensorDiag, OffsetBeyondGuardIsReportedNotLatched) {
  Gen g;
  g.rate_dps[2] = 36.0;  // > 30 °/s guard + 5 °/s tolerance
  const SensorDiagResult r = run(g, &lit);
  EXPECT_EQ(r.gyro, fw::kDiagGyroRan | (1U << 5));
  EXPECT_EQ(r.gyro_fault[2], adcs::modes::SensorFault::None);
  Gen h;
  h.rate_dps[2] = 34.0;  // inside the bound
  EXPECT_EQ(run(h, &lit).gyro, fw::kDiagGyroRan);
}

TEST(SensorDiag, UnreadableAxisIsABusFault) {
  Gen g;
  g.unreadable = 0x1;
  const SensorDiagResult r = run(g, &lit);
  EXPECT_EQ(r.gyro, fw::kDiagGyroRan | 0x1U);
  EXPECT_EQ(r.gyro_fault[0], adcs::modes::SensorFault::Bus);
}

TEST(SensorDiag, SunPanelFailuresSetTheirBits) {
  Gen g;
  // −y board silent (read errors: neither valid nor saturated).
  SensorDiagResult r = run(g, [](int) {
    auto p = panels(kSun);
    p.value.valid_mask = static_cast<std::uint8_t>(p.value.valid_mask & ~(1U << 3));
    p.value.t_C[3] = NAN;
    return p;
  });
  EXPECT_EQ(r.sun, fw::kDiagSunRan | (1U << 3) | (1U << (12 + 3)));
  // +z saturated.
  r = run(g, [](int) {
    auto p = panels(kSun);
    p.value.valid_mask = static_cast<std::uint8_t>(p.value.valid_mask & ~(1U << 4));
    p.value.saturated_mask = 1U << 4;
    return p;
  });
  EXPECT_EQ(r.sun, fw::kDiagSunRan | (1U << (6 + 4)));
  // +x temperature 150 °C.
  r = run(g, [](int) {
    auto p = panels(kSun);
    p.value.t_C[0] = 150.0f;
    return p;
  });
  EXPECT_EQ(r.sun, fw::kDiagSunRan | (1U << 12));
  // Four faces at 0.9 i_max (impossible for one Sun): too many lit and the sum too high.
  r = run(g, [](int) {
    const double z[3] = {0, 0, 0};
    auto p = panels(z);
    for (int f : {0, 1, 2, 4}) p.value.i_A[f] = 0.9f * 170e-6f;
    return p;
  });
  EXPECT_EQ(r.sun, fw::kDiagSunRan | fw::kDiagSunTooManyLit | fw::kDiagSunSum);
  // The Sun and albedo of 0.2 i_max on each of the three other faces: passes.
  r = run(g, [](int) {
    auto p = panels(kSun);
    for (int f : {1, 3, 5}) p.value.i_A[f] = 0.2f * 170e-6f;
    return p;
  });
  EXPECT_EQ(r.sun, fw::kDiagSunRan);
}

}  // namespace
