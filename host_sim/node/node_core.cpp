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

NodeCore::NodeCore(hal::CanController& can, fw::AppTcTarget& target, const NodeConfig& cfg,
                   const csp::IdentInfo& ident)
    : cfg_(cfg),
      can_if_(can, {cfg.version, cfg.address}),
      services_(ident, sys_),
      router_({cfg.version, cfg.address}, can_if_.sink(), &services_),
      target_(target),
      auth_(target.core().store(), cfg.root_key),
      tc_(target.core().machine(), target, auth_, target, cfg.board) {
  sys_.memfree = cfg.memfree;
  sys_.task_names = cfg.task_names;
  services_.set_interface("CAN", &can_if_.counters());
  target_.set_firmware_version(ident.firmware_version);
}

void NodeCore::set_app_counters(const fw::AppCounters* app) { sys_.app = app; }

Request NodeCore::pending_request() const { return sys_.request; }

const modes::TcCounters& NodeCore::tc_counters() const { return tc_.counters(); }

std::uint8_t NodeCore::key_id() const { return auth_.has_key() ? auth_.key_id() : 0u; }

Status NodeCore::init() {
  const std::uint8_t ports[5] = {dict::kTelecommandPort, dict::kParameterPort, dict::kTelemetryPort,
                                 dict::kDumpPort, csp::port::kReboot};
  csp::Socket* socks[5] = {&tc_sock_, &param_sock_, &tlm_sock_, &dump_sock_, &reboot_sock_};
  for (std::size_t k = 0; k < 5; ++k) {
    const Status s = router_.bind(ports[k], *socks[k]);
    if (!ok(s)) {
      return s;
    }
  }
  target_.load();
  auth_.load();
  return target_.core().init_status();
}

Status NodeCore::provision_key(std::uint8_t key_id, const std::uint8_t* key) {
  if (key_id == 0u || key_id == modes::kRootKeyId || key == nullptr) {
    return Status::InvalidArgument;
  }
  modes::KeyRecord k;
  std::uint8_t kb[modes::kKeyRecSize];
  if (target_.core().store().read(modes::kRecKey, kb, sizeof kb) == Status::Ok) {
    k = modes::decode_key(kb);
    if (k.key_set == 1u) {
      const bool same = k.key_id == key_id && modes::ct_equal(k.key, key, modes::kKeySize);
      std::memset(kb, 0, sizeof kb);
      std::memset(k.key, 0, sizeof k.key);
      return same ? Status::Ok : Status::Busy;
    }
  }
  std::memcpy(k.key, key, modes::kKeySize);
  k.key_id = key_id;
  k.key_set = 1;
  modes::encode(k, kb);
  std::memset(k.key, 0, sizeof k.key);
  const Status s = target_.core().store().write(modes::kRecKey, kb, sizeof kb);
  std::memset(kb, 0, sizeof kb);
  auth_.load();
  return s;
}

void NodeCore::step(std::uint64_t now_us) {
  target_.set_now(static_cast<TimeUs>(now_us));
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
    serve_socket(reboot_sock_, now_us);
  }
  can_if_.tick(now_us);
  router_.tick(now_us);
  sys_.free_buffers = static_cast<std::uint32_t>(can_if_.free_rx_slots());
  step_log(now_us);
  if (now_us >= next_sample_us_) {
    next_sample_us_ = now_us + 1000000u;
    if (st_.sample_remaining_s > 0u) {
      --st_.sample_remaining_s;
      record_rows(now_us);
    }
  }
}

void NodeCore::start_sample(std::uint64_t now_us) {
  fw::TcRamState& ram = target_.ram();
  ram.sample_requested = false;
  st_.buffers[0].clear();
  st_.sample_remaining_s = ram.sample_request;
  sample_.start(ram.sample_request, now_us / 1000u);
  if (st_.sample_remaining_s > 0u) {
    --st_.sample_remaining_s;
    record_rows(now_us);  // first row now, then one per second
    next_sample_us_ = now_us + 1000000u;
  }
}

// The authenticated header: source, destination, source port (modes::auth_header).
modes::TcFrame NodeCore::frame(const csp::Packet& req) {
  modes::auth_header(req.id.src, req.id.dst, req.id.sport, hdr_);
  modes::TcFrame f;
  f.header = hdr_;
  f.header_len = modes::kAuthHeaderSize;
  f.port = req.id.dport;
  f.payload = req.data;
  f.payload_len = req.length;
  return f;
}

// CSP reboot/shutdown: authenticated on this node (libcsp's service is open). No reply.
// The commanded reset goes into the boot record first (ModeCore::prepare_commanded_reset:
// the next boot reports ResetCause::Commanded and is not a short boot for the reset-storm
// guard, docs/MODES.md); then the owner of the node resets or stops the board. A failed
// write does not stop the reset (it was commanded): that boot counts as uncommanded.
void NodeCore::handle_reboot(const csp::Packet& req, std::uint64_t now_us) {
  const modes::SystemRequest r = tc_.reboot(frame(req));
  if (r == modes::SystemRequest::None) {
    return;
  }
  (void)target_.core().prepare_commanded_reset(static_cast<TimeUs>(now_us));
  if (r == modes::SystemRequest::Reboot) {
    sys_.request_reboot();
  } else {
    sys_.request_shutdown();
  }
}

void NodeCore::serve_socket(csp::Socket& s, std::uint64_t now_us) {
  csp::Packet req;
  while (s.recv(req)) {  // bounded by the socket depth
    csp::Packet reply;
    reply.length = 0;
    modes::TcReply r;
    switch (req.id.dport) {
      case dict::kTelecommandPort: tc_.command(frame(req), now_us / 1000u, r); break;
      case dict::kParameterPort: tc_.parameter(frame(req), now_us / 1000u, r); break;
      case dict::kTelemetryPort: handle_telemetry(req, now_us, reply); break;
      case csp::port::kReboot: handle_reboot(req, now_us); break;
      default: handle_dump(req, reply); break;
    }
    if (r.len > 0u && r.len <= csp::kMtu) {
      std::memcpy(reply.data, r.data, r.len);
      reply.length = static_cast<std::uint16_t>(r.len);
    }
    if (target_.ram().sample_requested) {
      start_sample(now_us);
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
