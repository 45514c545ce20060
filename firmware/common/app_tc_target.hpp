// The telecommand dispatcher's target on a board application (flight code, no heap): the
// dispatcher (modes/tc_dispatch.hpp) acts through it on the application's ModeCore
// (firmware/common/mode_core.hpp), so there is one mode machine and one parameter store:
//   mode requests, RUN_DIAGNOSTICS, CLEAR_PROHIBITION -> ModeCore::request*()
//   parameter sets, ADCS2_*_DRIVER, attitude refs   -> the store (three copies, App. H.1.1)
//                                                      and ModeCore::apply_config() at once
//   EN/DIS_DRIVER                                    -> ModeCore::driver_override()
//   ADCS_TLE (Table H.1)                             -> parsed strictly (estimation/sgp4),
//                                                      installed through OrbitInputs (ADCS2's
//                                                      estimator), then persisted (record
//                                                      kRecTle, three copies); at boot the
//                                                      application loads it (Adcs2App::init)
//   TIME_SYNC                                        -> on-board UTC + OrbitInputs::set_utc
//   ADCS2_SAMPLE                                     -> a request the CSP node starts
//   AppTcTarget tgt(app.modes());  tgt.load();  modes::TcDispatcher tc(app.modes().machine(),
//       tgt, auth, tgt, board);   every loop pass: tgt.set_now(now_us); tgt.set_rate(rate);
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/dictionary/decoder.hpp"
#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "estimation/sgp4/tle.hpp"
#include "firmware/common/mode_core.hpp"
#include "firmware/common/orbit_inputs.hpp"
#include "modes/tc_dispatch.hpp"

namespace adcs::fw {

/// RAM state the telecommands leave behind (lost at a reset, like the MCU's RAM).
struct TcRamState {
  bool time_valid = false;
  std::uint64_t sync_unix_ms = 0;  //!< [ms] UTC at sync_at_us
  TimeUs sync_at_us = 0;           //!< [us] board time of the last TIME_SYNC
  std::uint8_t tle[2 * dict::kTleLineLen]{};  //!< the stored TLE (load(), then each ADCS_TLE)
  bool tle_valid = false;
  std::uint8_t tle_epoch_year = 0;       //!< two-digit year of the TLE epoch
  std::uint32_t tle_epoch_day_x1e3 = 0;  //!< day of year x 1000
  bool sample_requested = false;         //!< SAMPLE accepted, not yet started by the node
  std::uint16_t sample_request = 0;      //!< [s] its duration
  dict::Value test_gain{};               //!< test parameter (RAM only)

  /// [ms] UTC now, 0 before the first TIME_SYNC.
  std::uint64_t unix_ms(TimeUs now_us) const {
    return time_valid ? sync_unix_ms + static_cast<std::uint64_t>(now_us - sync_at_us) / 1000U : 0U;
  }
};

/// TLE epoch from line 1 columns 19-32 ("YYDDD.DDDDDDDD"): year and day x 1000, integers.
void tle_epoch(const std::uint8_t* line1, std::uint8_t& year, std::uint32_t& day_x1e3);

// Both interfaces have protected non-virtual destructors; the class is final and owned by value.
class AppTcTarget final : public modes::TcTarget,    // NOLINT(cppcoreguidelines-virtual-class-destructor)
                          public modes::ModeRequests {
 public:
  explicit AppTcTarget(ModeCore& core);
  AppTcTarget(const AppTcTarget&) = delete;
  AppTcTarget& operator=(const AppTcTarget&) = delete;
  /// Reads the TEST sequence and the TLE records (after ModeCore::init()).
  void load();
  void set_orbit_inputs(OrbitInputs* o) { orbit_ = o; }
  void set_now(TimeUs now_us) { now_us_ = now_us; }
  /// The |ω| the application last gave the mode machine (refusal texts).
  void set_rate(const modes::RateInput& w) { rate_ = w; }
  void set_firmware_version(std::uint32_t v) { firmware_version_ = v; }
  const TcRamState& ram() const { return ram_; }
  TcRamState& ram() { return ram_; }
  ModeCore& core() { return core_; }
  const ModeCore& core() const { return core_; }

  // modes::TcTarget
  const modes::ConfigParams& config() const override { return core_.config(); }
  Status write_config(const modes::ConfigParams& c) override;
  const modes::TestSequence& test_sequence() const override { return seq_; }
  Status write_test_sequence(const modes::TestSequence& s) override;
  void driver_override(std::uint8_t driver, bool enabled) override;
  void start_sample(std::uint16_t duration_s) override;
  std::uint64_t time_sync(std::uint64_t unix_ms) override;
  modes::TleUpload upload_tle(const std::uint8_t* lines) override;
  modes::RateInput rate() const override { return rate_; }
  bool extra_param(std::uint8_t id, dict::Value& v) const override;
  Status set_extra_param(std::uint8_t id, const dict::Value& v) override;

  // modes::ModeRequests (dispatcher time in ms, ModeCore in us)
  modes::CommandResult request(std::uint64_t t_ms, modes::Mode target) override {
    return core_.request(static_cast<TimeUs>(t_ms * 1000U), target);
  }
  modes::CommandResult request_diagnostics(std::uint64_t t_ms) override {
    return core_.request_diagnostics(static_cast<TimeUs>(t_ms * 1000U));
  }
  modes::CommandResult request_clear_prohibition(std::uint64_t t_ms) override {
    return core_.request_clear_prohibition(static_cast<TimeUs>(t_ms * 1000U));
  }

 private:
  ModeCore& core_;
  OrbitInputs* orbit_ = nullptr;
  modes::TestSequence seq_{};
  modes::RateInput rate_{};
  TcRamState ram_{};
  TimeUs now_us_ = 0;
  std::uint32_t firmware_version_ = 0;
};

}  // namespace adcs::fw
