// One-orbit ring log of fixed-size records in external NOR flash (issue F deliverable 6;
// seed 001 App. H.2.4: ≈1.3 MB at 10 Hz on ADCS1, ≈1 MB at 1 Hz on ADCS2 — the region size is
// a parameter, RingLogConfig). Flight code: no heap, bounded loops.
//
// Slot layout (kSlotSize bytes, big-endian):
//   [0..1] magic 0x4C47 ("LG")  [2..5] seq (u32, +1 per record, never 0)
//   [6..6+kLogPayload) payload  [last 4] CRC-32 (IEEE, modes/crc32.hpp) over the bytes before.
// Writing: the sector a record opens is erased first (NOR erase-before-write), so the oldest
// sector's records are dropped as the log wraps; a record is one program() call. Power loss
// mid-program leaves a torn slot (CRC fails): readers skip it, the writer never reuses it.
// mount() rebuilds the head (slot after the highest valid seq) and the oldest record from
// flash alone, so a reader finds the oldest record after a power loss.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"
#include "hal/nvm.hpp"

namespace adcs::modes {

inline constexpr std::size_t kLogPayload = 151;                 //!< [byte] caller's record body (node: log_wire.hpp)
inline constexpr std::size_t kSlotSize = 6 + kLogPayload + 4;    //!< [byte] one flash slot
inline constexpr std::uint16_t kLogMagic = 0x4C47;

struct LogRecord {
  std::uint32_t seq = 0;                 //!< 0: none
  std::uint8_t payload[kLogPayload]{};
};

struct RingLogConfig {
  std::size_t first_sector = 0;   //!< region start (sector index)
  std::size_t sector_count = 0;   //!< region length (>= 2 sectors)
};

/// Sectors for a region of at least `bytes` (H.2.4 sizes: 1.3e6 / 1.0e6 bytes).
constexpr std::size_t log_sectors_for(std::size_t bytes, std::size_t sector_size) {
  return sector_size == 0u ? 0u : (bytes + sector_size - 1u) / sector_size;
}

struct RingLogCounters {
  std::uint32_t appended = 0;
  std::uint32_t write_errors = 0;   //!< program/erase failures (slot then skipped)
  std::uint32_t skipped_slots = 0;  //!< non-blank slots the writer stepped over
  std::uint32_t bad_at_mount = 0;   //!< non-blank slots with a bad magic/CRC found by mount()
};

class RingLog {
 public:
  /// Scan the region (bounded: one read per slot) and set head/oldest. InvalidArgument if
  /// the region does not fit the device or is shorter than 2 sectors.
  [[nodiscard]] Status mount(hal::ExternalFlash& flash, const RingLogConfig& cfg);
  /// Append one record (seq assigned here). Io: the write failed, that slot is skipped.
  [[nodiscard]] Status append(const std::uint8_t (&payload)[kLogPayload]);

  /// Read valid records walking from the oldest, starting `cursor` slots after it: up to
  /// `max` records into out, scanning at most `max_scan` slots. n = records, next = cursor to
  /// continue from (== span() when done).
  [[nodiscard]] Status read(std::uint32_t cursor, LogRecord* out, std::size_t max, std::size_t max_scan,
                            std::size_t& n, std::uint32_t& next);

  bool mounted() const { return flash_ != nullptr; }
  std::uint32_t span() const { return static_cast<std::uint32_t>(used_); }  //!< slots oldest..head
  std::size_t capacity() const { return slots_; }                           //!< [slots]
  std::uint32_t last_seq() const { return seq_; }
  const RingLogCounters& counters() const { return cnt_; }

  /// Decode one slot; false if blank, bad magic or bad CRC.
  static bool decode(const std::uint8_t (&slot)[kSlotSize], LogRecord& r);
  static void encode(std::uint32_t seq, const std::uint8_t (&payload)[kLogPayload], std::uint8_t (&slot)[kSlotSize]);

 private:
  std::size_t addr(std::size_t slot) const { return base_ + slot * kSlotSize; }
  std::size_t sector_of(std::size_t slot) const { return slot / per_sector_; }
  bool read_slot(std::size_t slot, LogRecord& r, bool& blank);
  void skip_nonblank();
  [[nodiscard]] Status open_slot();
  void advance_head();

  hal::ExternalFlash* flash_ = nullptr;
  std::size_t base_ = 0;          //!< [byte] region start
  std::size_t first_sector_ = 0;
  std::size_t per_sector_ = 0;    //!< slots per sector
  std::size_t sectors_ = 0;
  std::size_t slots_ = 0;
  std::size_t head_ = 0;          //!< next slot to write
  std::size_t tail_ = 0;          //!< oldest slot still in the log
  std::size_t used_ = 0;          //!< slots from tail_ to head_
  std::uint32_t seq_ = 0;         //!< last written seq
  RingLogCounters cnt_{};
};

}  // namespace adcs::modes
