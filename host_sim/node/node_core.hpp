// The CSP node of a board application: CanInterface + Router + Services on one CAN
// controller, plus the dictionary services (telecommand, parameter, telemetry, dump ports)
// and the CSP reboot port, all behind the flight telecommand dispatcher
// (modes/tc_dispatch.hpp) acting on the APPLICATION's mode core through fw::AppTcTarget
// (firmware/common/app_tc_target.hpp): its mode machine, its parameter store on the board
// EEPROM, HMAC-SHA-256 authentication with the replay counter in that store. Flight code:
// the same wiring goes into firmware/ later. Used by ./adcs node and ./adcs sim --bus
// (host_sim/runner/bus_node.hpp).
//   fw::AppTcTarget tgt(app.modes());  NodeCore node(can, tgt, cfg, ident);  node.init();
//   every loop pass: tgt.set_rate(...); node.set_log_inputs(...); node.step(now_us);
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "can_protocol/socket.hpp"
#include "common/core/status.hpp"
#include "firmware/common/app_tc_target.hpp"
#include "firmware/common/board_app.hpp"
#include "hal/can.hpp"
#include "hal/nvm.hpp"
#include "host_sim/node/log_wire.hpp"
#include "host_sim/node/node_state.hpp"
#include "modes/ring_log.hpp"
#include "modes/sample_capture.hpp"
#include "modes/tc_auth.hpp"
#include "modes/tc_dispatch.hpp"

namespace adcs::node {

struct NodeConfig {
  csp::Version version = csp::Version::V2;
  std::uint16_t address = 0;
  modes::Board board = modes::Board::Adcs2;
  const char* task_names = "";          //!< ps text prefix (slot names)
  std::uint32_t (*memfree)() = nullptr; //!< platform free-memory query, nullptr: 0
  const std::uint8_t* root_key = nullptr;  //!< modes::kKeySize bytes (flash provisioning area), nullptr: none
};

inline constexpr std::size_t kSampleRows = 128;  //!< SAMPLE capture capacity (128 x 155 B = 19.8 KB RAM)

enum class Request : std::uint8_t { None, Reboot, Shutdown };

/// What the standard services ask of the node (reboot flags, ps text, counters).
class NodeSystem final : public csp::SystemControl {
 public:
  void request_reboot() override { request = Request::Reboot; }
  void request_shutdown() override { request = Request::Shutdown; }
  std::uint32_t memfree_bytes() const override { return memfree != nullptr ? memfree() : 0u; }
  std::uint32_t buffers_free() const override { return free_buffers; }
  std::size_t task_list(char* out, std::size_t cap) const override;

  Request request = Request::None;
  std::uint32_t (*memfree)() = nullptr;
  std::uint32_t free_buffers = 0;
  const char* task_names = "";
  const fw::AppCounters* app = nullptr;
};

class NodeCore {
 public:
  /// target: over the application's ModeCore (already init()ed: its store is loaded).
  NodeCore(hal::CanController& can, fw::AppTcTarget& target, const NodeConfig& cfg, const csp::IdentInfo& ident);
  /// Bind the ports, read the TEST sequence and the authentication records.
  [[nodiscard]] Status init();
  /// Integration-time provisioning of the first session key into the EEPROM (docs/MODES.md).
  /// Ok if written or already this key; Busy if another key is installed (re-key instead).
  [[nodiscard]] Status provision_key(std::uint8_t key_id, const std::uint8_t* key);
  /// Counters of the board application (control/slow cycles), shown in telemetry and ps.
  // Accessors touching sys_ are out of line: host code (RTTI, UBSan vptr checks) must not
  // access the polymorphic member compiled without RTTI (see can_interface.hpp PacketSink).
  void set_app_counters(const fw::AppCounters* app);
  /// One pass: drain CAN, route, dispatch, log, sample buffers (the application steps its
  /// mode core itself).
  void step(std::uint64_t now_us);
  /// What the application measured, estimated and commanded (log records, SAMPLE capture).
  void set_log_inputs(const LogInputs& in) { log_in_ = in; }

  /// Log a record every period_ms into the ring log on `flash` (mounted here: the oldest
  /// record and the head are found again after a power loss). docs/MODES.md "Logging".
  [[nodiscard]] Status attach_log(hal::ExternalFlash& flash, const modes::RingLogConfig& cfg,
                                  std::uint32_t period_ms);
  const modes::RingLog& ring_log() const { return log_; }

  Request pending_request() const;
  const NodeState& state() const { return st_; }
  modes::Mode mode() const { return target_.core().mode(); }
  const modes::TcCounters& tc_counters() const;
  std::uint8_t key_id() const;
  const csp::IfCounters& if_counters() const { return can_if_.counters(); }
  const csp::RouterCounters& router_counters() const { return router_.counters(); }

 private:
  void serve_socket(csp::Socket& s, std::uint64_t now_us);
  void reply_to(const csp::Packet& req, csp::Packet& reply);
  modes::TcFrame frame(const csp::Packet& req);
  void handle_reboot(const csp::Packet& req, std::uint64_t now_us);
  void handle_telemetry(const csp::Packet& req, std::uint64_t now_us, csp::Packet& reply);
  void handle_dump(const csp::Packet& req, csp::Packet& reply);
  std::size_t encode_telemetry(std::size_t index, std::uint64_t now_us, std::uint8_t* out) const;
  void record_rows(std::uint64_t now_us);
  void start_sample(std::uint64_t now_us);
  void step_log(std::uint64_t now_us);
  void add_log_sample(LogBlock& b, std::uint64_t now_us, std::uint32_t period_ms) const;
  void handle_log_dump(const csp::Packet& req, csp::Packet& reply);

  NodeConfig cfg_;
  NodeSystem sys_;
  csp::CanInterface can_if_;
  csp::Services services_;
  csp::Router router_;
  csp::Socket tc_sock_{};
  csp::Socket param_sock_{};
  csp::Socket tlm_sock_{};
  csp::Socket dump_sock_{};
  csp::Socket reboot_sock_{};
  NodeState st_{};
  fw::AppTcTarget& target_;
  modes::TcAuthenticator auth_;
  modes::TcDispatcher tc_;
  std::uint8_t hdr_[modes::kAuthHeaderSize]{};
  std::uint64_t next_sample_us_ = 0;
  LogInputs log_in_{};
  modes::RingLog log_{};
  modes::SampleCapture<kSampleRows> sample_{};
  std::uint32_t log_period_ms_ = 1000;  //!< [ms]
  std::uint64_t next_log_us_ = 0;
  LogBlock block_{};                    //!< ring-log record being filled
};

}  // namespace adcs::node
