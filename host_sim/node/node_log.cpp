// NodeCore logging (docs/MODES.md "Logging"): one record per period into the ring log in
// external flash, the SAMPLE capture, and their download over the dump port (log_wire.hpp).
#include <cstring>

#include "host_sim/node/node_core.hpp"

namespace adcs::node {

Status NodeCore::attach_log(hal::ExternalFlash& flash, const modes::RingLogConfig& cfg, std::uint32_t period_ms) {
  log_period_ms_ = period_ms == 0u ? 1000u : period_ms;
  next_log_us_ = 0;
  return log_.mount(flash, cfg);
}

LogFields NodeCore::log_fields(std::uint64_t now_us) const {
  LogFields f;
  f.uptime_ms = static_cast<std::uint32_t>(now_us / 1000u);
  const fw::TcRamState& ram = target_.ram();
  const modes::RateInput w = target_.rate();
  f.unix_s = static_cast<std::uint32_t>(ram.unix_ms(static_cast<TimeUs>(now_us)) / 1000u);
  f.mode = static_cast<std::uint8_t>(mode());
  f.rate_valid = w.valid;
  f.time_valid = ram.time_valid;
  f.omega_mdps = w.valid ? w.omega_mdps : 0;  // 0 with rate_valid = 0
  f.control_cycles = sys_.app != nullptr ? sys_.app->control_cycles : 0u;
  f.commands_accepted = static_cast<std::uint16_t>(tc_.counters().accepted);
  f.boot_count = static_cast<std::uint16_t>(target_.core().persist().boot_count);
  return f;
}

// One record per log period into flash (when attached) and, while SAMPLE runs, at the
// capture's period into RAM.
void NodeCore::step_log(std::uint64_t now_us) {
  const std::uint64_t now_ms = now_us / 1000u;
  const bool log_due = log_.mounted() && now_us >= next_log_us_;
  const bool sample_due = sample_.due(now_ms);
  if (!log_due && !sample_due) {
    return;
  }
  std::uint8_t p[modes::kLogPayload];
  encode_log(log_fields(now_us), p);
  if (log_due) {
    next_log_us_ = now_us + 1000u * static_cast<std::uint64_t>(log_period_ms_);
    (void)log_.append(p);  // a failed write is counted by the log and skipped
  }
  if (sample_due) {
    sample_.push(p, now_ms);
  }
}

void NodeCore::handle_log_dump(const csp::Packet& req, csp::Packet& reply) {
  const std::uint8_t src = req.data[0];
  const std::uint32_t cursor = get_be(req.data + 1, 4);
  modes::LogRecord recs[kLogPerReply];
  std::size_t n = 0;
  std::uint32_t next = cursor;
  std::uint32_t span = 0;
  dict::Reason reason = dict::Reason::Ok;
  if (src == kDumpLog) {
    span = log_.span();
    if (!log_.mounted() || log_.read(cursor, recs, kLogPerReply, 4u * kLogPerReply, n, next) != Status::Ok) {
      reason = dict::Reason::UnknownBuffer;  // no flash log on this node
    }
  } else {
    span = static_cast<std::uint32_t>(sample_.count());
    for (std::uint32_t i = cursor; i < span && n < kLogPerReply; ++i, ++n) {
      recs[n] = sample_.at(i);
    }
    next = cursor + static_cast<std::uint32_t>(n);
  }
  reply.data[0] = src;
  reply.data[1] = static_cast<std::uint8_t>(reason);
  put_be(reply.data + 2, next, 4);
  put_be(reply.data + 6, span, 4);
  reply.data[10] = static_cast<std::uint8_t>(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::uint8_t* o = reply.data + kLogReplyHeader + k * kLogWireRecord;
    put_be(o, recs[k].seq, 4);
    std::memcpy(o + 4, recs[k].payload, modes::kLogPayload);
  }
  reply.length = static_cast<std::uint16_t>(kLogReplyHeader + n * kLogWireRecord);
}

}  // namespace adcs::node
