#include "host_sim/node/node_core.hpp"

#include <cstring>

#include "can_protocol/byte_order.hpp"

namespace adcs::node {
namespace {

std::size_t append(char* out, std::size_t at, std::size_t cap, const char* s) {
  for (std::size_t k = 0; s[k] != '\0' && at < cap; ++k) {
    out[at++] = s[k];
  }
  return at;
}

std::size_t append_u32(char* out, std::size_t at, std::size_t cap, std::uint32_t v) {
  char digits[10];
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10u);
    v /= 10u;
  } while (v != 0u && n < sizeof digits);
  while (n > 0 && at < cap) {
    out[at++] = digits[--n];
  }
  return at;
}

}  // namespace

// ps text (libcsp's ps reply is free text): slot names and run counts.
std::size_t NodeSystem::task_list(char* out, std::size_t cap) const {
  std::size_t n = append(out, 0, cap, task_names);
  if (app != nullptr) {
    n = append(out, n, cap, "\ncontrol_cycles ");
    n = append_u32(out, n, cap, app->control_cycles);
    n = append(out, n, cap, "\nslow_cycles ");
    n = append_u32(out, n, cap, app->slow_cycles);
    n = append(out, n, cap, "\nwatchdog_kicks ");
    n = append_u32(out, n, cap, app->watchdog_kicks);
  }
  return append(out, n, cap, "\n");
}

NodeCore::NodeCore(hal::CanController& can, const NodeConfig& cfg, const csp::IdentInfo& ident)
    : cfg_(cfg),
      can_if_(can, {cfg.version, cfg.address}),
      services_(ident, sys_),
      router_({cfg.version, cfg.address}, can_if_.sink(), &services_) {
  sys_.memfree = cfg.memfree;
  sys_.task_names = cfg.task_names;
  services_.set_interface("CAN", &can_if_.counters());
  st_.reset_params();
  dict::Value* fw = st_.param(dict::param::kFirmwareVersion);
  if (fw != nullptr) {
    fw->i = ident.firmware_version;
  }
}

void NodeCore::set_app_counters(const fw::AppCounters* app) { sys_.app = app; }

Request NodeCore::pending_request() const { return sys_.request; }

Status NodeCore::init() {
  const std::uint8_t ports[4] = {dict::kTelecommandPort, dict::kParameterPort,
                                 dict::kTelemetryPort, dict::kDumpPort};
  csp::Socket* socks[4] = {&tc_sock_, &param_sock_, &tlm_sock_, &dump_sock_};
  for (std::size_t k = 0; k < 4; ++k) {
    const Status s = router_.bind(ports[k], *socks[k]);
    if (!ok(s)) {
      return s;
    }
  }
  return Status::Ok;
}

void NodeCore::step(std::uint64_t now_us) {
  csp::Packet p;
  // Bounded: at most kMaxFramesPerPoll frames per poll() and 16 polls per step.
  for (std::size_t k = 0; k < 16; ++k) {
    if (can_if_.poll(now_us, p) != Status::Ok) {
      break;
    }
    (void)router_.input(p, now_us, can_if_.counters());
    serve_socket(tc_sock_, now_us);
    serve_socket(param_sock_, now_us);
    serve_socket(tlm_sock_, now_us);
    serve_socket(dump_sock_, now_us);
  }
  can_if_.tick(now_us);
  router_.tick(now_us);
  sys_.free_buffers = static_cast<std::uint32_t>(can_if_.free_rx_slots());
  if (now_us >= next_sample_us_) {
    next_sample_us_ = now_us + 1000000u;
    if (st_.sample_remaining_s > 0u) {
      --st_.sample_remaining_s;
      record_rows(now_us);
    }
  }
}

void NodeCore::serve_socket(csp::Socket& s, std::uint64_t now_us) {
  csp::Packet req;
  while (s.recv(req)) {  // bounded by the socket depth
    csp::Packet reply;
    reply.length = 0;
    switch (req.id.dport) {
      case dict::kTelecommandPort: handle_command(req, now_us, reply); break;
      case dict::kParameterPort: handle_param(req, reply); break;
      case dict::kTelemetryPort: handle_telemetry(req, now_us, reply); break;
      default: handle_dump(req, reply); break;
    }
    if (reply.length > 0u) {
      reply_to(req, reply);
    }
  }
}

// Reply header as the standard services build it (router.cpp serve()): swapped addresses
// and ports, request priority and flags kept.
void NodeCore::reply_to(const csp::Packet& req, csp::Packet& reply) {
  reply.id.prio = req.id.prio;
  reply.id.dst = req.id.src;
  reply.id.dport = req.id.sport;
  reply.id.sport = req.id.dport;
  reply.id.flags = req.id.flags;
  (void)router_.sendto(reply);
}

}  // namespace adcs::node
