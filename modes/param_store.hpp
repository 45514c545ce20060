// Triple-redundant parameter store over hal::Nvm (seed 001 App. H.1.1: "Three sets of identical
// variables should be kept"; Table H.2 variables: modes/adcs_params.hpp).
//
// Each record is kept in three copies; each copy starts on its own page so one page write never
// touches two copies. Copy layout (little endian):
//   [0] magic 0xA5  [1] record id  [2] layout version  [3] flags  [4..7] sequence number
//   [8..9] payload length  [10..] payload  [..+4] CRC-32 of everything before it.
// Update (atomic per value): sequence + 1, then copy 0, copy 1, copy 2, page by page. A power
// cut tears at most one copy (CRC fails); the others hold the old or the updated sequence, and the
// reader takes the CRC-valid copy with the newest sequence (serial-number comparison), so every
// value reads back old or updated. Repair: copies that are invalid or stale are rewritten with the
// chosen value; each repair is an event. Scrubbing: scrub_step() checks one record per call.
// Beyond repair (no CRC-valid copy, or the valid copies disagree with no majority, or a layout
// version mismatch): ordinary records fall back to their defaults (event); security records
// (keys, replay counters) never do: the store reports security_lost() and the node must refuse
// mutating commands until re-keyed (writing the security records clears it). Blank copies (all
// 0xFF: never written) are a normal first boot: defaults, not an error. Secret records are never
// returned by read_public() (telemetry path).
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"
#include "hal/nvm.hpp"
#include "modes/event_queue.hpp"

namespace adcs::modes {

inline constexpr std::size_t kMaxRecordSize = 140;  //!< [byte] payload (the TLE record: 138)
inline constexpr std::size_t kMaxRecords = 8;
/// [byte] RAM cache of all payloads together (records packed: the ADCS table needs 282 B).
inline constexpr std::size_t kCacheBytes = 320;
inline constexpr std::size_t kCopies = 3;
inline constexpr std::size_t kCopyHeader = 10;      //!< [byte]
inline constexpr std::size_t kCopyOverhead = kCopyHeader + 4;

enum RecordFlags : std::uint8_t {
  kRecSecurity = 1U << 0,  //!< never falls back to defaults (keys, replay counters)
  kRecSecret = 1U << 1,    //!< never readable through telemetry (keys)
};

struct RecordSpec {
  std::uint8_t id;               //!< stable record id (stored in every copy)
  std::uint8_t version;          //!< layout version; a mismatch means "beyond repair"
  std::uint16_t size;            //!< [byte] payload, <= kMaxRecordSize
  std::uint8_t flags;            //!< RecordFlags
  const std::uint8_t* defaults;  //!< size bytes (ignored for security records: zeros)
};

/// State of a record after the last load/scrub.
enum class RecordState : std::uint8_t {
  Ok,              //!< three good copies
  Repaired,        //!< one or two copies were rewritten
  Blank,           //!< never written: defaults (first boot)
  DefaultsLoaded,  //!< beyond repair: defaults written
  SecurityLost,    //!< security record beyond repair: value unknown, not defaulted
};

enum class StoreEventKind : std::uint8_t {
  CopyRepairedCrc,    //!< copy failed its CRC / header check, rewritten
  CopyRepairedStale,  //!< copy had an older sequence or a minority payload, rewritten
  DefaultsLoaded,
  SecurityLost,
  WriteFailed,        //!< a page write failed (power cut, bus error)
};

struct StoreEvent {
  StoreEventKind kind = StoreEventKind::CopyRepairedCrc;
  std::uint8_t record = 0;  //!< index into the spec table
  std::uint8_t copy = 0;
};

/// Result of voting over the three copies in NVM.
struct Vote {
  bool have_value = false;
  bool blank = false;          //!< all three copies erased
  std::uint8_t valid_mask = 0; //!< bit c: copy c CRC/header-valid
  std::uint8_t good_mask = 0;  //!< bit c: copy c holds exactly the chosen (seq, payload)
  std::uint32_t seq = 0;
};

class ParamStore {
 public:
  using Events = EventQueue<StoreEvent, 16>;

  /// Records are laid out from page `base_page` on; init() checks that they fit (pages, and
  /// the payloads together in kCacheBytes).
  ParamStore(hal::Nvm& nvm, const RecordSpec* specs, std::size_t n, std::size_t base_page = 0);

  /// Load every record (vote, repair, defaults). Ok unless the layout does not fit the NVM or
  /// an NVM access failed (the records are then still usable from defaults where allowed).
  [[nodiscard]] Status init();

  /// Copy of the cached value (secret records too: flight-internal use only).
  [[nodiscard]] Status read(std::size_t idx, std::uint8_t* out, std::size_t len) const;
  /// Telemetry path: refuses secret records (Unsupported).
  [[nodiscard]] Status read_public(std::size_t idx, std::uint8_t* out, std::size_t len) const;
  /// Atomic update of the three copies; the cache changes only when all three are written.
  [[nodiscard]] Status write(std::size_t idx, const std::uint8_t* data, std::size_t len);

  /// Vote over the NVM copies of record idx without writing; `out` gets the chosen payload.
  [[nodiscard]] Status vote(std::size_t idx, Vote& v, std::uint8_t* out) const;
  /// Vote and repair record idx now (also refreshes the cache).
  [[nodiscard]] Status scrub_record(std::size_t idx);
  /// Background scrubbing: one record per call, round robin.
  [[nodiscard]] Status scrub_step();

  RecordState state(std::size_t idx) const { return state_[idx]; }
  bool security_lost() const;
  std::size_t record_count() const { return n_; }
  std::size_t copy_offset(std::size_t idx, std::size_t copy) const;  //!< [byte] in NVM
  std::size_t copy_length(std::size_t idx) const { return specs_[idx].size + kCopyOverhead; }
  std::uint32_t sequence(std::size_t idx) const { return seq_[idx]; }
  Events& events() { return events_; }

 private:
  [[nodiscard]] Status write_copy(std::size_t idx, std::size_t copy, std::uint32_t seq,
                                  const std::uint8_t* payload);
  [[nodiscard]] Status load(std::size_t idx);
  void event(StoreEventKind k, std::size_t idx, std::size_t copy);

  hal::Nvm& nvm_;
  const RecordSpec* specs_;
  std::size_t n_;
  std::size_t base_page_;
  std::size_t pages_per_copy_[kMaxRecords]{};
  std::size_t first_page_[kMaxRecords]{};
  std::uint16_t cache_off_[kMaxRecords]{};  //!< [byte] payload offset of each record in cache_
  std::uint8_t cache_[kCacheBytes]{};
  std::uint32_t seq_[kMaxRecords]{};
  RecordState state_[kMaxRecords]{};
  std::size_t scrub_next_ = 0;
  bool layout_ok_ = false;
  Events events_{};
};

}  // namespace adcs::modes
