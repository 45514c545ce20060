// Capacities of the CSP stack, in one place (override per board with -D at build time).
#pragma once
#include <cstddef>
#include <cstdint>

#ifndef ADCS_CSP_RX_SLOTS
#define ADCS_CSP_RX_SLOTS 4  // partial packets reassembled at once per interface
#endif
#ifndef ADCS_CSP_SOCKET_DEPTH
#define ADCS_CSP_SOCKET_DEPTH 2  // packets queued per socket / connection
#endif
#ifndef ADCS_CSP_MAX_CONNS
#define ADCS_CSP_MAX_CONNS 4  // connection-oriented sessions at once
#endif

namespace adcs::csp {

inline constexpr std::size_t kRxSlots = ADCS_CSP_RX_SLOTS;
inline constexpr std::size_t kSocketDepth = ADCS_CSP_SOCKET_DEPTH;
inline constexpr std::size_t kMaxConns = ADCS_CSP_MAX_CONNS;
inline constexpr std::size_t kMaxFramesPerPoll = 64;  //!< bound on one CanInterface::poll()
/// Outgoing connections take source ports above libcsp's bindable range (CSP_PORT_MAX_BIND 16).
inline constexpr std::uint8_t kFirstEphemeralPort = 17;

}  // namespace adcs::csp
