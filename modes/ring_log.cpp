#include "modes/ring_log.hpp"

#include <cstring>

#include "modes/crc32.hpp"

namespace adcs::modes {
namespace {

constexpr std::size_t kCrcAt = kSlotSize - 4u;

std::uint32_t load32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}

void store32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

bool is_blank(const std::uint8_t (&slot)[kSlotSize]) {
  for (const std::uint8_t b : slot) {
    if (b != 0xFFu) {
      return false;
    }
  }
  return true;
}

}  // namespace

void RingLog::encode(std::uint32_t seq, const std::uint8_t (&payload)[kLogPayload],
                     std::uint8_t (&slot)[kSlotSize]) {
  slot[0] = static_cast<std::uint8_t>(kLogMagic >> 8);
  slot[1] = static_cast<std::uint8_t>(kLogMagic & 0xFFu);
  store32(slot + 2, seq);
  std::memcpy(slot + 6, payload, kLogPayload);
  store32(slot + kCrcAt, crc32(slot, kCrcAt));
}

bool RingLog::decode(const std::uint8_t (&slot)[kSlotSize], LogRecord& r) {
  const std::uint16_t magic = static_cast<std::uint16_t>((slot[0] << 8) | slot[1]);
  if (magic != kLogMagic || load32(slot + kCrcAt) != crc32(slot, kCrcAt)) {
    return false;
  }
  r.seq = load32(slot + 2);
  std::memcpy(r.payload, slot + 6, kLogPayload);
  return r.seq != 0u;
}

bool RingLog::read_slot(std::size_t slot, LogRecord& r, bool& blank) {
  std::uint8_t b[kSlotSize];
  if (flash_->read(addr(slot), b, sizeof b) != Status::Ok) {
    blank = false;
    return false;
  }
  blank = is_blank(b);
  return !blank && decode(b, r);
}

Status RingLog::mount(hal::ExternalFlash& flash, const RingLogConfig& cfg) {
  const std::size_t ss = flash.sector_size();
  if (ss < kSlotSize || cfg.sector_count < 2u || (cfg.first_sector + cfg.sector_count) * ss > flash.size()) {
    return Status::InvalidArgument;
  }
  flash_ = &flash;
  first_sector_ = cfg.first_sector;
  base_ = cfg.first_sector * ss;
  per_sector_ = ss / kSlotSize;
  sectors_ = cfg.sector_count;
  slots_ = per_sector_ * sectors_;
  head_ = tail_ = used_ = 0;
  seq_ = 0;
  cnt_ = RingLogCounters{};
  // Newest record: the highest valid seq (one read per slot, bounded by slots_).
  bool found = false;
  std::size_t newest = 0;
  for (std::size_t s = 0; s < slots_; ++s) {
    LogRecord r;
    bool blank = false;
    if (read_slot(s, r, blank)) {
      if (!found || r.seq > seq_) {
        seq_ = r.seq;
        newest = s;
        found = true;
      }
    } else if (!blank) {
      ++cnt_.bad_at_mount;
    }
  }
  if (!found) {
    return Status::Ok;  // empty log: the first append erases sector 0
  }
  head_ = (newest + 1u) % slots_;
  used_ = 1;  // placeholder so skip_nonblank() moves head only; tail is set below
  tail_ = newest;
  skip_nonblank();
  // Oldest: the first valid slot walking from the sector after the head's (the head's own
  // sector past the head holds only slots already given up) up to the head.
  const std::size_t start = head_ % per_sector_ == 0u ? head_ : ((sector_of(head_) + 1u) % sectors_) * per_sector_;
  for (std::size_t k = 0; k < slots_; ++k) {
    const std::size_t s = (start + k) % slots_;
    LogRecord r;
    bool blank = false;
    if (read_slot(s, r, blank)) {
      tail_ = s;
      break;
    }
  }
  if (slots_ == 0u) {
    return Status::InvalidArgument;  // unreachable (checked above); keeps the analyzer's path sound
  }
  used_ = (head_ + slots_ - tail_) % slots_;
  if (used_ == 0u) {
    used_ = slots_;  // every slot holds a record
  }
  return Status::Ok;
}

void RingLog::advance_head() {
  if (used_ == 0u) {
    tail_ = head_;
  }
  head_ = (head_ + 1u) % slots_;
  ++used_;
}

// Step over non-blank slots inside the head's sector (torn writes, survivors of a cut erase);
// a sector start is erased by open_slot() instead.
void RingLog::skip_nonblank() {
  for (std::size_t k = 0; k < per_sector_ && head_ % per_sector_ != 0u; ++k) {
    LogRecord r;
    bool blank = false;
    (void)read_slot(head_, r, blank);
    if (blank) {
      return;
    }
    advance_head();
    ++cnt_.skipped_slots;
  }
}

Status RingLog::open_slot() {
  skip_nonblank();
  if (head_ % per_sector_ != 0u) {
    return Status::Ok;
  }
  const std::size_t sec = sector_of(head_);
  if (used_ > 0u && sector_of(tail_) == sec) {  // wrap: the oldest sector goes
    tail_ = ((sec + 1u) % sectors_) * per_sector_;
    used_ = (head_ + slots_ - tail_) % slots_;
  }
  const Status s = flash_->erase_sector(first_sector_ + sec);
  if (s != Status::Ok) {
    ++cnt_.write_errors;
    return Status::Io;
  }
  return Status::Ok;
}

Status RingLog::append(const std::uint8_t (&payload)[kLogPayload]) {
  if (flash_ == nullptr) {
    return Status::NotReady;
  }
  if (open_slot() != Status::Ok) {
    return Status::Io;
  }
  std::uint8_t b[kSlotSize];
  encode(++seq_, payload, b);
  const Status s = flash_->program(addr(head_), b, sizeof b);
  advance_head();  // a torn slot is never reused
  if (s != Status::Ok) {
    ++cnt_.write_errors;
    return Status::Io;
  }
  ++cnt_.appended;
  return Status::Ok;
}

Status RingLog::read(std::uint32_t cursor, LogRecord* out, std::size_t max, std::size_t max_scan,
                     std::size_t& n, std::uint32_t& next) {
  n = 0;
  next = cursor;
  if (flash_ == nullptr) {
    return Status::NotReady;
  }
  if (out == nullptr && max > 0u) {
    return Status::InvalidArgument;
  }
  std::size_t i = cursor;
  for (std::size_t k = 0; k < max_scan && i < used_ && n < max; ++k, ++i) {
    bool blank = false;
    if (read_slot((tail_ + i) % slots_, out[n], blank)) {
      ++n;
    }
  }
  next = static_cast<std::uint32_t>(i);
  return Status::Ok;
}

}  // namespace adcs::modes
