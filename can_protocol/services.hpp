// Standard CSP services on libcsp's port numbers (src/csp_service_handler.c):
//   0 CMP   type 0x00 request / 0xFF reply; code 1 ident: hostname[20] model[30]
//           revision[20] date[12] time[9], NUL-padded (93-byte reply, as libcsp expects)
//           code 3 if_stats: interface[11], then BE32 tx, rx, tx_error, rx_error, drop,
//           autherr, frame, txbytes, rxbytes, irq (53-byte reply)
//           code 0x41 (this project): the ident fields, then firmware version (BE32) and
//           dictionary hash (BE32) - a separate code because libcsp clients reject an
//           ident reply whose length is not exactly 93.
//   1 ping    echo the payload
//   2 ps      request must be exactly one byte 0x55; reply: task list text (<= 196 bytes)
//   3 memfree BE32 free bytes
//   4 reboot  BE32 magic 0x80078007 reboot, 0xD1E5529A shutdown; never replies
//   5 buf_free BE32 free packet buffers
//   6 uptime  BE32 seconds since boot
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/counters.hpp"
#include "can_protocol/csp_types.hpp"
#include "common/core/status.hpp"

namespace adcs::csp {

inline constexpr std::uint8_t kCmpRequest = 0x00;
inline constexpr std::uint8_t kCmpReply = 0xFF;
inline constexpr std::uint8_t kCmpIdent = 1;
inline constexpr std::uint8_t kCmpIfStats = 3;
inline constexpr std::uint8_t kCmpIdentExt = 0x41;
inline constexpr std::size_t kIfNameLen = 11;                    //!< CSP_CMP_ROUTE_IFACE_LEN
inline constexpr std::size_t kCmpIfStatsSize = 2 + kIfNameLen + 40;  // 53
inline constexpr std::size_t kHostnameLen = 20, kModelLen = 30, kRevisionLen = 20,
                             kDateLen = 12, kTimeLen = 9;
inline constexpr std::size_t kCmpIdentSize =
    2 + kHostnameLen + kModelLen + kRevisionLen + kDateLen + kTimeLen;  // 93
inline constexpr std::size_t kCmpIdentExtSize = kCmpIdentSize + 8;      // 101
inline constexpr std::uint8_t kPsRequestByte = 0x55;
inline constexpr std::size_t kPsMaxReply = 196;  //!< libcsp CSP_RPS_MTU

/// What the services need from the rest of the firmware.
class SystemControl {
 public:
  virtual void request_reboot() = 0;
  virtual void request_shutdown() = 0;
  virtual std::uint32_t memfree_bytes() const = 0;
  virtual std::uint32_t buffers_free() const = 0;
  /// Write at most cap bytes of task list text; returns the number written.
  virtual std::size_t task_list(char* out, std::size_t cap) const = 0;

 protected:
  ~SystemControl() = default;
};

struct IdentInfo {
  const char* hostname = "";
  const char* model = "";
  const char* revision = "";   //!< firmware version string
  const char* date = "";       //!< build date, libcsp uses __DATE__ ("Dec 13 2026")
  const char* time = "";       //!< build time, __TIME__ ("23:59:59")
  std::uint32_t firmware_version = 0;  //!< major<<16 | minor<<8 | patch
  std::uint32_t dictionary_hash = 0;   //!< hash of the telecommand/telemetry dictionary
};

class Services {
 public:
  Services(const IdentInfo& ident, SystemControl& sys) : ident_(ident), sys_(sys) {}
  /// Interface reported by CMP if_stats (libcsp's CAN interface is named "CAN").
  void set_interface(const char* name, const IfCounters* counters) {
    if_name_ = name;
    if_counters_ = counters;
  }
  /// Build the reply to req (port = req.id.dport). Ok: send reply (header not yet set);
  /// NotReady: no reply (reboot, malformed or unknown request).
  [[nodiscard]] Status handle(const Packet& req, std::uint64_t now_us, Packet& reply);

 private:
  Status cmp(const Packet& req, Packet& reply) const;
  Status if_stats(const Packet& req, Packet& reply) const;

  IdentInfo ident_;
  SystemControl& sys_;
  const char* if_name_ = "CAN";
  const IfCounters* if_counters_ = nullptr;
};

}  // namespace adcs::csp
