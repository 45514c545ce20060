// One CSP interface on one CAN controller: fragments outgoing packets (CFP v1 or CFP2 by
// version), reassembles incoming frames, filters by CFP destination, supervises the bus.
// The only hardware seam is hal::CanController (send frame / receive frame).
#pragma once
#include <cstdint>

#include "can_protocol/bus_monitor.hpp"
#include "can_protocol/counters.hpp"
#include "can_protocol/csp_config.hpp"
#include "can_protocol/csp_types.hpp"
#include "can_protocol/reassembler.hpp"
#include "common/core/status.hpp"
#include "hal/can.hpp"

namespace adcs::csp {

inline constexpr std::uint16_t kNoVia = 0xFFFFu;

/// Where the router sends packets: a function pointer and its context rather than a
/// virtual interface, so no vtable/typeinfo crosses the -fno-rtti boundary (host tests run
/// with RTTI and UBSan's vptr check, which needs typeinfo for every polymorphic class).
struct PacketSink {
  using Fn = Status (*)(void* ctx, const Packet& p, std::uint16_t via);
  Fn fn = nullptr;
  void* ctx = nullptr;
  /// Transmit a finished packet (trailers already applied). via: next hop or kNoVia.
  [[nodiscard]] Status transmit(const Packet& p, std::uint16_t via) const {
    return fn != nullptr ? fn(ctx, p, via) : Status::NotReady;
  }
};

struct CanInterfaceConfig {
  Version version = Version::V2;
  std::uint16_t address = 0;  //!< own CSP address (v2: low 6 bits are the CFP2 sender)
  bool promiscuous = false;   //!< accept frames for any CFP destination
  std::uint64_t reassembly_timeout_us = kDefaultReassemblyTimeout_us;  //!< [us]
  BusMonitorConfig bus{};
};

class CanInterface {
 public:
  CanInterface(hal::CanController& ctl, const CanInterfaceConfig& cfg);

  /// Fragment and queue all frames. Io while bus-off; Busy if the controller queue fills
  /// part-way (the receiver then times the partial packet out; tx_errors counts it).
  [[nodiscard]] Status transmit(const Packet& p, std::uint16_t via);
  /// This interface as the router's output.
  PacketSink sink() { return PacketSink{&CanInterface::transmit_thunk, this}; }
  /// Drain up to kMaxFramesPerPoll frames; Ok as soon as one packet is complete (in out),
  /// NotReady when the controller has nothing more.
  [[nodiscard]] Status poll(std::uint64_t now_us, Packet& out);
  /// Periodic housekeeping: reassembly timeouts and bus-off supervision.
  void tick(std::uint64_t now_us);

  const IfCounters& counters() const { return counters_; }
  IfCounters& counters() { return counters_; }
  const BusMonitor& bus() const { return bus_; }
  BusMonitor& bus() { return bus_; }
  const CanInterfaceConfig& config() const { return cfg_; }
  std::size_t free_rx_slots() const { return rx_.free_slots(); }

 private:
  bool accepts(std::uint32_t can_id) const;
  static Status transmit_thunk(void* self, const Packet& p, std::uint16_t via) {
    return static_cast<CanInterface*>(self)->transmit(p, via);
  }

  hal::CanController& ctl_;
  CanInterfaceConfig cfg_;
  IfCounters counters_{};
  Reassembler<kRxSlots> rx_;
  BusMonitor bus_;
  std::uint16_t packet_counter_ = 0;  //!< CFP v1 identifier / CFP2 sender counter
};

}  // namespace adcs::csp
