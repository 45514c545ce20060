#include "can_protocol/can_interface.hpp"

#include "can_protocol/cfp.hpp"

namespace adcs::csp {

CanInterface::CanInterface(hal::CanController& ctl, const CanInterfaceConfig& cfg)
    : ctl_(ctl), cfg_(cfg), rx_(cfg.version, counters_, cfg.reassembly_timeout_us),
      bus_(cfg.bus) {}

Status CanInterface::transmit(const Packet& p, std::uint16_t via) {
  if (bus_.health() == BusHealth::BusOff || bus_.health() == BusHealth::Recovering) {
    ++counters_.tx_errors;
    return Status::Io;
  }
  hal::CanFrame frames[kMaxFramesPerPacket];
  std::size_t n = 0;
  Status s = Status::Ok;
  if (cfg_.version == Version::V1) {
    const std::uint16_t hop = via != kNoVia ? via : p.id.dst;
    if (hop > cfp1::kHostMask) {
      return Status::InvalidArgument;
    }
    s = cfp1::encode(p, static_cast<std::uint8_t>(hop), packet_counter_, frames,
                     kMaxFramesPerPacket, n);
  } else {
    // libcsp CFP2 ignores the via address: dst is always the packet's destination.
    s = cfp2::encode(p, cfg_.address, static_cast<std::uint8_t>(packet_counter_), frames,
                     kMaxFramesPerPacket, n);
  }
  if (!ok(s)) {
    return s;
  }
  ++packet_counter_;
  for (std::size_t k = 0; k < n; ++k) {
    const Status fs = ctl_.send(frames[k]);
    if (!ok(fs)) {
      ++counters_.tx_errors;
      return fs;
    }
    ++counters_.tx_frames;
  }
  ++counters_.tx_packets;
  counters_.tx_bytes += p.length;
  return Status::Ok;
}

bool CanInterface::accepts(std::uint32_t can_id) const {
  if (cfg_.promiscuous) {
    return true;
  }
  const std::uint32_t dst =
      cfg_.version == Version::V1 ? cfp1::dst(can_id) : cfp2::dst(can_id);
  return dst == cfg_.address || dst == max_address(cfg_.version);
}

Status CanInterface::poll(std::uint64_t now_us, Packet& out) {
  for (std::size_t i = 0; i < kMaxFramesPerPoll; ++i) {
    hal::CanFrame f;
    if (!ok(ctl_.receive(f))) {
      return Status::NotReady;
    }
    if (!accepts(f.id)) {
      continue;
    }
    if (rx_.push(f, now_us, out) == Status::Ok) {
      counters_.rx_bytes += out.length;
      return Status::Ok;
    }
  }
  return Status::NotReady;
}

void CanInterface::tick(std::uint64_t now_us) {
  (void)rx_.expire(now_us);
  if (bus_.update(ctl_.error_counters(), now_us, counters_)) {
    ctl_.request_recovery();
  }
}

}  // namespace adcs::csp
