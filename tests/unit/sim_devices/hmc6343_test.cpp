// HMC6343 I2C protocol: command -> 6-byte big-endian response decode, timing, modes, NACKs.
#include <gtest/gtest.h>

#include "host_sim/devices/hmc6343.hpp"
#include "host_sim/devices/sim_i2c.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;

struct Fixture : ::testing::Test {
  SimClock clock;
  SimI2cBus bus;
  Vec3d field{12.3e-6, -45.6e-6, 7.8e-6};
  std::unique_ptr<Hmc6343Device> dev;
  void SetUp() override {
    MagnetometerParams p;
    p.noise_angle_rad = 0.0;
    dev = std::make_unique<Hmc6343Device>(MagnetometerModel(p, Rng(1)), [this](double) { return field; }, &clock);
    bus.attach(hmc6343::kAddr7, dev.get());
    clock.set_time_us(1000000);
  }
  Status cmd(std::uint8_t c) { return bus.write(hmc6343::kAddr7, &c, 1); }
};

using Hmc6343 = Fixture;

TEST_F(Hmc6343, PostMagReturnsSixBytesMsbFirst) {
  ASSERT_EQ(cmd(hmc6343::kPostMag), Status::Ok);
  std::uint8_t rx[6] = {};
  EXPECT_EQ(bus.read(hmc6343::kAddr7, rx, 6), Status::Io);  // 1 ms response delay not elapsed
  clock.set_time_us(1001000);
  ASSERT_EQ(bus.read(hmc6343::kAddr7, rx, 6), Status::Ok);
  // 123 = 0x007B, −456 = 0xFE38, 78 = 0x004E (0.1 µT per count)
  const std::uint8_t expect[6] = {0x00, 0x7B, 0xFE, 0x38, 0x00, 0x4E};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(rx[i], expect[i]) << i;
  EXPECT_EQ(hmc6343::be16(rx + 2), -456);
}

TEST_F(Hmc6343, SampleIsTakenAtCommandTime) {
  ASSERT_EQ(cmd(hmc6343::kPostMag), Status::Ok);
  field = Vec3d(0, 0, 0);  // field changes after the command: the response keeps the old sample
  clock.set_time_us(1002000);
  std::uint8_t rx[6] = {};
  ASSERT_EQ(bus.read(hmc6343::kAddr7, rx, 6), Status::Ok);
  EXPECT_EQ(hmc6343::be16(rx), 123);
}

TEST_F(Hmc6343, OtherCommandsAndModes) {
  std::uint8_t rx[6] = {};
  ASSERT_EQ(cmd(hmc6343::kPostOpMode1), Status::Ok);
  clock.set_time_us(1002000);
  ASSERT_EQ(bus.read(hmc6343::kAddr7, rx, 1), Status::Ok);
  EXPECT_EQ(rx[0], 0x11);
  const std::uint8_t rd[2] = {hmc6343::kEepromRead, 0x00};
  ASSERT_EQ(bus.write(hmc6343::kAddr7, rd, 2), Status::Ok);
  clock.set_time_us(1004000);
  ASSERT_EQ(bus.read(hmc6343::kAddr7, rx, 1), Status::Ok);
  EXPECT_EQ(rx[0], 0x32);  // factory slave address, 8-bit form
  ASSERT_EQ(cmd(hmc6343::kPostAccel), Status::Ok);
  clock.set_time_us(1006000);
  ASSERT_EQ(bus.read(hmc6343::kAddr7, rx, 6), Status::Ok);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(rx[i], 0);  // free fall
  // sleep: NACK everything but exit-sleep
  ASSERT_EQ(cmd(hmc6343::kSleep), Status::Ok);
  EXPECT_EQ(cmd(hmc6343::kPostMag), Status::Io);
  ASSERT_EQ(cmd(hmc6343::kExitSleep), Status::Ok);
  EXPECT_EQ(dev->mode(), Hmc6343Device::Mode::kStandby);
  ASSERT_EQ(cmd(hmc6343::kRunMode), Status::Ok);
  EXPECT_EQ(cmd(0x99), Status::Io);  // unknown command
  std::uint8_t c = hmc6343::kPostMag;
  EXPECT_EQ(bus.write(0x1A, &c, 1), Status::Io);  // nobody at 0x1A
  dev->set_failed(true);
  EXPECT_EQ(cmd(hmc6343::kPostMag), Status::Io);
  dev->set_failed(false);
  bus.set_forced_nack(hmc6343::kAddr7, true);
  EXPECT_EQ(cmd(hmc6343::kPostMag), Status::Io);
}

TEST_F(Hmc6343, StandbyReturnsTheLastSample) {
  ASSERT_EQ(cmd(hmc6343::kPostMag), Status::Ok);
  ASSERT_EQ(cmd(hmc6343::kStandbyMode), Status::Ok);
  field = Vec3d(1e-6, 1e-6, 1e-6);
  ASSERT_EQ(cmd(hmc6343::kPostMag), Status::Ok);
  clock.set_time_us(1010000);
  std::uint8_t rx[6] = {};
  ASSERT_EQ(bus.read(hmc6343::kAddr7, rx, 6), Status::Ok);
  EXPECT_EQ(hmc6343::be16(rx), 123);
  EXPECT_EQ(dev->samples(), 1U);
}

}  // namespace
}  // namespace adcs::sim
