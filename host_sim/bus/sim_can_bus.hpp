// Simulated in-process CAN bus with a bit-timing model (issue E deliverable 2, the third
// backend next to SocketCAN and udp:PORT). Host-only code.
//
// * Nodes attach() and each gets a hal::CanController endpoint; firmware nodes, device
//   models and the ground tool of one host_sim run share one bus.
// * Simulated time is advanced by the caller (advance_to); nothing reads a clock.
// * Each endpoint has a FIFO TX queue; whenever the bus is idle, the head frames pending at
//   that instant arbitrate and the lowest identifier wins (CAN's dominant-0 bitwise
//   arbitration). Lower ids therefore never wait for more than the frame in progress.
// * A frame occupies the bus for can_frame_bits().total bits (exact stuffing by default,
//   or the worst case) at the configured bitrate; every other endpoint receives it at the
//   end of its EOF field (before the 3-bit intermission). The sender does not receive its
//   own frame (SocketCAN's default, as the other backends).
// * Bounded queues: send() returns Busy when the TX queue is full; a full RX queue drops the
//   newest frame and counts it (rx_overflows).
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "hal/can.hpp"

namespace adcs::sim {

struct SimCanBusConfig {
  std::uint32_t bitrate_bps = 1000000;  //!< [bit/s] nominal bitrate
  bool worst_case_stuffing = false;     //!< true: every frame takes can_frame_bits_worst()
  std::size_t tx_depth = 64;            //!< frames per endpoint TX queue (one CSP packet = 33)
  std::size_t rx_depth = 256;           //!< frames per endpoint RX queue
};

struct SimCanBusStats {
  std::uint64_t frames = 0;         //!< frames transmitted on the bus
  std::uint64_t bits = 0;           //!< [bit] bus bits including stuffing and intermission
  std::uint64_t stuff_bits = 0;     //!< [bit]
  std::uint64_t busy_ns = 0;        //!< [ns] time the bus was occupied
  std::uint64_t arbitrations_lost = 0;  //!< head frames that lost arbitration to a lower id
};

class SimCanBus;

/// One node's controller on the simulated bus.
class SimCanEndpoint final : public hal::CanController {
 public:
  /// Queue a frame at the bus's current time; Busy if the TX queue is full,
  /// InvalidArgument for id > 29 bits or dlc > 8, Io while bus-off (set_bus_off).
  Status send(const hal::CanFrame& frame) override;
  /// Oldest received frame; NotReady when none.
  Status receive(hal::CanFrame& frame) override;
  hal::CanErrorCounters error_counters() const override;
  void request_recovery() override;

  /// Fault injection: force this controller bus-off (TX queue flushed) or back.
  void set_bus_off(bool off);
  /// Bus time at which the oldest queued RX frame arrived ([ns]); 0 if none.
  std::uint64_t oldest_rx_time_ns() const;
  std::size_t tx_pending() const { return tx_.size(); }
  std::size_t rx_pending() const { return rx_.size(); }
  std::uint64_t tx_frames() const { return tx_frames_; }
  std::uint64_t rx_frames() const { return rx_frames_; }
  std::uint64_t rx_overflows() const { return rx_overflows_; }
  std::uint64_t recovery_requests() const { return recovery_requests_; }
  const std::string& name() const { return name_; }

 private:
  friend class SimCanBus;
  struct Pending {
    hal::CanFrame frame;
    std::uint64_t t_ns;  //!< [ns] enqueue time (TX) or arrival time (RX)
  };
  SimCanEndpoint(SimCanBus& bus, std::string name) : bus_(bus), name_(std::move(name)) {}

  SimCanBus& bus_;
  std::string name_;
  std::deque<Pending> tx_;
  std::deque<Pending> rx_;
  bool bus_off_ = false;
  std::uint64_t tx_frames_ = 0, rx_frames_ = 0, rx_overflows_ = 0, recovery_requests_ = 0;
};

class SimCanBus {
 public:
  explicit SimCanBus(const SimCanBusConfig& cfg = {});

  /// New endpoint; the reference stays valid for the bus's lifetime.
  SimCanEndpoint& attach(const std::string& name);

  /// Run arbitration and transmissions up to bus time t_ns (>= now_ns()); frames whose
  /// EOF ends by t_ns are delivered. A frame still on the wire at t_ns completes later.
  void advance_to(std::uint64_t t_ns);
  std::uint64_t now_ns() const { return now_ns_; }
  /// Bus time at which every frame queued now would be delivered if nothing else is sent.
  std::uint64_t idle_at_ns() const { return free_at_ns_; }
  /// [ns] time a frame occupies the bus (including intermission).
  std::uint64_t frame_time_ns(const hal::CanFrame& f) const;
  /// [ns] duration of n bits at the configured bitrate (rounded up to whole ns).
  std::uint64_t bits_to_ns(std::uint64_t n) const;

  const SimCanBusConfig& config() const { return cfg_; }
  const SimCanBusStats& stats() const { return stats_; }

 private:
  friend class SimCanEndpoint;
  /// Endpoint index that wins arbitration at time t (lowest id among heads pending by t),
  /// or -1 if no head is pending by t.
  int arbitrate(std::uint64_t t_ns);
  std::size_t frame_bits(const hal::CanFrame& f, std::size_t* stuff) const;

  SimCanBusConfig cfg_;
  std::vector<std::unique_ptr<SimCanEndpoint>> nodes_;
  std::uint64_t now_ns_ = 0;
  std::uint64_t free_at_ns_ = 0;  //!< [ns] end of the last frame's intermission
  SimCanBusStats stats_{};
};

}  // namespace adcs::sim
