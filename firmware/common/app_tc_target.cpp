// Telecommand target over the application's ModeCore; see app_tc_target.hpp.
#include "firmware/common/app_tc_target.hpp"

#include <cstring>

#include "modes/adcs_params.hpp"

namespace adcs::fw {

AppTcTarget::AppTcTarget(ModeCore& core) : core_(core) {
  const dict::ParamSpec* gain = dict::find_param(dict::param::kTestGain);
  if (gain != nullptr) {
    ram_.test_gain = dict::param_default(*gain);
  }
}

void AppTcTarget::load() {
  std::uint8_t t[modes::kTestSeqSize];
  if (core_.store().read(modes::kRecTestSeq, t, sizeof t) == Status::Ok) {
    seq_ = modes::decode_test_seq(t);
  }
  modes::TleRecord r;
  if (core_.store().record_count() > modes::kRecTle &&
      core_.store().read(modes::kRecTle, r.lines, sizeof r.lines) == Status::Ok && r.present()) {
    std::memcpy(ram_.tle, r.lines, sizeof ram_.tle);
    tle_epoch(ram_.tle, ram_.tle_epoch_year, ram_.tle_epoch_day_x1e3);
    ram_.tle_valid = true;
  }
}

// Persist first (three copies), then apply: a refused write changes nothing.
Status AppTcTarget::write_config(const modes::ConfigParams& c) {
  std::uint8_t b[modes::kConfigSize];
  modes::encode(c, b);
  const Status s = core_.store().write(modes::kRecConfig, b, sizeof b);
  if (s != Status::Ok) {
    return s;
  }
  return core_.apply_config(c);
}

Status AppTcTarget::write_test_sequence(const modes::TestSequence& q) {
  std::uint8_t b[modes::kTestSeqSize];
  modes::encode(q, b);
  const Status s = core_.store().write(modes::kRecTestSeq, b, sizeof b);
  if (s == Status::Ok) {
    seq_ = q;
  }
  return s;
}

void AppTcTarget::driver_override(std::uint8_t driver, bool enabled) { core_.driver_override(driver, enabled); }

void AppTcTarget::start_sample(std::uint16_t duration_s) {
  ram_.sample_request = duration_s;
  ram_.sample_requested = true;
}

std::uint64_t AppTcTarget::time_sync(std::uint64_t unix_ms) {
  const std::uint64_t prev = ram_.unix_ms(now_us_);
  ram_.sync_unix_ms = unix_ms;
  ram_.sync_at_us = now_us_;
  ram_.time_valid = true;
  if (orbit_ != nullptr) {
    orbit_->set_utc(unix_ms, now_us_);
  }
  return prev;
}

void tle_epoch(const std::uint8_t* line1, std::uint8_t& year, std::uint32_t& day_x1e3) {
  const std::uint8_t* e = line1 + 18;
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 9; ++k) {  // YYDDD.ddd (the parse has checked the field)
    if (k == 5) {
      continue;
    }
    const std::uint8_t c = (e[k] >= '0' && e[k] <= '9') ? e[k] : static_cast<std::uint8_t>('0');
    v = v * 10U + static_cast<std::uint32_t>(c - '0');
  }
  year = static_cast<std::uint8_t>(v / 1000000U);  // 8 digits: YY DDD ddd
  day_x1e3 = v % 1000000U;
}

modes::TleUpload AppTcTarget::upload_tle(const std::uint8_t* lines) {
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
  if (core_.store().record_count() <= modes::kRecTle) {
    out.status = Status::Unsupported;
    out.reason = "no TLE record on this board (App. H.1.1: TLE updates are for ADCS2)";
    return out;
  }
  // Estimator first (it may refuse the orbit: nothing changes), then the three copies.
  if (orbit_ != nullptr && orbit_->install_tle(tle, l1, l2) != Status::Ok) {
    out.status = Status::Fault;
    out.reason = "the estimation refused the orbit (SGP4 initialisation)";
    return out;
  }
  static_assert(modes::kTleRecSize == 2 * dict::kTleLineLen, "TLE record = the ADCS_TLE argument");
  if (core_.store().write(modes::kRecTle, lines, modes::kTleRecSize) != Status::Ok) {
    out.status = Status::Fault;
    out.reason = "parameter store write failed: the orbit is used until the next reset";
    return out;
  }
  std::memcpy(ram_.tle, lines, sizeof ram_.tle);
  tle_epoch(ram_.tle, ram_.tle_epoch_year, ram_.tle_epoch_day_x1e3);
  ram_.tle_valid = true;
  out.epoch_year = ram_.tle_epoch_year;
  out.epoch_day_x1e3 = ram_.tle_epoch_day_x1e3;
  return out;
}

bool AppTcTarget::extra_param(std::uint8_t id, dict::Value& v) const {
  if (id == dict::param::kTestGain) {
    v = ram_.test_gain;
    return true;
  }
  if (id == dict::param::kFirmwareVersion) {
    v = dict::Value{};
    v.i = firmware_version_;
    return true;
  }
  return false;
}

Status AppTcTarget::set_extra_param(std::uint8_t id, const dict::Value& v) {
  if (id != dict::param::kTestGain) {
    return Status::Unsupported;
  }
  ram_.test_gain = v;
  return Status::Ok;
}

}  // namespace adcs::fw
