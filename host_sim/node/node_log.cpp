// NodeCore logging (docs/MODES.md "Logging"): one record per period into the ring log in
// external flash, the SAMPLE capture, and their download over the dump port (log_wire.hpp).
#include <cstring>

#include "host_sim/node/node_core.hpp"

namespace adcs::node {

Status NodeCore::attach_log(hal::ExternalFlash& flash, const modes::RingLogConfig& cfg, std::uint32_t period_ms) {
  log_period_ms_ = period_ms == 0u ? 1000u : period_ms;
  next_log_us_ = 0;
  block_.n = 0;
  return log_.mount(flash, cfg);
}

// Start a block at this pass and add the latest LogInputs as its next sample.
void NodeCore::add_log_sample(LogBlock& b, std::uint64_t now_us, std::uint32_t period_ms) const {
  const fw::TcRamState& ram = target_.ram();
  if (b.n == 0u) {
    const auto unix_s = static_cast<std::uint32_t>(ram.unix_ms(static_cast<TimeUs>(now_us)) / 1000u);
    begin_block(b, static_cast<std::uint32_t>(now_us / 1000u), unix_s, period_ms);
  }
  add_sample(b, log_in_, static_cast<std::uint8_t>(mode()), target_.rate().valid, ram.time_valid);
}

// Samples at the log period into a block that is appended to flash once it holds one second
// (10 samples at 10 Hz, 1 at 1 Hz); while SAMPLE runs, one 1-sample block per capture period.
void NodeCore::step_log(std::uint64_t now_us) {
  const std::uint64_t now_ms = now_us / 1000u;
  std::uint8_t p[modes::kLogPayload];
  if (log_.mounted() && now_us >= next_log_us_) {
    next_log_us_ = now_us + 1000u * static_cast<std::uint64_t>(log_period_ms_);
    add_log_sample(block_, now_us, log_period_ms_);
    const std::uint32_t per_block = log_period_ms_ >= 1000u ? 1u : 1000u / log_period_ms_;
    if (block_.n >= (per_block > kLogBlockMax ? kLogBlockMax : per_block)) {
      encode_block(block_, p);
      block_.n = 0;
      (void)log_.append(p);  // a failed write is counted by the log and skipped
    }
  }
  if (sample_.due(now_ms)) {
    LogBlock one;
    add_log_sample(one, now_us, sample_.period_ms());
    encode_block(one, p);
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
