// Slot liveness for the udp:PORT bus: each member holds an open-file-description read lock
// (F_OFD_SETLK) on byte `slot` of /tmp/adcs-udpbus-PORT.lock while it is a member. The
// kernel drops the lock when the member closes or dies, so "slot s is locked" means "a
// live member owns slot s" with no stale state; senders skip unlocked slots.
#pragma once
#include <string>

#include "hal/host/can/socket_util.hpp"

namespace adcs::hal::detail {

/// Path of the lock file of bus udp:base_port.
std::string udp_bus_lock_path(int base_port);

/// Open (creating if needed) the lock file; fd < 0 and a reason in `error` on failure.
UniqueFd open_udp_bus_lock(int base_port, std::string& error);

/// Take this member's read lock on byte `slot`. False with errno on failure.
bool lock_udp_bus_slot(int lock_fd, int slot);

/// True if some other open file description holds a lock on byte `slot`.
bool udp_bus_slot_live(int lock_fd, int slot);

}  // namespace adcs::hal::detail
