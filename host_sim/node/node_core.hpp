// A bare CSP node: CanInterface + Router + Services on one CAN controller, plus the
// dictionary services (telecommand, parameter, telemetry, dump ports) answered from a small
// in-node state (node_state.hpp). Flight code: the same wiring goes into firmware/ later.
//   NodeCore node(can, cfg, ident);  node.init();
//   every loop pass: node.step(now_us);   // poll, route, serve, housekeeping
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "can_protocol/socket.hpp"
#include "common/core/status.hpp"
#include "firmware/common/board_app.hpp"
#include "hal/can.hpp"
#include "host_sim/node/node_state.hpp"

namespace adcs::node {

struct NodeConfig {
  csp::Version version = csp::Version::V2;
  std::uint16_t address = 0;
  std::uint8_t board_mask = 0;          //!< dict::NodeSpec::mask of this board
  const char* task_names = "";          //!< ps text prefix (slot names)
  std::uint32_t (*memfree)() = nullptr; //!< platform free-memory query, nullptr: 0
};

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
  NodeCore(hal::CanController& can, const NodeConfig& cfg, const csp::IdentInfo& ident);
  [[nodiscard]] Status init();
  /// Counters of the board application (control/slow cycles), shown in telemetry and ps.
  // Accessors touching sys_ are out of line: host code (RTTI, UBSan vptr checks) must not
  // access the polymorphic member compiled without RTTI (see can_interface.hpp PacketSink).
  void set_app_counters(const fw::AppCounters* app);
  /// One pass: drain CAN, route, answer the dictionary ports, tick timeouts, sample buffers.
  void step(std::uint64_t now_us);

  Request pending_request() const;
  const NodeState& state() const { return st_; }
  const csp::IfCounters& if_counters() const { return can_if_.counters(); }
  const csp::RouterCounters& router_counters() const { return router_.counters(); }

 private:
  void serve_socket(csp::Socket& s, std::uint64_t now_us);
  void reply_to(const csp::Packet& req, csp::Packet& reply);
  void handle_command(const csp::Packet& req, std::uint64_t now_us, csp::Packet& reply);
  void handle_param(const csp::Packet& req, csp::Packet& reply);
  void handle_telemetry(const csp::Packet& req, std::uint64_t now_us, csp::Packet& reply);
  void handle_dump(const csp::Packet& req, csp::Packet& reply);
  std::size_t encode_telemetry(std::size_t index, std::uint64_t now_us, std::uint8_t* out) const;
  void record_rows(std::uint64_t now_us);
  void execute(const dict::DecodedCommand& d, std::uint64_t now_us, csp::Packet& reply);

  NodeConfig cfg_;
  NodeSystem sys_;
  csp::CanInterface can_if_;
  csp::Services services_;
  csp::Router router_;
  csp::Socket tc_sock_{};
  csp::Socket param_sock_{};
  csp::Socket tlm_sock_{};
  csp::Socket dump_sock_{};
  NodeState st_{};
  std::uint64_t next_sample_us_ = 0;
};

}  // namespace adcs::node
