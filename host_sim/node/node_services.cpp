// The dictionary ports of NodeCore: telecommands, parameters, telemetry, buffer dump.
// Formats: docs/DICTIONARY.md.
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

void put_value(csp::Packet& reply, dict::ValueType t, const dict::Value& v) {
  if (reply.length + dict::wire_size(t) <= csp::kMtu) {
    reply.length = static_cast<std::uint16_t>(
        reply.length + dict::store_value(t, v, reply.data + reply.length));
  }
}

dict::Value int_value(std::int64_t i) {
  dict::Value v;
  v.i = i;
  return v;
}

// TLE epoch from line 1 columns 19-32 ("YYDDD.DDDDDDDD", NORAD format): year and day x 1000.
bool tle_epoch(const std::uint8_t* line1, std::uint8_t& year, std::uint32_t& day_x1e3) {
  const std::uint8_t* e = line1 + 18;
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 9; ++k) {  // YYDDD.ddd
    if (k == 5) {
      if (e[k] != '.') {
        return false;
      }
      continue;
    }
    const std::uint8_t c = e[k] == ' ' ? static_cast<std::uint8_t>('0') : e[k];
    if (c < '0' || c > '9') {
      return false;
    }
    v = v * 10u + static_cast<std::uint32_t>(c - '0');
  }
  year = static_cast<std::uint8_t>(v / 100000000u);
  day_x1e3 = v % 100000000u;
  return true;
}

}  // namespace

void NodeCore::handle_command(const csp::Packet& req, std::uint64_t now_us, csp::Packet& reply) {
  dict::DecodedCommand d;
  const dict::Verdict v = dict::decode_command(req.data, req.length, cfg_.board_mask, st_.state, d);
  put_header(reply, req.length > 0u ? req.data[0] : 0u, v.reason, v.arg);
  if (v.reason != Reason::Ok) {
    ++st_.commands_rejected;
    return;
  }
  ++st_.commands_accepted;
  execute(d, now_us, reply);
}

void NodeCore::execute(const dict::DecodedCommand& d, std::uint64_t now_us, csp::Packet& reply) {
  const dict::CommandSpec& c = *d.spec;
  if (c.goto_state >= 0) {
    st_.state = static_cast<std::uint8_t>(c.goto_state);
  }
  if (c.sets_param >= 0) {
    dict::Value* p = st_.param(static_cast<std::uint8_t>(c.sets_param));
    if (p != nullptr) {
      p->i = d.args[0].i;
      p->f = d.args[0].f;
    }
  }
  dict::Value* drivers = st_.param(dict::param::kDriversEnabled);
  switch (c.id) {
    case dict::cmd::kSample:
      st_.buffers[0].clear();
      st_.sample_remaining_s = static_cast<std::uint32_t>(d.args[0].i);
      if (st_.sample_remaining_s > 0u) {
        --st_.sample_remaining_s;
        record_rows(now_us);  // first row now, then one per second
        next_sample_us_ = now_us + 1000000u;
      }
      break;
    case dict::cmd::kEnDriver:
    case dict::cmd::kDisDriver:
      if (drivers != nullptr) {
        const std::int64_t bit = std::int64_t{1} << (d.args[0].i - 1);
        drivers->i = c.id == dict::cmd::kEnDriver ? (drivers->i | bit) : (drivers->i & ~bit);
      }
      break;
    case dict::cmd::kTimeSync: {
      const std::uint64_t prev = st_.unix_ms(now_us);
      put_value(reply, dict::ValueType::U32, int_value(static_cast<std::int64_t>(prev / 1000u)));
      put_value(reply, dict::ValueType::U16, int_value(static_cast<std::int64_t>(prev % 1000u)));
      st_.sync_unix_ms = static_cast<std::uint64_t>(d.args[0].i) * 1000u +
                         static_cast<std::uint64_t>(d.args[1].i);
      st_.sync_at_us = now_us;
      st_.time_valid = true;
      break;
    }
    case dict::cmd::kTleUpload:
      std::memcpy(st_.tle, d.args[0].bytes, sizeof st_.tle);
      st_.tle_valid = tle_epoch(st_.tle, st_.tle_epoch_year, st_.tle_epoch_day_x1e3);
      put_value(reply, dict::ValueType::U8, int_value(st_.tle_epoch_year));
      put_value(reply, dict::ValueType::U32, int_value(st_.tle_epoch_day_x1e3));
      break;
    case dict::cmd::kTestEcho:
      put_value(reply, dict::ValueType::I16, d.args[0]);
      put_value(reply, dict::ValueType::F32, d.args[1]);
      break;
    default:
      break;
  }
}

void NodeCore::handle_param(const csp::Packet& req, csp::Packet& reply) {
  if (req.length < 2u || (req.data[0] != dict::kParamGet && req.data[0] != dict::kParamSet)) {
    put_header(reply, req.length > 0u ? req.data[0] : 0u, Reason::BadRequest, 0);
    return;
  }
  const std::uint8_t op = req.data[0];
  const dict::ParamSpec* spec = dict::find_param(req.data[1]);
  dict::Value* val = st_.param(req.data[1]);
  if (spec == nullptr || val == nullptr || (spec->nodes & cfg_.board_mask) == 0u) {
    put_header(reply, op, Reason::UnknownParam, req.data[1]);
    reply.data[1] = req.data[1];
    reply.data[2] = static_cast<std::uint8_t>(Reason::UnknownParam);
    return;
  }
  Reason r = Reason::Ok;
  if (op == dict::kParamGet && req.length != 2u) {
    r = Reason::BadLength;
  } else if (op == dict::kParamSet) {
    dict::Value nv;
    r = dict::decode_param_value(*spec, req.data + 2, req.length - 2u, nv).reason;
    if (r == Reason::Ok) {
      *val = nv;
    }
  }
  reply.data[0] = op;
  reply.data[1] = spec->id;
  reply.data[2] = static_cast<std::uint8_t>(r);
  reply.length = 3;
  put_value(reply, spec->range.type, *val);
}

std::size_t NodeCore::encode_telemetry(std::size_t index, std::uint64_t now_us,
                                       std::uint8_t* out) const {
  const dict::FieldSpec& f = dict::kTelemetry[index];
  const csp::IfCounters& c = can_if_.counters();
  std::int64_t v = 0;
  switch (f.id) {
    case dict::tlm::kUptimeS: v = static_cast<std::int64_t>(now_us / 1000000u); break;
    case dict::tlm::kState: v = st_.state; break;
    case dict::tlm::kUnixS: v = static_cast<std::int64_t>(st_.unix_ms(now_us) / 1000u); break;
    case dict::tlm::kControlCycles: v = sys_.app != nullptr ? sys_.app->control_cycles : 0; break;
    case dict::tlm::kSlowCycles: v = sys_.app != nullptr ? sys_.app->slow_cycles : 0; break;
    case dict::tlm::kRxPackets: v = c.rx_packets; break;
    case dict::tlm::kTxPackets: v = c.tx_packets; break;
    case dict::tlm::kFrameErrors: v = c.frame_errors; break;
    case dict::tlm::kDrops: v = c.drops; break;
    case dict::tlm::kCommandsAccepted: v = st_.commands_accepted; break;
    case dict::tlm::kCommandsRejected: v = st_.commands_rejected; break;
    case dict::tlm::kTleEpochDayX1e3: v = st_.tle_epoch_day_x1e3; break;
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
