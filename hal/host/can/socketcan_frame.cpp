#include "hal/host/can/socketcan_frame.hpp"

#include <linux/can/error.h>

#include <cstring>

namespace adcs::hal {

Status to_socketcan(const CanFrame& in, can_frame& out) {
  if (in.id > kCanExtIdMask || in.dlc > CAN_MAX_DLEN) return Status::InvalidArgument;
  std::memset(&out, 0, sizeof out);
  out.can_id = in.id | CAN_EFF_FLAG;
  out.len = in.dlc;
  std::memcpy(out.data, in.data, in.dlc);
  return Status::Ok;
}

SocketCanKind classify(const can_frame& in) {
  if ((in.can_id & CAN_ERR_FLAG) != 0u) return SocketCanKind::Error;
  if (in.len > CAN_MAX_DLEN) return SocketCanKind::Malformed;
  if ((in.can_id & CAN_RTR_FLAG) != 0u) return SocketCanKind::Remote;
  if ((in.can_id & CAN_EFF_FLAG) == 0u) return SocketCanKind::StandardData;
  return SocketCanKind::ExtendedData;
}

Status from_socketcan(const can_frame& in, CanFrame& out) {
  const SocketCanKind kind = classify(in);
  if (kind == SocketCanKind::Malformed) return Status::OutOfRange;
  if (kind != SocketCanKind::ExtendedData) return Status::Unsupported;
  out = CanFrame{};
  out.id = in.can_id & CAN_EFF_MASK;
  out.dlc = in.len;
  std::memcpy(out.data, in.data, in.len);
  return Status::Ok;
}

void apply_error_frame(const can_frame& err, CanErrorCounters& counters) {
  const canid_t cls = err.can_id;
  if ((cls & CAN_ERR_FLAG) == 0u) return;
  if ((cls & CAN_ERR_RESTARTED) != 0u) counters.state = CanBusState::ErrorActive;
  if ((cls & CAN_ERR_CRTL) != 0u) {
    const unsigned crtl = err.data[1];
    if ((crtl & CAN_ERR_CRTL_ACTIVE) != 0u) counters.state = CanBusState::ErrorActive;
    if ((crtl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0u) {
      counters.state = CanBusState::ErrorPassive;
    }
  }
  if ((cls & CAN_ERR_BUSOFF) != 0u) counters.state = CanBusState::BusOff;
  if ((cls & CAN_ERR_CNT) != 0u) {
    counters.tec = err.data[6];
    counters.rec = err.data[7];
  }
}

}  // namespace adcs::hal
