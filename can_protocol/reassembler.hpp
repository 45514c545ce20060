// CFP v1 / CFP2 reassembly into a bounded pool of slots (no heap). Time is passed in.
//
// push() returns:
//   Ok              a packet is complete and copied to `out`
//   NotReady        frame accepted, packet still incomplete
//   InvalidArgument malformed / orphan / out-of-order frame: dropped and counted
//   OutOfRange      overflow guard: DLC > 8, length > MTU, more data than announced
//   NoResource      BEGIN frame while every slot is busy: dropped and counted
// A partial packet is discarded (drops++) whenever one of its frames is rejected, so a
// corrupt packet is never delivered. Expiry (timeouts++, drops++) happens in expire() and
// before every slot allocation.
//
// Order tolerance (docs/CSP.md): CFP v1 frames carry a unique 'remain' index, so MORE frames
// may arrive in any order after their BEGIN. CFP2 carries only a 3-bit counter and no
// length, so anything but the next expected counter drops the packet.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/counters.hpp"
#include "can_protocol/csp_types.hpp"
#include "common/core/status.hpp"
#include "hal/can.hpp"

namespace adcs::csp {

/// libcsp PBUF_TIMEOUT_MS is 1000 ms.
inline constexpr std::uint64_t kDefaultReassemblyTimeout_us = 1000000u;

struct RxSlot {
  bool used = false;
  std::uint32_t key = 0;        //!< CAN id bits under the version's connection mask
  std::uint64_t start_us = 0;   //!< [us] time of the BEGIN frame
  std::uint8_t last_index = 0;  //!< v1: remain field of BEGIN (= frames - 1)
  std::uint64_t got_mask = 0;   //!< v1: bit k set when frame k arrived
  std::uint8_t next_fc = 0;     //!< v2: expected fragment counter
  Packet pkt{};
};

class ReassemblerCore {
 public:
  ReassemblerCore(Version v, RxSlot* slots, std::size_t n, std::uint64_t timeout_us,
                  IfCounters& counters);

  [[nodiscard]] Status push(const hal::CanFrame& f, std::uint64_t now_us, Packet& out);
  /// Free every slot older than the timeout; returns how many were freed.
  std::size_t expire(std::uint64_t now_us);
  std::size_t free_slots() const;
  Version version() const { return version_; }

 private:
  Status push_v1(const hal::CanFrame& f, std::uint64_t now_us, Packet& out);
  Status begin_v1(const hal::CanFrame& f, std::uint64_t now_us, Packet& out);
  Status more_v1(const hal::CanFrame& f, Packet& out);
  Status push_v2(const hal::CanFrame& f, std::uint64_t now_us, Packet& out);
  RxSlot* find(std::uint32_t key);
  RxSlot* begin_slot(std::uint32_t key, std::uint64_t now_us);
  Status discard(RxSlot& s, Status why);
  Status deliver(RxSlot& s, Packet& out);
  Status single_frame(const hal::CanFrame& f, std::uint32_t key, const CspId& id, Packet& out);

  Version version_;
  RxSlot* slots_;
  std::size_t n_;
  std::uint64_t timeout_us_;
  IfCounters& c_;
};

/// Reassembler with N inline slots (N partial packets in flight at once).
template <std::size_t N>
class Reassembler {
  static_assert(N > 0 && N <= 32, "pool size");

 public:
  Reassembler(Version v, IfCounters& counters,
              std::uint64_t timeout_us = kDefaultReassemblyTimeout_us)
      : core_(v, slots_, N, timeout_us, counters) {}
  [[nodiscard]] Status push(const hal::CanFrame& f, std::uint64_t now_us, Packet& out) {
    return core_.push(f, now_us, out);
  }
  std::size_t expire(std::uint64_t now_us) { return core_.expire(now_us); }
  std::size_t free_slots() const { return core_.free_slots(); }
  static constexpr std::size_t capacity() { return N; }

 private:
  RxSlot slots_[N]{};
  ReassemblerCore core_;
};

}  // namespace adcs::csp
