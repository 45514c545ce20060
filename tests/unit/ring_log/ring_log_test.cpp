// Ring log on the NOR flash model: order, wrap-around (oldest sector dropped), power loss in
// a program (torn record skipped, head recovered), power loss in an erase, CRC errors.
#include <gtest/gtest.h>

#include <vector>

#include "host_sim/devices/sim_flash.hpp"
#include "modes/ring_log.hpp"

namespace adcs::modes {
namespace {

// Sectors of exactly 16 slots (16 x 161 B); region of 4 sectors at sector 2 = 64 slots.
constexpr std::size_t kSector = 16 * kSlotSize;
constexpr std::size_t kPerSector = kSector / kSlotSize;
constexpr RingLogConfig kCfg{2, 4};

std::uint8_t g_payload[kLogPayload];
const std::uint8_t (&payload(std::uint32_t v))[kLogPayload] {
  for (std::size_t i = 0; i < kLogPayload; ++i) {
    g_payload[i] = static_cast<std::uint8_t>(v + i);
  }
  return g_payload;
}

std::vector<LogRecord> read_all(RingLog& log) {
  std::vector<LogRecord> out;
  std::uint32_t cursor = 0;
  for (int guard = 0; guard < 10000 && cursor < log.span(); ++guard) {
    LogRecord r[5];
    std::size_t n = 0;
    std::uint32_t next = 0;
    EXPECT_EQ(log.read(cursor, r, 5, 7, n, next), Status::Ok);
    out.insert(out.end(), r, r + n);
    cursor = next;
  }
  return out;
}

void expect_consecutive(const std::vector<LogRecord>& v, std::uint32_t first, std::uint32_t last) {
  ASSERT_EQ(v.size(), last - first + 1u);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(v[i].seq, first + i);
    EXPECT_EQ(v[i].payload[3], static_cast<std::uint8_t>(first + i + 3u));
  }
}

TEST(RingLog, RejectsRegionOutsideDeviceOrTooShort) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  EXPECT_EQ(log.mount(f, {6, 4}), Status::InvalidArgument);
  EXPECT_EQ(log.mount(f, {0, 1}), Status::InvalidArgument);
  EXPECT_EQ(log.append(payload(1)), Status::NotReady);
}

TEST(RingLog, AppendsInOrderAndStaysInsideItsRegion) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
  EXPECT_EQ(log.capacity(), 4 * kPerSector);
  for (std::uint32_t i = 1; i <= 20; ++i) ASSERT_EQ(log.append(payload(i)), Status::Ok);
  expect_consecutive(read_all(log), 1, 20);
  for (std::size_t s : {0u, 1u, 6u, 7u}) EXPECT_EQ(f.erase_count(s), 0u) << "sector " << s;
  EXPECT_EQ(f.erase_count(2), 1u);
  EXPECT_EQ(f.erase_count(3), 1u);
  // Remount (power cycle): same records, sequence continues.
  RingLog again;
  ASSERT_EQ(again.mount(f, kCfg), Status::Ok);
  EXPECT_EQ(again.last_seq(), 20u);
  ASSERT_EQ(again.append(payload(21)), Status::Ok);
  expect_consecutive(read_all(again), 1, 21);
}

TEST(RingLog, WrapDropsTheOldestSectorOnly) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
  const std::uint32_t n = 64 * 3 + 5;  // three laps of the 64-slot ring and 5 records
  for (std::uint32_t i = 1; i <= n; ++i) ASSERT_EQ(log.append(payload(i)), Status::Ok);
  // Head sector holds 5 new records; the other 3 sectors are full: 3*16 + 5 = 53 records.
  const std::uint32_t kept = 3 * kPerSector + 5;
  expect_consecutive(read_all(log), n - kept + 1, n);
  RingLog again;
  ASSERT_EQ(again.mount(f, kCfg), Status::Ok);
  expect_consecutive(read_all(again), n - kept + 1, n);
  // Wear: each sector erased once per lap (4 laps started on sector 2, 3 on the others).
  EXPECT_EQ(f.erase_count(2), 4u);
  EXPECT_EQ(f.erase_count(5), 3u);
}

TEST(RingLog, FullRingAtASectorBoundaryRemountsWithTheWholeRing) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
  for (std::uint32_t i = 1; i <= 64; ++i) ASSERT_EQ(log.append(payload(i)), Status::Ok);
  RingLog again;
  ASSERT_EQ(again.mount(f, kCfg), Status::Ok);
  expect_consecutive(read_all(again), 1, 64);
  ASSERT_EQ(again.append(payload(65)), Status::Ok);  // erases the first sector: 1..16 go
  expect_consecutive(read_all(again), 17, 65);
}

TEST(RingLog, PowerLossMidWriteSkipsTheTornRecordAtEveryCutPosition) {
  for (std::size_t cut = 1; cut < kSlotSize; ++cut) {
    sim::SimExternalFlash f(kSector, 8);
    RingLog log;
    ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
    for (std::uint32_t i = 1; i <= 10; ++i) ASSERT_EQ(log.append(payload(i)), Status::Ok);
    f.inject_power_cut(cut);
    EXPECT_EQ(log.append(payload(11)), Status::Io);
    // Power loss: a new boot mounts from flash alone.
    RingLog boot;
    ASSERT_EQ(boot.mount(f, kCfg), Status::Ok);
    EXPECT_EQ(boot.last_seq(), 10u) << "cut " << cut;
    EXPECT_EQ(boot.counters().bad_at_mount, 1u) << "cut " << cut;
    for (std::uint32_t i = 11; i <= 14; ++i) ASSERT_EQ(boot.append(payload(i)), Status::Ok);
    EXPECT_EQ(boot.counters().skipped_slots, 1u);
    expect_consecutive(read_all(boot), 1, 14);
  }
}

TEST(RingLog, TornWriteInTheSameBootIsNotReused) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
  ASSERT_EQ(log.append(payload(1)), Status::Ok);
  f.inject_power_cut(9);
  EXPECT_EQ(log.append(payload(2)), Status::Io);
  ASSERT_EQ(log.append(payload(3)), Status::Ok);
  const std::vector<LogRecord> v = read_all(log);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].seq, 1u);
  EXPECT_EQ(v[1].seq, 3u);  // seq 2 was torn: a gap, never a corrupt record
  EXPECT_EQ(log.counters().write_errors, 1u);
}

TEST(RingLog, PowerLossMidEraseLosesOnlyThatSector) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
  for (std::uint32_t i = 1; i <= 64; ++i) ASSERT_EQ(log.append(payload(i)), Status::Ok);
  f.inject_power_cut(100);  // the erase of the first sector stops after 100 bytes
  EXPECT_EQ(log.append(payload(65)), Status::Io);
  RingLog boot;
  ASSERT_EQ(boot.mount(f, kCfg), Status::Ok);
  EXPECT_EQ(boot.last_seq(), 64u);
  ASSERT_EQ(boot.append(payload(65)), Status::Ok);  // erases the first sector again
  expect_consecutive(read_all(boot), 17, 65);
}

TEST(RingLog, CrcErrorIsSkippedAndCounted) {
  sim::SimExternalFlash f(kSector, 8);
  RingLog log;
  ASSERT_EQ(log.mount(f, kCfg), Status::Ok);
  for (std::uint32_t i = 1; i <= 30; ++i) ASSERT_EQ(log.append(payload(i)), Status::Ok);
  // Flip one payload bit of record 7 (slot 6) and one CRC bit of record 20 (slot 19).
  f.flip_bit(kCfg.first_sector * kSector + 6 * kSlotSize + 10, 3);
  f.flip_bit(kCfg.first_sector * kSector + 19 * kSlotSize + kSlotSize - 1, 0);
  const std::vector<LogRecord> v = read_all(log);
  ASSERT_EQ(v.size(), 28u);
  for (const LogRecord& r : v) {
    EXPECT_NE(r.seq, 7u);
    EXPECT_NE(r.seq, 20u);
    EXPECT_EQ(r.payload[0], static_cast<std::uint8_t>(r.seq));
  }
  RingLog boot;
  ASSERT_EQ(boot.mount(f, kCfg), Status::Ok);
  EXPECT_EQ(boot.counters().bad_at_mount, 2u);
  EXPECT_EQ(boot.last_seq(), 30u);
}

TEST(RingLog, SeedSizes) {
  // H.2.4: ≈1.3 MB (ADCS1) and ≈1 MB (ADCS2) in 4 KiB sectors.
  EXPECT_EQ(log_sectors_for(1300000, 4096), 318u);
  EXPECT_EQ(log_sectors_for(1000000, 4096), 245u);
  sim::SimExternalFlash f;  // 2 MiB
  RingLog log;
  ASSERT_EQ(log.mount(f, {0, log_sectors_for(1300000, 4096)}), Status::Ok);
  EXPECT_EQ(kSlotSize, 161u);                             // 6 + 151 + 4
  EXPECT_EQ(log.capacity(), 318u * 25u);                  // 7950 slots of 10 samples
}

}  // namespace
}  // namespace adcs::modes
