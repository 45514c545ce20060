// EEPROM (page writes, torn page on power cut, bit flips), NOR flash semantics, watchdog.
#include <gtest/gtest.h>

#include <vector>

#include "host_sim/devices/sim_eeprom.hpp"
#include "host_sim/devices/sim_flash.hpp"
#include "host_sim/devices/sim_watchdog.hpp"

namespace adcs::sim {
namespace {

TEST(Eeprom, PageWritesAndBounds) {
  SimEeprom e(64, 4);
  EXPECT_EQ(e.page_size(), 64U);
  EXPECT_EQ(e.page_count(), 4U);
  std::uint8_t buf[64];
  ASSERT_EQ(e.read(0, buf, 64), Status::Ok);
  for (auto b : buf) EXPECT_EQ(b, 0xFF);  // erased
  const std::uint8_t data[4] = {1, 2, 3, 4};
  ASSERT_EQ(e.write_page(62, data, 2), Status::Ok);
  EXPECT_EQ(e.write_page(62, data, 4), Status::InvalidArgument);  // crosses page 0/1
  EXPECT_EQ(e.write_page(255, data, 2), Status::OutOfRange);
  EXPECT_EQ(e.read(250, buf, 10), Status::OutOfRange);
  ASSERT_EQ(e.read(62, buf, 2), Status::Ok);
  EXPECT_EQ(buf[0], 1);
  EXPECT_EQ(buf[1], 2);
  EXPECT_EQ(e.page_writes(0), 1U);
}

TEST(Eeprom, PowerCutTearsThePageWrite) {
  SimEeprom e(16, 2);
  std::uint8_t old[8] = {9, 9, 9, 9, 9, 9, 9, 9};
  ASSERT_EQ(e.write_page(0, old, 8), Status::Ok);
  e.inject_power_cut(3);
  const std::uint8_t data[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(e.write_page(0, data, 8), Status::Io);
  std::uint8_t buf[8];
  ASSERT_EQ(e.read(0, buf, 8), Status::Ok);
  const std::uint8_t expect[8] = {1, 2, 3, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(buf[i], expect[i]) << i;
  EXPECT_FALSE(e.power_cut_pending());
  ASSERT_EQ(e.write_page(0, data, 8), Status::Ok);  // one-shot
  e.flip_bit(2, 7);
  ASSERT_EQ(e.read(2, buf, 1), Status::Ok);
  EXPECT_EQ(buf[0], 3 | 0x80);
}

TEST(Flash, NorProgramClearsBitsOnlyAndEraseSetsFF) {
  SimExternalFlash f(4096, 4);
  EXPECT_EQ(f.size(), 16384U);
  const std::uint8_t a[2] = {0xF0, 0x0F};
  const std::uint8_t b[2] = {0x3C, 0xFF};
  ASSERT_EQ(f.program(4095, a, 2), Status::Ok);  // may cross sectors
  ASSERT_EQ(f.program(4095, b, 2), Status::Ok);
  std::uint8_t buf[2];
  ASSERT_EQ(f.read(4095, buf, 2), Status::Ok);
  EXPECT_EQ(buf[0], 0xF0 & 0x3C);
  EXPECT_EQ(buf[1], 0x0F);
  ASSERT_EQ(f.erase_sector(1), Status::Ok);
  ASSERT_EQ(f.read(4095, buf, 2), Status::Ok);
  EXPECT_EQ(buf[0], 0x30);  // sector 0 untouched
  EXPECT_EQ(buf[1], 0xFF);  // sector 1 erased
  EXPECT_EQ(f.erase_sector(4), Status::OutOfRange);
  EXPECT_EQ(f.program(16383, a, 2), Status::OutOfRange);
  EXPECT_EQ(f.erase_count(1), 1U);
}

TEST(Flash, PowerCutDuringProgramAndErase) {
  SimExternalFlash f(16, 2);
  const std::vector<std::uint8_t> z(16, 0x00);
  f.inject_power_cut(5);
  EXPECT_EQ(f.program(0, z.data(), 16), Status::Io);
  std::uint8_t buf[16];
  ASSERT_EQ(f.read(0, buf, 16), Status::Ok);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(buf[i], i < 5 ? 0x00 : 0xFF) << i;
  ASSERT_EQ(f.program(0, z.data(), 16), Status::Ok);
  f.inject_power_cut(10);
  EXPECT_EQ(f.erase_sector(0), Status::Io);
  ASSERT_EQ(f.read(0, buf, 16), Status::Ok);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(buf[i], i < 10 ? 0xFF : 0x00) << i;
}

TEST(Watchdog, TimeoutKickAndResetFlag) {
  SimClock clock;
  SimWatchdog w(&clock);
  EXPECT_FALSE(w.expired());  // not started
  w.start(100);
  clock.set_time_us(100000);
  EXPECT_FALSE(w.expired());  // exactly the timeout
  w.kick();
  clock.set_time_us(200001);
  EXPECT_TRUE(w.expired());
  EXPECT_FALSE(w.caused_last_reset());
  w.note_reset(true);
  EXPECT_TRUE(w.caused_last_reset());
  EXPECT_FALSE(w.running());
  EXPECT_FALSE(w.expired());
  EXPECT_EQ(w.watchdog_resets(), 1U);
  w.note_reset(false);  // e.g. power cycle
  EXPECT_FALSE(w.caused_last_reset());
}

}  // namespace
}  // namespace adcs::sim
