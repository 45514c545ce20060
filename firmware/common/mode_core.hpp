// The board-common "mode core": ModeMachine + ParamStore (on the board's EEPROM) + Supervisor
// (FDI), driven from the applications' slots (seed 001 §3.6.1, Table 3.11, §6.7, §6.8,
// App. H.1.1; docs/MODES.md "Firmware integration"). Integer only: ADCS1 runs it.
//
// Per 10 Hz control period the application does
//   const ModeDecision d = core.decide();          // Table 3.11 for the present mode
//   if (d.sample_mag) { chain.control(...); core.mag_samples(a, b, lsb_nT); } else chain.idle();
//   core.step(now, detumble_done, rate);           // FDI -> machine -> persistence -> log
// and once per second core.housekeeping(now) (parameter-store scrubbing).
//
// Start modes:
//   Boot     - flight behaviour: OFF -> DIAGNOSTICS (3 s magnetometer check) -> IDLE until the
//              §6.8 timer (persisted in the EEPROM) expires -> DETUMBLE; once detumbling has
//              started, later boots go DIAGNOSTICS -> DETUMBLE. FDI acts: a faulty magnetometer
//              is dropped from the vote, no working set -> IDLE, actuators prohibited.
//   Detumble - bench/scenario start (issue D scenarios, unit tests): DIAGNOSTICS skipped, the
//              board is in DETUMBLE from the first period; FDI only observes and counts.
// Diagnostics retry (project policy): in IDLE with the actuators prohibited while detumbling is
// due (timer expired or started before), DIAGNOSTICS is re-run up to kDiagRetries times,
// kDiagRetryGapMs apart, so a transient sensor dropout during a check cannot cancel the
// autonomous start (§6.8) for good.
//
// Telecommand API (for the telecommand handler): request(), request_diagnostics(),
// request_clear_prohibition() return the machine's CommandResult (accepted or a Reject
// reason); mode(), machine(), config(), store(), supervisor() for queries.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "drivers/hbridge/coil_signature.hpp"
#include "drivers/magnetometer/hmc6343.hpp"
#include "hal/nvm.hpp"
#include "hal/watchdog.hpp"
#include "modes/adcs_params.hpp"
#include "modes/event_queue.hpp"
#include "modes/fdi.hpp"
#include "modes/mode_machine.hpp"
#include "modes/param_store.hpp"

namespace adcs::fw {

enum class StartMode : std::uint8_t { Detumble, Boot };

/// What the application needs besides BoardHardware for the modes; all optional.
struct ModeHardware {
  hal::Nvm* nvm = nullptr;            //!< board EEPROM; nullptr: RAM only (nothing persists)
  hal::Watchdog* watchdog = nullptr;  //!< kicked by BoardApp when every slot ran
  modes::ResetCause reset_cause = modes::ResetCause::PowerOn;  //!< from the reset controller
  StartMode start = StartMode::Detumble;
};

/// Table 3.11 for the present mode, as the application acts on it in one control period.
struct ModeDecision {
  bool sample_mag = false;         //!< read the magnetometers (sensors include kSensMagnetometer)
  bool detumble = false;           //!< B-dot drives the coils (controller Simple, allowed)
  bool estimate = false;           //!< attitude estimation (ADCS2 1 Hz slot)
  bool actuators_allowed = false;  //!< coils may be driven at all
  modes::Controller controller = modes::Controller::None;
  std::uint8_t mag_unit_mask = 0x3;  //!< bit u: unit u may enter the vote (FDI selection)
  /// Bit d-1: H-bridge driver d (1..9) may be driven. Table H.2 drivers_enabled minus the
  /// drivers with a latched FDI coil fault, a substitute on an axis left without one (other
  /// half, then the other set), ground overrides (driver_override) winning over both.
  std::uint16_t coil_driver_mask = 0x007;
  /// Coil FDI probes run (DetumbleChain::set_probe): flight start (Boot) in DETUMBLE.
  bool coil_probe = false;
  /// DIAGNOSTICS actuator check (flight start, actuators allowed): the chain probes every
  /// driver in turn and drives nothing else (DetumbleChain::set_probe(true, true)).
  bool coil_test = false;
  /// TEST (controller Manual, actuators allowed): the stored TEST sequence (Table H.2
  /// test_sequence, kRecTestSeq, read at TEST entry) is in a step; test_m_B is its dipole.
  /// false once a step of duration 0 or the 8th step has ended: coils off, TEST continues.
  bool test_drive = false;
  std::int8_t test_m_B[3] = {0, 0, 0};  //!< [1/127 of full scale] TEST step dipole per axis
  /// IDLE for idle_low_power_s without a telecommand (ModeMachine::low_power). IDLE samples
  /// and drives nothing in any case (Table 3.11); this is the power-system hint.
  bool low_power = false;
};

/// One logged machine or FDI event with the board time.
struct ModeLogEntry {
  std::uint64_t t_ms = 0;  //!< [ms] board time
  bool fdi = false;        //!< false: `mode` holds the machine event; true: `fault`
  modes::Event mode{};
  modes::FdiEvent fault{};
};

struct ModeCounters {
  std::uint32_t transitions = 0;     //!< mode changes
  std::uint32_t commands_rejected = 0;
  std::uint32_t faults_detected = 0; //!< FDI latched a sensor/actuator fault
  std::uint32_t mag_switches = 0;    //!< active magnetometer changed
  std::uint32_t diag_retries = 0;
  std::uint32_t store_events = 0;    //!< repairs, defaults, write failures
  std::uint32_t persist_writes = 0;  //!< boot-record writes
  std::uint32_t persist_failures = 0;
};

/// DIAGNOSTICS result bits of the ADCS2 sensor checks (firmware/adcs2/sensor_diag.hpp).
enum DiagGyroBits : std::uint16_t {
  kDiagGyroUnreadable = 0x0007,  //!< bit a: axis a unreadable (ADC error / rail) in most samples
  kDiagGyroOffset = 0x0038,      //!< bit 3+a: |mean rate| beyond rate guard + offset tolerance
  kDiagGyroNoise = 0x01C0,       //!< bit 6+a: second-difference noise above the bound
  kDiagGyroStuck = 0x0E00,       //!< bit 9+a: raw counts within ±4 over the whole window
  kDiagGyroRan = 0x8000,         //!< the check ran (0: no gyro data, e.g. ADCS1 or no ADC)
};
enum DiagSunBits : std::uint32_t {
  kDiagSunUnreadable = 0x0000003FU,  //!< bit f: face f's board does not answer (read errors)
  kDiagSunRange = 0x00000FC0U,       //!< bit 6+f: photodiode saturated or above 1.5 i_max
  kDiagSunTemp = 0x0003F000U,        //!< bit 12+f: temperature unreadable or outside [-80, 120] °C
  kDiagSunTooManyLit = 0x00040000U,  //!< more than 3 faces lit beyond dark + X
  kDiagSunSum = 0x00080000U,         //!< sum of currents above sqrt(3) i_max + albedo allowance
  kDiagSunRan = 0x80000000U,
};

/// The ADCS2 sensor checks of one DIAGNOSTICS run (SensorDiag -> ModeCore::sensor_diag).
struct SensorDiagResult {
  std::uint16_t gyro = 0;  //!< DiagGyroBits
  std::uint32_t sun = 0;   //!< DiagSunBits
  /// Axes to latch in the supervisor (unreadable -> Bus, stuck -> Stuck, noise -> Noisy); an
  /// offset failure is reported only (it cannot be told from a rotation beyond the guard).
  modes::SensorFault gyro_fault[3] = {modes::SensorFault::None, modes::SensorFault::None, modes::SensorFault::None};
};

/// The result table of the last DIAGNOSTICS run (telemetry diag_*, docs/MODES.md).
struct DiagReport {
  std::uint32_t t_s = 0;       //!< [s] board uptime when the verdict was given (0: none this boot)
  std::uint8_t result = 0;     //!< modes::DiagResult (0 Pending: none yet)
  std::uint8_t mag = 0;        //!< SensorFault of unit 0 (bits 0-3) and unit 1 (bits 4-7)
  std::uint16_t coil_pass = 0; //!< diag_coil_pass()
  std::uint16_t coil_fail = 0; //!< diag_coil_fail()
  std::uint16_t gyro = 0;      //!< DiagGyroBits
  std::uint32_t sun = 0;       //!< DiagSunBits
};

/// NVM in RAM for boards without an EEPROM (QEMU images, clock-only constructors).
class RamNvm final : public hal::Nvm {  // NOLINT(cppcoreguidelines-virtual-class-destructor): final, owned by value
 public:
  static constexpr std::size_t kPageSize = 64;
  static constexpr std::size_t kPages = 27;  //!< the ADCS records (docs/MODES.md): 27 pages with the TLE
  RamNvm();
  std::size_t page_size() const override { return kPageSize; }
  std::size_t page_count() const override { return kPages; }
  Status read(std::size_t offset, std::uint8_t* data, std::size_t len) override;
  Status write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) override;

 private:
  std::uint8_t mem_[kPageSize * kPages]{};
};

class ModeCore {
 public:
  static constexpr std::size_t kLogCapacity = 32;
  static constexpr std::uint32_t kDiagSamples = 30;       //!< [periods] 3 s sensor check
  static constexpr std::uint8_t kDiagRetries = 3;
  static constexpr std::uint32_t kDiagRetryGapMs = 60000;  //!< [ms]
  static constexpr std::uint32_t kDiagMaxSamples = 60;     //!< [periods] coil check deadline (6 s)
  static constexpr std::uint8_t kDiagCoilFails = 2;        //!< failed checks that latch a driver
  static constexpr std::int64_t kDiagRatioMinPct = 30;     //!< [%] measured / expected signature
  static constexpr std::int64_t kDiagRatioMaxPct = 300;
  static constexpr std::uint32_t kControlPeriodMs = 100;   //!< [ms] 10 Hz control (TEST step clock)
  using Log = modes::EventQueue<ModeLogEntry, kLogCapacity>;

  ModeCore(modes::Board board, const ModeHardware& mh);
  ModeCore(const ModeCore&) = delete;
  ModeCore& operator=(const ModeCore&) = delete;

  /// Loads the parameter store, configures the machine and powers it on at now_us. Ok, or the
  /// store's error (the machine then runs from the defaults and still powers on).
  [[nodiscard]] Status init(TimeUs now_us);

  /// Table 3.11 for the present mode (and the FDI's magnetometer selection).
  ModeDecision decide() const;
  /// The magnetometer samples of this period (only in periods with decide().sample_mag).
  void mag_samples(const drivers::MagCounts& a, const drivers::MagCounts& b, std::int32_t lsb_nT);
  /// A completed coil probe of the detumble chain (drivers/hbridge/coil_signature.hpp): one
  /// FDI trial of that driver against the calibrated signature, with the healthy units.
  void coil_probe(const drivers::CoilProbe& p, std::int32_t lsb_nT);
  /// ADCS2: one 10 Hz gyro sample into the gyro FDI (Supervisor::gyro_sample).
  void gyro_sample(const modes::GyroReading& r) { sup_.gyro_sample(r); }
  /// ADCS2: the sensor checks of this DIAGNOSTICS (before its verdict): bits into the report,
  /// failed gyro axes latched; a failed check makes the verdict Recovered.
  void sensor_diag(const SensorDiagResult& r);
  /// End of the control period: diagnostics verdict, FDI faults, machine step, persistence, log.
  void step(TimeUs now_us, bool detumble_done, modes::RateInput rate);
  /// 1 Hz: background scrubbing of the parameter store (one record per call).
  void housekeeping(TimeUs now_us);

  // --- telecommand API ---
  modes::CommandResult request(TimeUs now_us, modes::Mode target);
  modes::CommandResult request_diagnostics(TimeUs now_us);
  modes::CommandResult request_clear_prohibition(TimeUs now_us);
  /// An authenticated reboot/shutdown (CSP reboot port) resets the board next: the commanded
  /// reset goes into the boot record now, before the reset, so the next boot is not counted
  /// as a short one (docs/MODES.md "Reset storm"). Non-Ok: not persisted (the next boot
  /// then counts as uncommanded).
  [[nodiscard]] Status prepare_commanded_reset(TimeUs now_us);
  /// A validated configuration a telecommand has just written to the store (Table H.2):
  /// thresholds, start timer, pointing reference and slots, drivers_enabled take effect at
  /// once; magnetorquer_set at the next DIAGNOSTICS or boot (the supervisor is rebuilt there).
  /// The bench start keeps DIAGNOSTICS off. InvalidArgument (nothing changed) if invalid.
  [[nodiscard]] Status apply_config(const modes::ConfigParams& c);
  /// ADCS2_EN_DRIVER / ADCS2_DIS_DRIVER (Table H.1), driver 1..9 (others ignored): enabled
  /// clears the driver's fault latch and forces it into coil_driver_mask; disabled keeps it off.
  /// Holds until the opposite command (also across a DIAGNOSTICS re-run; not across a reset:
  /// the persisted drivers_enabled carries the choice over).
  void driver_override(std::uint8_t driver, bool enabled);

  // --- queries / telemetry ---
  modes::Mode mode() const { return machine_.mode(); }
  StartMode start_mode() const { return start_; }
  const modes::ModeMachine& machine() const { return machine_; }
  const modes::ConfigParams& config() const { return cfg_; }
  modes::ParamStore& store() { return store_; }
  const modes::Supervisor& supervisor() const { return sup_; }
  modes::Supervisor& supervisor() { return sup_; }
  const modes::ModePersist& persist() const { return machine_.persist(); }  //!< boot count, reset cause
  const ModeCounters& counters() const { return counters_; }
  /// Last DIAGNOSTICS actuator check, bit d-1 = driver d: field change of the right sign and
  /// 30..300 % of the calibrated signature / failed kDiagCoilFails times (latched) / not run.
  std::uint16_t diag_coil_pass() const { return diag_pass_; }
  std::uint16_t diag_coil_fail() const { return diag_fail_; }
  /// The result table of the last DIAGNOSTICS verdict of this boot (telemetry).
  const DiagReport& diag_report() const { return report_; }
  Status init_status() const { return init_status_; }
  /// Transitions, telecommand results and FDI events, oldest first (telemetry / log drains it).
  Log& log() { return log_; }

 private:
  static std::uint64_t ms(TimeUs t_us) { return static_cast<std::uint64_t>(t_us / 1000U); }
  modes::SupervisorConfig supervisor_config() const;
  modes::DiagResult diagnostics_verdict();
  void drain(std::uint64_t t_ms);
  void write_persist();
  void maybe_retry(std::uint64_t t_ms);
  void reset_supervisor();
  void diag_coil_check(int driver, const modes::CoilTrial& t);
  void test_step(ModeDecision& d) const;

  modes::Board board_;
  StartMode start_;
  modes::ResetCause reset_cause_;
  RamNvm ram_;
  modes::ParamStore store_;
  modes::ConfigParams cfg_{};
  modes::ModeMachine machine_;
  modes::Supervisor sup_;
  modes::Mode last_mode_ = modes::Mode::Off;
  std::uint32_t diag_periods_ = 0;
  bool fed_since_entry_ = false;
  std::uint8_t retries_ = 0;
  std::uint64_t last_retry_ms_ = 0;
  std::uint16_t diag_pass_ = 0;
  std::uint16_t diag_fail_ = 0;
  std::uint8_t diag_fails_[modes::kDrivers]{};
  std::uint8_t diag_probes_ = 0;  //!< probe results in this DIAGNOSTICS (saturating)
  SensorDiagResult sensor_diag_{};  //!< ADCS2 sensor checks of this DIAGNOSTICS
  DiagReport report_{};
  std::uint16_t override_on_ = 0;   //!< bit d-1: ADCS2_EN_DRIVER d in force
  std::uint16_t override_off_ = 0;  //!< bit d-1: ADCS2_DIS_DRIVER d in force
  modes::TestSequence test_seq_{};   //!< read from the store at TEST entry
  std::uint32_t test_periods_ = 0;   //!< [periods] control periods run in TEST since entry
  Status init_status_ = Status::Ok;
  ModeCounters counters_{};
  Log log_{};
};

}  // namespace adcs::fw
