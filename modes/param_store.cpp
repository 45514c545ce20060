// Triple-redundant parameter store; see param_store.hpp for the layout and the update protocol.
#include "modes/param_store.hpp"

#include <cstring>

#include "modes/crc32.hpp"

namespace adcs::modes {

namespace {

constexpr std::uint8_t kMagic = 0xA5;
constexpr std::size_t kCopyMax = kMaxRecordSize + kCopyOverhead;

void put32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
  p[2] = static_cast<std::uint8_t>(v >> 16);
  p[3] = static_cast<std::uint8_t>(v >> 24);
}
std::uint32_t get32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
/// RFC 1982 serial-number comparison: a newer than b.
bool seq_newer(std::uint32_t a, std::uint32_t b) {
  return a != b && static_cast<std::uint32_t>(a - b) < 0x80000000U;
}
bool all_erased(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] != 0xFFU) return false;
  }
  return true;
}

}  // namespace

ParamStore::ParamStore(hal::Nvm& nvm, const RecordSpec* specs, std::size_t n, std::size_t base_page)
    : nvm_(nvm), specs_(specs), n_(n > kMaxRecords ? kMaxRecords : n), base_page_(base_page) {}

std::size_t ParamStore::copy_offset(std::size_t idx, std::size_t copy) const {
  return (first_page_[idx] + copy * pages_per_copy_[idx]) * nvm_.page_size();
}

void ParamStore::event(StoreEventKind k, std::size_t idx, std::size_t copy) {
  StoreEvent e;
  e.kind = k;
  e.record = static_cast<std::uint8_t>(idx);
  e.copy = static_cast<std::uint8_t>(copy);
  events_.push(e);
}

bool ParamStore::security_lost() const {
  for (std::size_t i = 0; i < n_; ++i) {
    if (state_[i] == RecordState::SecurityLost) return true;
  }
  return false;
}

Status ParamStore::init() {
  const std::size_t ps = nvm_.page_size();
  std::size_t page = base_page_;
  layout_ok_ = false;
  if (ps == 0) return Status::InvalidArgument;
  std::size_t cached = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    if (specs_[i].size == 0 || specs_[i].size > kMaxRecordSize) return Status::InvalidArgument;
    if (specs_[i].size > kCacheBytes - cached) return Status::NoResource;
    cache_off_[i] = static_cast<std::uint16_t>(cached);
    cached += specs_[i].size;
    pages_per_copy_[i] = (specs_[i].size + kCopyOverhead + ps - 1) / ps;
    first_page_[i] = page;
    page += kCopies * pages_per_copy_[i];
  }
  if (page > nvm_.page_count()) return Status::NoResource;
  layout_ok_ = true;
  Status worst = Status::Ok;
  for (std::size_t i = 0; i < n_; ++i) {
    const Status s = load(i);
    if (s != Status::Ok) worst = s;
  }
  return worst;
}

Status ParamStore::vote(std::size_t idx, Vote& v, std::uint8_t* out) const {
  v = Vote{};
  if (!layout_ok_ || idx >= n_) return Status::InvalidArgument;
  const RecordSpec& sp = specs_[idx];
  const std::size_t len = sp.size + kCopyOverhead;
  std::uint8_t buf[kCopies][kCopyMax];
  std::uint32_t seq[kCopies]{};
  std::size_t erased = 0;
  for (std::size_t c = 0; c < kCopies; ++c) {
    const Status s = nvm_.read(copy_offset(idx, c), buf[c], len);
    if (s != Status::Ok) return s;
    if (all_erased(buf[c], len)) ++erased;
    const bool header_ok = buf[c][0] == kMagic && buf[c][1] == sp.id && buf[c][2] == sp.version &&
                           (static_cast<std::size_t>(buf[c][8]) | (static_cast<std::size_t>(buf[c][9]) << 8)) == sp.size;
    if (header_ok && crc32(buf[c], len - 4) == get32(buf[c] + len - 4)) {
      v.valid_mask = static_cast<std::uint8_t>(v.valid_mask | (1U << c));
      seq[c] = get32(buf[c] + 4);
    }
  }
  v.blank = erased == kCopies;
  // Newest sequence among the valid copies.
  bool any = false;
  std::uint32_t best = 0;
  for (std::size_t c = 0; c < kCopies; ++c) {
    if ((v.valid_mask & (1U << c)) == 0) continue;
    if (!any || seq_newer(seq[c], best)) best = seq[c];
    any = true;
  }
  if (!any) return Status::Ok;
  // Among the copies with that sequence, the payload held by a majority (or the only one).
  std::size_t chosen = kCopies;
  for (std::size_t c = 0; c < kCopies && chosen == kCopies; ++c) {
    if ((v.valid_mask & (1U << c)) == 0 || seq[c] != best) continue;
    std::size_t agree = 0, with_seq = 0;
    for (std::size_t d = 0; d < kCopies; ++d) {
      if ((v.valid_mask & (1U << d)) == 0 || seq[d] != best) continue;
      ++with_seq;
      if (std::memcmp(buf[c] + kCopyHeader, buf[d] + kCopyHeader, sp.size) == 0) ++agree;
    }
    if (2 * agree > with_seq) chosen = c;
  }
  if (chosen == kCopies) return Status::Ok;  // valid copies disagree, no majority
  v.have_value = true;
  v.seq = best;
  std::memcpy(out, buf[chosen] + kCopyHeader, sp.size);
  for (std::size_t c = 0; c < kCopies; ++c) {
    if ((v.valid_mask & (1U << c)) != 0 && seq[c] == best &&
        std::memcmp(buf[c] + kCopyHeader, out, sp.size) == 0) {
      v.good_mask = static_cast<std::uint8_t>(v.good_mask | (1U << c));
    }
  }
  return Status::Ok;
}

Status ParamStore::write_copy(std::size_t idx, std::size_t copy, std::uint32_t seq,
                              const std::uint8_t* payload) {
  const RecordSpec& sp = specs_[idx];
  const std::size_t len = sp.size + kCopyOverhead;
  std::uint8_t buf[kCopyMax];
  buf[0] = kMagic;
  buf[1] = sp.id;
  buf[2] = sp.version;
  buf[3] = sp.flags;
  put32(buf + 4, seq);
  buf[8] = static_cast<std::uint8_t>(sp.size);
  buf[9] = static_cast<std::uint8_t>(sp.size >> 8);
  std::memcpy(buf + kCopyHeader, payload, sp.size);
  put32(buf + len - 4, crc32(buf, len - 4));
  const std::size_t ps = nvm_.page_size();
  const std::size_t off = copy_offset(idx, copy);
  for (std::size_t done = 0; done < len; done += ps) {
    const std::size_t chunk = len - done < ps ? len - done : ps;
    const Status s = nvm_.write_page(off + done, buf + done, chunk);
    if (s != Status::Ok) {
      event(StoreEventKind::WriteFailed, idx, copy);
      return s;
    }
  }
  return Status::Ok;
}

Status ParamStore::load(std::size_t idx) {
  const RecordSpec& sp = specs_[idx];
  Vote v;
  std::uint8_t val[kMaxRecordSize];
  const Status s = vote(idx, v, val);
  if (s != Status::Ok) return s;
  const bool security = (sp.flags & kRecSecurity) != 0;
  if (!v.have_value) {
    if (security && !v.blank) {
      std::memset(cache_ + cache_off_[idx], 0, sp.size);
      if (state_[idx] != RecordState::SecurityLost) event(StoreEventKind::SecurityLost, idx, 0);
      state_[idx] = RecordState::SecurityLost;
      return Status::Crc;
    }
    if (security || sp.defaults == nullptr) {
      std::memset(val, 0, sp.size);
    } else {
      std::memcpy(val, sp.defaults, sp.size);
    }
    const std::uint32_t seq = seq_[idx] + 1;
    for (std::size_t c = 0; c < kCopies; ++c) {
      const Status w = write_copy(idx, c, seq, val);
      if (w != Status::Ok) return w;
    }
    std::memcpy(cache_ + cache_off_[idx], val, sp.size);
    seq_[idx] = seq;
    if (!v.blank) event(StoreEventKind::DefaultsLoaded, idx, 0);
    state_[idx] = v.blank ? RecordState::Blank : RecordState::DefaultsLoaded;
    return Status::Ok;
  }
  bool repaired = false;
  for (std::size_t c = 0; c < kCopies; ++c) {
    if ((v.good_mask & (1U << c)) != 0) continue;
    const Status w = write_copy(idx, c, v.seq, val);
    if (w != Status::Ok) return w;
    event((v.valid_mask & (1U << c)) != 0 ? StoreEventKind::CopyRepairedStale
                                          : StoreEventKind::CopyRepairedCrc,
          idx, c);
    repaired = true;
  }
  std::memcpy(cache_ + cache_off_[idx], val, sp.size);
  seq_[idx] = v.seq;
  if (repaired) {
    state_[idx] = RecordState::Repaired;
  } else if (state_[idx] != RecordState::Blank && state_[idx] != RecordState::DefaultsLoaded) {
    state_[idx] = RecordState::Ok;
  }
  return Status::Ok;
}

Status ParamStore::read(std::size_t idx, std::uint8_t* out, std::size_t len) const {
  if (!layout_ok_ || idx >= n_ || len != specs_[idx].size) return Status::InvalidArgument;
  if (state_[idx] == RecordState::SecurityLost) return Status::Crc;
  std::memcpy(out, cache_ + cache_off_[idx], len);
  return Status::Ok;
}

Status ParamStore::read_public(std::size_t idx, std::uint8_t* out, std::size_t len) const {
  if (idx < n_ && (specs_[idx].flags & kRecSecret) != 0) return Status::Unsupported;
  return read(idx, out, len);
}

Status ParamStore::write(std::size_t idx, const std::uint8_t* data, std::size_t len) {
  if (!layout_ok_ || idx >= n_ || len != specs_[idx].size) return Status::InvalidArgument;
  const std::uint32_t seq = seq_[idx] + 1;
  for (std::size_t c = 0; c < kCopies; ++c) {
    const Status s = write_copy(idx, c, seq, data);
    if (s != Status::Ok) {
      seq_[idx] = seq;  // never reuse a sequence number for a different payload
      return s;
    }
  }
  std::memcpy(cache_ + cache_off_[idx], data, len);
  seq_[idx] = seq;
  state_[idx] = RecordState::Ok;
  return Status::Ok;
}

Status ParamStore::scrub_record(std::size_t idx) {
  if (!layout_ok_ || idx >= n_) return Status::InvalidArgument;
  return load(idx);
}

Status ParamStore::scrub_step() {
  if (!layout_ok_ || n_ == 0) return Status::NotReady;
  const std::size_t i = scrub_next_;
  scrub_next_ = (scrub_next_ + 1) % n_;
  return load(i);
}

}  // namespace adcs::modes
