// HMC6343 driver: command bytes, decoding (MSB first, two's complement), unit conversion
// (1 count = 100 nT), axis map and offset, and every fault path (NACK, timeout, too early,
// no request, saturation, stuck, absent unit).
#include "drivers/magnetometer/hmc6343.hpp"

#include <gtest/gtest.h>

#include "drivers/magnetometer/mag_units.hpp"
#include "fakes.hpp"

using adcs::Status;
using adcs::drivers::Hmc6343;
using adcs::drivers::Hmc6343Config;
using adcs::drivers::MagError;

namespace {

struct Rig {
  fakes::Clock clock;
  std::int16_t value[3] = {300, -200, 0};
  fakes::Hmc6343Bus bus{&clock, [this](adcs::TimeUs, std::int16_t c[3]) {
                          for (int i = 0; i < 3; ++i) c[i] = value[i];
                        }};
  Rig() { bus.delay_us = 0; }  // device-side delay off; the driver's own check remains
};

}  // namespace

TEST(Hmc6343, WritesPostMagThenReadsSixBytesFromAddress0x19) {
  Rig r;
  r.bus.delay_us = 1000;
  Hmc6343 mag(&r.bus, Hmc6343Config{});
  r.clock.t_us = 5000;
  ASSERT_EQ(mag.request(r.clock.now_us()), Status::Ok);
  r.clock.t_us = 6000;  // exactly the 1 ms response delay
  const auto s = mag.fetch(r.clock.now_us());
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.error, MagError::kNone);
  EXPECT_EQ(s.t_us, 5000U);  // the device latched the sample at the request
  EXPECT_EQ(s.b_B[0], 300);
  EXPECT_EQ(s.b_B[1], -200);
  EXPECT_EQ(s.b_B[2], 0);
  ASSERT_EQ(r.bus.log.size(), 2U);
  EXPECT_EQ(r.bus.log[0].addr7, 0x19);
  EXPECT_TRUE(r.bus.log[0].is_write);
  ASSERT_EQ(r.bus.log[0].bytes.size(), 1U);
  EXPECT_EQ(r.bus.log[0].bytes[0], 0x45);
  EXPECT_FALSE(r.bus.log[1].is_write);
  EXPECT_EQ(mag.faults().samples, 1U);
}

TEST(Hmc6343, DecodesBigEndianTwosComplement) {
  const std::uint8_t b[6] = {0x01, 0x2C, 0xFF, 0x38, 0x80, 0x00};
  std::int16_t raw[3];
  Hmc6343::decode(b, raw);
  EXPECT_EQ(raw[0], 300);     // 0x012C
  EXPECT_EQ(raw[1], -200);    // 0xFF38
  EXPECT_EQ(raw[2], -32768);  // 0x8000
}

TEST(Hmc6343, UnitConversionIntegerAndFloat) {
  // 1 count = 1 mG = 100 nT = 0.1 uT (project convention, host_sim lsb_T = 1e-7 T).
  const std::int64_t m = adcs::drivers::uT_per_count_q26(100);
  EXPECT_EQ(m, 6710886);  // round(0.1 · 2^26)
  for (std::int32_t c : {1, 300, -200, 1999, -1999}) {
    const double exact_uT = 0.1 * c;
    const auto q = adcs::drivers::counts_to_uT_q16(c, m);
    EXPECT_NEAR(q.to_double(), exact_uT, 1.0 / 65536.0) << c;  // within one Q16 LSB
    EXPECT_NEAR(adcs::drivers::counts_to_T(c, 100), exact_uT * 1e-6, 1e-6 * 1e-6 * std::abs(exact_uT) + 1e-15);
    EXPECT_NEAR(adcs::drivers::counts_to_uT(c, 100), exact_uT, 1e-6 * std::abs(exact_uT));
    EXPECT_EQ(adcs::drivers::counts_to_nT(c, 100), 100 * c);
  }
}

TEST(Hmc6343, AxisMapAndHardIronOffset) {
  Rig r;
  Hmc6343Config c{};
  c.offset_S[0] = 10;
  c.offset_S[1] = -20;
  c.offset_S[2] = 5;
  c.map_BS.axis[0] = 1;  // b_B = ( S_y, −S_x, −S_z)
  c.map_BS.axis[1] = 0;
  c.map_BS.sign[1] = -1;
  c.map_BS.sign[2] = -1;
  Hmc6343 mag(&r.bus, c);
  r.value[2] = 100;
  ASSERT_EQ(mag.request(0), Status::Ok);
  const auto s = mag.fetch(2000);
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.b_B[0], -200 + 20);
  EXPECT_EQ(s.b_B[1], -(300 - 10));
  EXPECT_EQ(s.b_B[2], -(100 - 5));
}

TEST(Hmc6343, NackOnRequestCountsIoAndFetchHasNoSample) {
  Rig r;
  r.bus.nack_writes = true;
  Hmc6343 mag(&r.bus, Hmc6343Config{});
  EXPECT_EQ(mag.request(0), Status::Io);
  EXPECT_EQ(mag.faults().io, 1U);
  const auto s = mag.fetch(5000);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.error, MagError::kNoRequest);
  EXPECT_EQ(mag.faults().no_request, 1U);
}

TEST(Hmc6343, NackAndTimeoutOnReadAreCountedSeparately) {
  Rig r;
  Hmc6343 mag(&r.bus, Hmc6343Config{});
  r.bus.nack_reads = true;
  ASSERT_EQ(mag.request(0), Status::Ok);
  auto s = mag.fetch(2000);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.error, MagError::kIo);
  EXPECT_EQ(mag.faults().io, 1U);
  r.bus.read_status = Status::Timeout;
  ASSERT_EQ(mag.request(3000), Status::Ok);
  s = mag.fetch(5000);
  EXPECT_EQ(s.error, MagError::kIo);
  EXPECT_EQ(mag.faults().timeouts, 1U);
  EXPECT_EQ(mag.faults().io, 1U);
  EXPECT_EQ(mag.faults().samples, 0U);
}

TEST(Hmc6343, ReadBeforeResponseDelayIsRejectedWithoutBusTraffic) {
  Rig r;
  Hmc6343 mag(&r.bus, Hmc6343Config{});
  ASSERT_EQ(mag.request(1000), Status::Ok);
  const auto s = mag.fetch(1999);
  EXPECT_EQ(s.error, MagError::kTooEarly);
  EXPECT_EQ(mag.faults().too_early, 1U);
  EXPECT_EQ(r.bus.log.size(), 1U);  // only the request
  EXPECT_FALSE(mag.pending());
}

TEST(Hmc6343, SaturatedOrAbsurdReadingsAreOutOfRange) {
  Rig r;
  Hmc6343 mag(&r.bus, Hmc6343Config{});
  for (std::int16_t bad : {std::int16_t{2000}, std::int16_t{-2000}, std::int16_t{32767}, std::int16_t{-32768}}) {
    r.value[1] = bad;
    ASSERT_EQ(mag.request(0), Status::Ok);
    const auto s = mag.fetch(1000);
    EXPECT_FALSE(s.valid) << bad;
    EXPECT_EQ(s.error, MagError::kRange);
  }
  EXPECT_EQ(mag.faults().range, 4U);
  r.value[1] = 1999;  // just inside ±2 G
  ASSERT_EQ(mag.request(0), Status::Ok);
  EXPECT_TRUE(mag.fetch(1000).valid);
}

TEST(Hmc6343, StuckAfterTenIdenticalReadings) {
  Rig r;
  Hmc6343 mag(&r.bus, Hmc6343Config{});
  for (int k = 0; k < 9; ++k) {
    ASSERT_EQ(mag.request(0), Status::Ok);
    EXPECT_TRUE(mag.fetch(1000).valid) << k;
  }
  ASSERT_EQ(mag.request(0), Status::Ok);
  const auto s = mag.fetch(1000);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.error, MagError::kStuck);
  EXPECT_EQ(mag.faults().stuck, 1U);
  r.value[0] = 301;  // one count of change: healthy again
  ASSERT_EQ(mag.request(0), Status::Ok);
  EXPECT_TRUE(mag.fetch(1000).valid);
}

TEST(Hmc6343, AbsentUnit) {
  Hmc6343 mag(nullptr, Hmc6343Config{});
  EXPECT_EQ(mag.request(0), Status::NotReady);
  const auto s = mag.fetch(1000);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.error, MagError::kAbsent);
}

TEST(Hmc6343, StampedSiFieldForEstimation) {
  adcs::drivers::MagCounts m{};
  m.b_B[0] = 200;
  m.b_B[1] = -50;
  m.b_B[2] = 300;
  m.t_us = 1234567;
  m.valid = true;
  const auto b = adcs::drivers::field_T(m, 100);
  EXPECT_TRUE(b.valid);
  EXPECT_EQ(b.t_us, 1234567U);
  // two float roundings (lsb product, count product): <= 2^-23 relative = 3.6e-12 T at 30 uT
  EXPECT_NEAR(b.value.x(), 20e-6f, 4e-12f);
  EXPECT_NEAR(b.value.y(), -5e-6f, 4e-12f);
  EXPECT_NEAR(b.value.z(), 30e-6f, 4e-12f);
  m.valid = false;
  EXPECT_FALSE(adcs::drivers::field_T(m, 100).valid);
}
