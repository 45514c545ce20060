// CSP router for an end node: delivers incoming packets to bound ports, connections or the
// standard services, and sends packets out through one PacketSink (the CAN interface).
// Tables are bounded: 64 ports, kMaxConns connections, kSocketDepth packets per queue.
// Not a forwarding router: packets for other addresses are counted and dropped.
#pragma once
#include <cstdint>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/counters.hpp"
#include "can_protocol/csp_config.hpp"
#include "can_protocol/csp_types.hpp"
#include "can_protocol/security.hpp"
#include "can_protocol/services.hpp"
#include "can_protocol/socket.hpp"
#include "common/core/status.hpp"

namespace adcs::csp {

struct RouterConfig {
  Version version = Version::V2;
  std::uint16_t address = 0;
  SecurityConfig security{};
  bool services_enabled = true;                //!< answer ports 0..6 when not bound
  std::uint64_t conn_idle_timeout_us = 10000000;  //!< [us]
};

struct RouterCounters {
  std::uint32_t delivered = 0;     //!< packets queued to a socket or connection
  std::uint32_t served = 0;        //!< requests answered by the standard services
  std::uint32_t not_for_us = 0;    //!< wrong destination
  std::uint32_t no_port = 0;       //!< nothing bound, no service
  std::uint32_t queue_full = 0;    //!< socket/connection queue overflow
  std::uint32_t conn_table_full = 0;
  std::uint32_t rejected = 0;      //!< trailer check failed, unsupported flags, socket opts
  std::uint32_t conn_timeouts = 0;
};

class Router {
 public:
  Router(const RouterConfig& cfg, PacketSink out, Services* services);

  [[nodiscard]] Status bind(std::uint8_t port, Socket& s);
  void unbind(std::uint8_t port);

  /// Handle one received packet (trailers still attached). c: the input interface counters.
  [[nodiscard]] Status input(Packet& p, std::uint64_t now_us, IfCounters& c);

  /// Connection-less send: header fields from p.id except src (= own address).
  [[nodiscard]] Status sendto(Packet& p, std::uint16_t via = kNoVia);
  /// Next connection opened on a connection-oriented socket, or nullptr.
  Connection* accept(Socket& s);
  /// Open an outgoing connection (ephemeral source port); nullptr if the table is full.
  Connection* connect(std::uint16_t dst, std::uint8_t dport, std::uint8_t prio,
                      std::uint8_t flags, std::uint64_t now_us);
  /// Send on a connection (header filled from it).
  [[nodiscard]] Status send(Connection& conn, Packet& p, std::uint64_t now_us);
  void close(Connection& conn);
  /// Idle-timeout housekeeping.
  void tick(std::uint64_t now_us);

  const RouterCounters& counters() const { return counters_; }
  std::size_t free_connections() const;
  const RouterConfig& config() const { return cfg_; }

 private:
  Connection* find_conn(std::uint16_t peer, std::uint8_t peer_port, std::uint8_t local_port);
  Connection* new_conn();
  bool opts_ok(const Packet& p, std::uint32_t opts) const;
  Status deliver_to_socket(Socket& s, const Packet& p, std::uint64_t now_us);
  Status serve(const Packet& req, std::uint64_t now_us);

  RouterConfig cfg_;
  PacketSink out_;
  Services* services_;
  Socket* ports_[port::kMax + 1]{};
  Connection conns_[kMaxConns]{};
  std::uint8_t next_ephemeral_ = kFirstEphemeralPort;
  RouterCounters counters_{};
};

}  // namespace adcs::csp
