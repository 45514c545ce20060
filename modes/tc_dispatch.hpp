// Telecommand dispatcher (flight code, integer only, no heap): every request on the
// telecommand, parameter and reboot ports goes through here. Order of checks (docs/MODES.md
// "Telecommand dispatcher", wire formats docs/DICTIONARY.md):
//   1. command id known (dictionary, seed 001 Table H.1);
//   2. authentication: session-key trailer for every mutating command (TcAuthenticator; the
//      replay counter is persisted before anything is executed), root-key trailer for REKEY,
//      none for read-only commands (TEST_ECHO, parameter get). No key: every mutating
//      command is refused. CSP reboot/shutdown also need the trailer on this node (deviation
//      from libcsp, whose reboot service is open);
//   3. decoding per the dictionary: board, length, argument types and ranges;
//   4. the current mode accepts it (Table H.1 source states, the dictionary's "states");
//   5. dynamic checks (hysteresis ordering omega_hys1 < omega_hys2, omega_hys3; unit
//      quaternions) and the mode machine's guards (POINTING only below omega_hys1, actuator
//      prohibition, DIAGNOSTICS busy);
//   6. the effect, through the ModeMachine (mode requests) and a TcTarget (everything else).
// A refusal is never silent: the reply carries the dictionary reason, a detail byte and a
// reason text that names the state or the allowed range.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/dictionary/decoder.hpp"
#include "common/core/status.hpp"
#include "modes/adcs_params.hpp"
#include "modes/mode_machine.hpp"
#include "modes/tc_auth.hpp"

namespace adcs::modes {

/// Canonical CSP header bytes the authentication tag covers (TcFrame::header): source and
/// destination address (BE16 each) and the source port; the destination port is TcFrame::port.
/// Priority and flags are not covered (a CRC32 flag may be set or stripped on the way).
inline constexpr std::size_t kAuthHeaderSize = 5;
constexpr void auth_header(std::uint16_t src, std::uint16_t dst, std::uint8_t sport,
                           std::uint8_t out[kAuthHeaderSize]) {
  out[0] = static_cast<std::uint8_t>(src >> 8);
  out[1] = static_cast<std::uint8_t>(src);
  out[2] = static_cast<std::uint8_t>(dst >> 8);
  out[3] = static_cast<std::uint8_t>(dst);
  out[4] = sport;
}

inline constexpr std::size_t kReasonTextMax = 96;            //!< [byte] reason text in replies
inline constexpr std::size_t kTcReplyMax = 4 + kReasonTextMax;

/// A reply ready for the wire (docs/DICTIONARY.md port table). len == 0: send nothing.
struct TcReply {
  dict::Reason reason = dict::Reason::Ok;
  std::uint8_t detail = 0;  //!< argument index, AuthResult or Reject
  std::uint8_t data[kTcReplyMax]{};
  std::size_t len = 0;
};

struct TleUpload {
  Status status = Status::Ok;
  std::uint8_t epoch_year = 0;          //!< two-digit year of the epoch
  std::uint32_t epoch_day_x1e3 = 0;     //!< day of year x 1000
  const char* field = "";               //!< static name of the offending field (may be empty)
  const char* reason = "";              //!< static text when status != Ok
};

/// What the dispatcher acts on besides the mode machine. The firmware (and host_sim/node)
/// implement it over the parameter store, the supervisor, the SAMPLE buffer and the clock.
class TcTarget {
 public:
  virtual const ConfigParams& config() const = 0;
  /// Persist (parameter store, three copies) and apply an already validated configuration.
  [[nodiscard]] virtual Status write_config(const ConfigParams& c) = 0;
  virtual const TestSequence& test_sequence() const = 0;
  [[nodiscard]] virtual Status write_test_sequence(const TestSequence& s) = 0;
  /// Supervisor override (ADCS2_EN/DIS_DRIVER) after drivers_enabled was written.
  virtual void driver_override(std::uint8_t driver, bool enabled) = 0;
  /// ADCS2_SAMPLE: restart the capture buffer for duration_s seconds.
  virtual void start_sample(std::uint16_t duration_s) = 0;
  /// TIME_SYNC: set UTC [ms since 1970]; returns the UTC before the change (0: none).
  virtual std::uint64_t time_sync(std::uint64_t unix_ms) = 0;
  /// ADCS_TLE: 138 bytes (line 1, line 2; checksums already verified). Parse and install.
  virtual TleUpload upload_tle(const std::uint8_t* lines) = 0;
  /// Latest |ω| given to the mode machine (for the POINTING refusal text).
  virtual RateInput rate() const = 0;
  /// Dictionary parameters outside ConfigParams (test_gain, firmware_version): false if unknown.
  virtual bool extra_param(std::uint8_t id, dict::Value& v) const = 0;
  [[nodiscard]] virtual Status set_extra_param(std::uint8_t id, const dict::Value& v) = 0;

 protected:
  ~TcTarget() = default;
};

/// Where mode requests go: the ModeMachine itself (tests, MachineRequests) or the firmware's
/// ModeCore (firmware/common/app_tc_target.hpp), which also resets its retry policy, drains
/// the events into its log and persists the boot record at once.
class ModeRequests {
 public:
  virtual CommandResult request(std::uint64_t t_ms, Mode target) = 0;
  virtual CommandResult request_diagnostics(std::uint64_t t_ms) = 0;
  virtual CommandResult request_clear_prohibition(std::uint64_t t_ms) = 0;

 protected:
  ~ModeRequests() = default;
};

/// ModeRequests straight on a ModeMachine (nullptr: every request refused WrongState).
class MachineRequests final : public ModeRequests {  // NOLINT(cppcoreguidelines-virtual-class-destructor): final, owned by value
 public:
  explicit MachineRequests(ModeMachine* mm) : mm_(mm) {}
  CommandResult request(std::uint64_t t_ms, Mode target) override {
    return mm_ != nullptr ? mm_->request(t_ms, target) : CommandResult{false, Reject::WrongState};
  }
  CommandResult request_diagnostics(std::uint64_t t_ms) override {
    return mm_ != nullptr ? mm_->request_diagnostics(t_ms) : CommandResult{false, Reject::WrongState};
  }
  CommandResult request_clear_prohibition(std::uint64_t t_ms) override {
    return mm_ != nullptr ? mm_->request_clear_prohibition(t_ms) : CommandResult{false, Reject::WrongState};
  }

 private:
  ModeMachine* mm_;
};

/// Refusal counters for housekeeping telemetry.
struct TcCounters {
  std::uint32_t accepted = 0;      //!< commands and parameter sets carried out
  std::uint32_t rejected = 0;      //!< refused after authentication (or open): decode/state/guard/failure
  std::uint32_t auth_refused = 0;  //!< refused by authentication (commands, sets, reboot)
  AuthResult last_auth = AuthResult::NoKey;
};

enum class SystemRequest : std::uint8_t { None, Reboot, Shutdown };

class TcDispatcher {
 public:
  TcDispatcher(ModeMachine& mm, TcAuthenticator& auth, TcTarget& target, Board board);
  /// Mode requests through `requests` (the firmware's ModeCore); `mm` is read for the state.
  TcDispatcher(const ModeMachine& mm, ModeRequests& requests, TcAuthenticator& auth, TcTarget& target,
               Board board);

  /// Telecommand port: f.payload = [cmd id][args][trailer].
  void command(const TcFrame& f, std::uint64_t t_ms, TcReply& out);
  /// Parameter port: get [1][id] (open), set [2][id][value][trailer].
  void parameter(const TcFrame& f, std::uint64_t t_ms, TcReply& out);
  /// CSP reboot port: [magic BE32][trailer]; nothing happens unless authenticated.
  SystemRequest reboot(const TcFrame& f);

  const TcCounters& counters() const { return n_; }
  std::uint8_t board_mask() const { return board_mask_; }
  std::uint8_t state() const { return static_cast<std::uint8_t>(mm_.mode()); }

 private:
  bool authenticated(const TcFrame& f, std::size_t& body_len, TcReply& out);
  void execute(const dict::DecodedCommand& d, std::uint64_t t_ms, TcReply& out);
  void mode_request(const dict::CommandSpec& c, std::uint64_t t_ms, TcReply& out);
  void set_config(std::uint8_t param_id, std::int64_t v, TcReply& out);
  void drivers(std::uint8_t driver, bool on, TcReply& out);
  void attitude_ref(std::size_t slot, const dict::Value* q, TcReply& out);
  void test_step(const dict::Value* a, TcReply& out);
  void tle(const std::uint8_t* lines, TcReply& out);
  void rekey(const TcFrame& f, const dict::CommandSpec& c, TcReply& out);
  void refuse_decode(const dict::Verdict& v, const dict::CommandSpec* c, std::size_t len, TcReply& out);
  void finish(TcReply& out);

  const ModeMachine& mm_;
  MachineRequests own_;
  ModeRequests& req_;
  TcAuthenticator& auth_;
  TcTarget& target_;
  std::uint8_t board_mask_;
  TcCounters n_{};
};

}  // namespace adcs::modes
