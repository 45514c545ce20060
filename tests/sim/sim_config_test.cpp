// One spacecraft configuration for firmware and truth: firmware/config/spacecraft.hpp must
// equal the truth model's nominal AAUSAT3 preset and the scenario defaults.
#include <gtest/gtest.h>

#include "firmware/config/spacecraft.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/truth/spacecraft_config.hpp"

namespace {

TEST(SimConfig, FirmwareConfigEqualsTheTruthPreset) {
  const adcs::sim::SpacecraftConfig c = adcs::sim::aausat3_config();
  EXPECT_DOUBLE_EQ(c.mass, adcs::config::kMass);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(c.inertia_B(i, j), adcs::config::kInertia_B[i][j], 1e-18) << i << j;
    }
    EXPECT_DOUBLE_EQ(c.permanent_magnet_B[i], adcs::config::kPermanentMagnet_B[i]);
    EXPECT_NEAR(c.residual_dipole_B[i], adcs::config::kResidualDipole_B[i], 1e-18);
  }
  const adcs::sim::SensorErrors e;
  EXPECT_DOUBLE_EQ(e.mag_noise_deg, adcs::config::kMagNoise_deg);
  EXPECT_DOUBLE_EQ(e.gyro_noise_deg_s, adcs::config::kGyroNoise_deg_s);
}

}  // namespace
