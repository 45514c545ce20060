#include "can_protocol/reassembler.hpp"

#include <cstring>

#include "can_protocol/byte_order.hpp"
#include "can_protocol/cfp.hpp"
#include "can_protocol/csp_header.hpp"

namespace adcs::csp {

ReassemblerCore::ReassemblerCore(Version v, RxSlot* slots, std::size_t n,
                                 std::uint64_t timeout_us, IfCounters& counters)
    : version_(v), slots_(slots), n_(n), timeout_us_(timeout_us), c_(counters) {}

std::size_t ReassemblerCore::expire(std::uint64_t now_us) {
  std::size_t freed = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    RxSlot& s = slots_[i];
    if (s.used && now_us - s.start_us > timeout_us_) {
      s.used = false;
      ++c_.timeouts;
      ++c_.drops;
      ++freed;
    }
  }
  return freed;
}

std::size_t ReassemblerCore::free_slots() const {
  std::size_t k = 0;
  for (std::size_t i = 0; i < n_; ++i) {
    k += slots_[i].used ? 0u : 1u;
  }
  return k;
}

RxSlot* ReassemblerCore::find(std::uint32_t key) {
  for (std::size_t i = 0; i < n_; ++i) {
    if (slots_[i].used && slots_[i].key == key) {
      return &slots_[i];
    }
  }
  return nullptr;
}

// A BEGIN for a key already in progress restarts it (the old partial packet is dropped,
// as libcsp reuses the buffer); otherwise a free slot is taken after expiring old ones.
RxSlot* ReassemblerCore::begin_slot(std::uint32_t key, std::uint64_t now_us) {
  RxSlot* s = find(key);
  if (s != nullptr) {
    ++c_.drops;
  } else {
    (void)expire(now_us);
    for (std::size_t i = 0; i < n_ && s == nullptr; ++i) {
      if (!slots_[i].used) {
        s = &slots_[i];
      }
    }
    if (s == nullptr) {
      ++c_.pool_exhausted;
      return nullptr;
    }
  }
  s->used = true;
  s->key = key;
  s->start_us = now_us;
  s->got_mask = 0;
  s->last_index = 0;
  s->next_fc = 0;
  s->pkt.length = 0;
  return s;
}

Status ReassemblerCore::discard(RxSlot& s, Status why) {
  s.used = false;
  ++c_.drops;
  if (why == Status::OutOfRange) {
    ++c_.overflows;
  } else {
    ++c_.frame_errors;
  }
  return why;
}

Status ReassemblerCore::deliver(RxSlot& s, Packet& out) {
  s.used = false;
  out = s.pkt;
  ++c_.rx_packets;
  return Status::Ok;
}

// A valid single-frame packet needs no slot, so it gets through while the pool is full
// (e.g. a ping during a flood of first fragments). Like any BEGIN it ends a partial packet
// with the same key.
Status ReassemblerCore::single_frame(const hal::CanFrame& f, std::uint32_t key, const CspId& id,
                                     Packet& out) {
  RxSlot* old = find(key);
  if (old != nullptr) {
    old->used = false;
    ++c_.drops;
  }
  const std::size_t off = version_ == Version::V1 ? cfp1::kBeginOverhead : cfp2::kBeginOverhead;
  out.id = id;
  out.length = static_cast<std::uint16_t>(f.dlc - off);
  std::memcpy(out.data, f.data + off, out.length);
  ++c_.rx_packets;
  return Status::Ok;
}

Status ReassemblerCore::push(const hal::CanFrame& f, std::uint64_t now_us, Packet& out) {
  ++c_.rx_frames;
  if (f.dlc > 8u) {
    // A frame of a packet in progress is unusable: the packet goes with it.
    const std::uint32_t mask = version_ == Version::V1 ? cfp1::kConnMask : cfp2::kConnMask;
    RxSlot* s = find(f.id & mask);
    if (s != nullptr) {
      return discard(*s, Status::OutOfRange);
    }
    ++c_.overflows;
    return Status::OutOfRange;
  }
  return version_ == Version::V1 ? push_v1(f, now_us, out) : push_v2(f, now_us, out);
}

Status ReassemblerCore::push_v1(const hal::CanFrame& f, std::uint64_t now_us, Packet& out) {
  return cfp1::type(f.id) == 0u ? begin_v1(f, now_us, out) : more_v1(f, out);
}

Status ReassemblerCore::begin_v1(const hal::CanFrame& f, std::uint64_t now_us, Packet& out) {
  const std::uint32_t key = f.id & cfp1::kConnMask;
  const std::uint32_t remain = cfp1::remain(f.id);
  if (f.dlc < cfp1::kBeginOverhead) {
    RxSlot* old = find(key);
    if (old != nullptr) {
      return discard(*old, Status::InvalidArgument);
    }
    ++c_.frame_errors;
    return Status::InvalidArgument;
  }
  const std::uint16_t len = load_be16(f.data + 4);
  if (remain == 0u && len <= 2u && f.dlc == cfp1::kBeginOverhead + len) {
    return single_frame(f, key, read_header(f.data, Version::V1), out);
  }
  RxSlot* s = begin_slot(key, now_us);
  if (s == nullptr) {
    return Status::NoResource;
  }
  s->pkt.id = read_header(f.data, Version::V1);
  if (len > kMtu) {
    return discard(*s, Status::OutOfRange);
  }
  if (remain + 1u != cfp1::frame_count(len)) {
    return discard(*s, Status::InvalidArgument);  // remain inconsistent with length
  }
  const std::size_t first = len < 2u ? len : 2u;
  if (f.dlc != cfp1::kBeginOverhead + first) {
    return discard(*s, f.dlc > cfp1::kBeginOverhead + first ? Status::OutOfRange
                                                             : Status::InvalidArgument);
  }
  s->pkt.length = len;
  s->last_index = static_cast<std::uint8_t>(remain);
  std::memcpy(s->pkt.data, f.data + cfp1::kBeginOverhead, first);
  s->got_mask = 1u;
  return remain == 0u ? deliver(*s, out) : Status::NotReady;
}

// MORE frames are placed by their index (BEGIN remain - remain), so order does not matter.
Status ReassemblerCore::more_v1(const hal::CanFrame& f, Packet& out) {
  const std::uint32_t remain = cfp1::remain(f.id);
  RxSlot* s = find(f.id & cfp1::kConnMask);
  if (s == nullptr) {
    ++c_.frame_errors;  // orphan: BEGIN lost, refused, or packet already dropped
    return Status::InvalidArgument;
  }
  if (remain >= s->last_index) {
    return discard(*s, Status::InvalidArgument);
  }
  const std::size_t k = s->last_index - remain;  // 1..last_index
  const std::size_t offset = 2u + 8u * (k - 1u);
  const std::size_t left = s->pkt.length - offset;
  const std::size_t expect = left < 8u ? left : 8u;
  if (f.dlc != expect) {
    return discard(*s, f.dlc > expect ? Status::OutOfRange : Status::InvalidArgument);
  }
  const std::uint64_t bit = std::uint64_t{1} << k;
  if ((s->got_mask & bit) != 0u) {
    // Repeated frame: harmless if identical (same index, same bytes), fatal otherwise.
    if (std::memcmp(s->pkt.data + offset, f.data, expect) != 0) {
      return discard(*s, Status::InvalidArgument);
    }
    return Status::NotReady;
  }
  std::memcpy(s->pkt.data + offset, f.data, expect);
  s->got_mask |= bit;
  if (s->got_mask != ((std::uint64_t{1} << (s->last_index + 1u)) - 1u)) {
    return Status::NotReady;
  }
  return deliver(*s, out);
}

Status ReassemblerCore::push_v2(const hal::CanFrame& f, std::uint64_t now_us, Packet& out) {
  const std::uint32_t key = f.id & cfp2::kConnMask;
  const bool is_end = cfp2::end(f.id);
  RxSlot* s = nullptr;
  std::size_t data_off = 0;
  if (cfp2::begin(f.id)) {
    if (f.dlc < cfp2::kBeginOverhead) {
      RxSlot* old = find(key);
      if (old != nullptr) {
        return discard(*old, Status::InvalidArgument);
      }
      ++c_.frame_errors;
      return Status::InvalidArgument;
    }
    const std::uint64_t word = (static_cast<std::uint64_t>(f.id >> cfp2::kDstShift) << 32) |
                               load_be32(f.data);
    if (is_end) {
      return single_frame(f, key, unpack_v2(word), out);
    }
    s = begin_slot(key, now_us);
    if (s == nullptr) {
      return Status::NoResource;
    }
    s->pkt.id = unpack_v2(word);
    s->next_fc = 1u;
    data_off = cfp2::kBeginOverhead;
  } else {
    s = find(key);
    if (s == nullptr) {
      ++c_.frame_errors;
      return Status::InvalidArgument;
    }
    if (cfp2::fc(f.id) != s->next_fc) {
      return discard(*s, Status::InvalidArgument);  // lost, repeated or reordered fragment
    }
    s->next_fc = static_cast<std::uint8_t>((s->next_fc + 1u) & cfp2::kFcMask);
  }
  // libcsp fills every frame but the last: a short non-END frame is not CFP2.
  if (!is_end && f.dlc != 8u) {
    return discard(*s, Status::InvalidArgument);
  }
  const std::size_t n = f.dlc - data_off;
  if (s->pkt.length + n > kMtu) {
    return discard(*s, Status::OutOfRange);
  }
  std::memcpy(s->pkt.data + s->pkt.length, f.data + data_off, n);
  s->pkt.length = static_cast<std::uint16_t>(s->pkt.length + n);
  return is_end ? deliver(*s, out) : Status::NotReady;
}

}  // namespace adcs::csp
