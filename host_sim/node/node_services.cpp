// The read-only dictionary ports of NodeCore: telemetry and buffer dump (telecommands and
// parameters go through modes::TcDispatcher, node_core.cpp). Formats: docs/DICTIONARY.md.
#include <cstring>

#include "can_protocol/byte_order.hpp"
#include "host_sim/node/node_core.hpp"

namespace adcs::node {
namespace {

using dict::Reason;

void put_header(csp::Packet& reply, std::uint8_t a, Reason r, std::uint8_t b) {
  reply.data[0] = a;
  reply.data[1] = static_cast<std::uint8_t>(r);
  reply.data[2] = b;
  reply.length = 3;
}

dict::Value int_value(std::int64_t i) {
  dict::Value v;
  v.i = i;
  return v;
}

}  // namespace

std::size_t NodeCore::encode_telemetry(std::size_t index, std::uint64_t now_us,
                                       std::uint8_t* out) const {
  const dict::FieldSpec& f = dict::kTelemetry[index];
  const csp::IfCounters& c = can_if_.counters();
  std::int64_t v = 0;
  switch (f.id) {
    case dict::tlm::kUptimeS: v = static_cast<std::int64_t>(now_us / 1000000u); break;
    case dict::tlm::kState: v = static_cast<std::int64_t>(mode()); break;
    case dict::tlm::kUnixS: v = static_cast<std::int64_t>(target_.ram().unix_ms(static_cast<TimeUs>(now_us)) / 1000u); break;
    case dict::tlm::kControlCycles: v = sys_.app != nullptr ? sys_.app->control_cycles : 0; break;
    case dict::tlm::kSlowCycles: v = sys_.app != nullptr ? sys_.app->slow_cycles : 0; break;
    case dict::tlm::kRxPackets: v = c.rx_packets; break;
    case dict::tlm::kTxPackets: v = c.tx_packets; break;
    case dict::tlm::kFrameErrors: v = c.frame_errors; break;
    case dict::tlm::kDrops: v = c.drops; break;
    case dict::tlm::kCommandsAccepted: v = tc_.counters().accepted; break;
    case dict::tlm::kCommandsRejected: v = tc_.counters().rejected; break;
    case dict::tlm::kTleEpochDayX1e3: v = target_.ram().tle_epoch_day_x1e3; break;
    case dict::tlm::kAuthRefused: v = tc_.counters().auth_refused; break;
    case dict::tlm::kAuthLast: v = static_cast<std::int64_t>(tc_.counters().last_auth); break;
    case dict::tlm::kKeyId: v = auth_.has_key() ? auth_.key_id() : 0; break;  // never the key
    case dict::tlm::kAuthSeq: v = static_cast<std::int64_t>(auth_.last_seq() & 0xFFFFFFFFu); break;
    case dict::tlm::kBootCount: v = target_.core().persist().boot_count; break;
    case dict::tlm::kResetCause: v = target_.core().persist().last_reset_cause; break;
    case dict::tlm::kDiagTS: v = target_.core().diag_report().t_s; break;
    case dict::tlm::kDiagResult: v = target_.core().diag_report().result; break;
    case dict::tlm::kDiagMag: v = target_.core().diag_report().mag; break;
    case dict::tlm::kDiagCoilPass: v = target_.core().diag_report().coil_pass; break;
    case dict::tlm::kDiagCoilFail: v = target_.core().diag_report().coil_fail; break;
    case dict::tlm::kDiagGyro: v = target_.core().diag_report().gyro; break;
    case dict::tlm::kDiagSun: v = target_.core().diag_report().sun; break;
    case dict::tlm::kGyroFaults: v = target_.core().supervisor().gyro_failed(); break;
    default: break;
  }
  return dict::store_value(f.type, int_value(v), out);
}

void NodeCore::handle_telemetry(const csp::Packet& req, std::uint64_t now_us,
                                csp::Packet& reply) {
  if (req.length != 1u || req.data[0] != dict::kTelemetryRequest) {
    return;  // not a telemetry request: no reply
  }
  reply.data[0] = dict::kTelemetryRequest;
  std::size_t n = 1;
  for (std::size_t k = 0; k < kNumTelemetry; ++k) {
    if (n + dict::wire_size(dict::kTelemetry[k].type) > csp::kMtu) {
      break;
    }
    n += encode_telemetry(k, now_us, reply.data + n);
  }
  reply.length = static_cast<std::uint16_t>(n);
}

void NodeCore::record_rows(std::uint64_t now_us) {
  for (std::size_t b = 0; b < kNumBuffers; ++b) {
    const dict::BufferSpec& spec = dict::kBuffers[b];
    std::uint8_t* row = st_.buffers[b].push(spec.rows);
    std::size_t n = 0;
    for (std::size_t c = 0; c < spec.n_cols; ++c) {
      n += encode_telemetry(dict::kBufferColumns[spec.first_col + c], now_us, row + n);
    }
  }
}

void NodeCore::handle_dump(const csp::Packet& req, csp::Packet& reply) {
  if (req.length == 5u && (req.data[0] == kDumpLog || req.data[0] == kDumpSample)) {
    handle_log_dump(req, reply);
    return;
  }
  const dict::BufferSpec* spec = req.length == 3u ? dict::find_buffer(req.data[0]) : nullptr;
  if (spec == nullptr) {
    put_header(reply, req.length > 0u ? req.data[0] : 0u,
               req.length == 3u ? Reason::UnknownBuffer : Reason::BadLength, 0);
    return;
  }
  const std::size_t b = static_cast<std::size_t>(spec - dict::kBuffers);
  const RowRing& ring = st_.buffers[b];
  const std::size_t first = csp::load_be16(req.data + 1);
  const std::size_t rb = row_bytes(*spec);
  if (rb == 0u) {  // excluded by buffers_fit() in node_state.hpp
    put_header(reply, spec->id, Reason::UnknownBuffer, 0);
    return;
  }
  const std::size_t per_reply = (csp::kMtu - 7u) / rb;
  reply.data[0] = spec->id;
  reply.data[1] = static_cast<std::uint8_t>(Reason::Ok);
  csp::store_be16(reply.data + 2, static_cast<std::uint16_t>(first));
  csp::store_be16(reply.data + 4, static_cast<std::uint16_t>(ring.count));
  std::size_t n = 0;
  for (std::size_t i = first; i < ring.count && n < per_reply; ++i, ++n) {
    std::memcpy(reply.data + 7 + n * rb, ring.at(i, spec->rows), rb);
  }
  reply.data[6] = static_cast<std::uint8_t>(n);
  reply.length = static_cast<std::uint16_t>(7u + n * rb);
}

}  // namespace adcs::node
