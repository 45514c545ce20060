// Pure conversions between hal::CanFrame and Linux SocketCAN's struct can_frame, and the
// mapping of SocketCAN error frames (linux/can/error.h) onto hal::CanErrorCounters.
// No sockets here, so all of it is testable on a kernel without CAN.
#pragma once
#include <linux/can.h>

#include "common/core/status.hpp"
#include "hal/can.hpp"

namespace adcs::hal {

constexpr std::uint32_t kCanExtIdMask = 0x1FFFFFFFu;  //!< 29-bit identifier (CAN 2.0B)

/// hal frame -> extended SocketCAN data frame (CAN_EFF_FLAG set, unused data zeroed).
/// InvalidArgument if the id needs more than 29 bits or dlc > 8.
[[nodiscard]] Status to_socketcan(const CanFrame& in, can_frame& out);

/// What a received struct can_frame is.
enum class SocketCanKind : std::uint8_t {
  ExtendedData,  //!< 29-bit data frame: the only kind delivered to hal users
  StandardData,  //!< 11-bit data frame (not used by CSP: ignored)
  Remote,        //!< RTR frame (ignored)
  Error,         //!< CAN_ERR_FLAG: controller/bus state report
  Malformed,     //!< length > 8
};
SocketCanKind classify(const can_frame& in);

/// SocketCAN -> hal frame. Ok only for ExtendedData; Unsupported for the other kinds,
/// OutOfRange for a length > 8. `out` is untouched on failure.
[[nodiscard]] Status from_socketcan(const can_frame& in, CanFrame& out);

/// Fold one error frame into the counters (linux/can/error.h):
///  CAN_ERR_RESTARTED or CAN_ERR_CRTL_ACTIVE -> ErrorActive; CAN_ERR_CRTL with
///  RX/TX_PASSIVE -> ErrorPassive; CAN_ERR_BUSOFF -> BusOff (dominates within one frame);
///  CAN_ERR_CNT -> tec = data[6], rec = data[7]. Warnings leave the state (hal has no
///  warning state). Frames without CAN_ERR_FLAG are ignored.
void apply_error_frame(const can_frame& err, CanErrorCounters& counters);

}  // namespace adcs::hal
