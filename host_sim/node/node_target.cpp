#include "host_sim/node/node_target.hpp"

#include <cstring>

#include "estimation/sgp4/tle.hpp"
#include "modes/adcs_params.hpp"

namespace adcs::node {

void NodeTarget::load() {
  std::uint8_t b[modes::kConfigSize];
  if (store_.read(modes::kRecConfig, b, sizeof b) == Status::Ok) {
    cfg_ = modes::decode_config(b);
  }
  std::uint8_t t[modes::kTestSeqSize];
  if (store_.read(modes::kRecTestSeq, t, sizeof t) == Status::Ok) {
    seq_ = modes::decode_test_seq(t);
  }
}

Status NodeTarget::write_config(const modes::ConfigParams& c) {
  std::uint8_t b[modes::kConfigSize];
  modes::encode(c, b);
  const Status s = store_.write(modes::kRecConfig, b, sizeof b);
  if (s == Status::Ok) {
    cfg_ = c;
  }
  return s;
}

Status NodeTarget::write_test_sequence(const modes::TestSequence& q) {
  std::uint8_t b[modes::kTestSeqSize];
  modes::encode(q, b);
  const Status s = store_.write(modes::kRecTestSeq, b, sizeof b);
  if (s == Status::Ok) {
    seq_ = q;
  }
  return s;
}

// A bare node has no supervisor: drivers_enabled (already written) is all there is.
void NodeTarget::driver_override(std::uint8_t /*driver*/, bool /*enabled*/) {}

void NodeTarget::start_sample(std::uint16_t duration_s) {
  st_.sample_request = duration_s;
  st_.sample_requested = true;
}

std::uint64_t NodeTarget::time_sync(std::uint64_t unix_ms) {
  const std::uint64_t prev = st_.unix_ms(now_us_);
  st_.sync_unix_ms = unix_ms;
  st_.sync_at_us = now_us_;
  st_.time_valid = true;
  return prev;
}

// TLE epoch from line 1 columns 19-32 ("YYDDD.DDDDDDDD", NORAD format): year and day x 1000,
// in integers (the parse below has already checked the field).
void tle_epoch(const std::uint8_t* line1, std::uint8_t& year, std::uint32_t& day_x1e3) {
  const std::uint8_t* e = line1 + 18;
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 9; ++k) {  // YYDDD.ddd
    if (k == 5) {
      continue;
    }
    const std::uint8_t c = (e[k] >= '0' && e[k] <= '9') ? e[k] : static_cast<std::uint8_t>('0');
    v = v * 10u + static_cast<std::uint32_t>(c - '0');
  }
  year = static_cast<std::uint8_t>(v / 100000000u);
  day_x1e3 = v % 100000000u;
}

modes::TleUpload NodeTarget::upload_tle(const std::uint8_t* lines) {
  char l1[dict::kTleLineLen + 1]{};
  char l2[dict::kTleLineLen + 1]{};
  std::memcpy(l1, lines, dict::kTleLineLen);
  std::memcpy(l2, lines + dict::kTleLineLen, dict::kTleLineLen);
  est::Tle tle;
  const est::TleParseResult r = est::parse_tle(l1, l2, tle);
  modes::TleUpload out;
  if (!r.ok()) {
    out.status = r.status;
    out.field = r.field_name();
    out.reason = r.reason;
    return out;
  }
  std::memcpy(st_.tle, lines, sizeof st_.tle);
  tle_epoch(st_.tle, st_.tle_epoch_year, st_.tle_epoch_day_x1e3);
  st_.tle_valid = true;
  out.epoch_year = st_.tle_epoch_year;
  out.epoch_day_x1e3 = st_.tle_epoch_day_x1e3;
  return out;
}

bool NodeTarget::extra_param(std::uint8_t id, dict::Value& v) const {
  if (id == dict::param::kTestGain) {
    v = st_.test_gain;
    return true;
  }
  if (id == dict::param::kFirmwareVersion) {
    v = dict::Value{};
    v.i = firmware_version_;
    return true;
  }
  return false;
}

Status NodeTarget::set_extra_param(std::uint8_t id, const dict::Value& v) {
  if (id != dict::param::kTestGain) {
    return Status::Unsupported;
  }
  st_.test_gain = v;
  return Status::Ok;
}

}  // namespace adcs::node
