// Fault detection and isolation / supervisor (seed 001 §6.7, §3.6.3 "switching between sensor
// and actuator sets ... autonomously through a supervisory system running FDI"). Integer only
// (ADCS1 runs the magnetometer and coil parts). docs/MODES.md describes the thresholds.
//
// Detectors, per 3-axis sensor unit (samples in counts of the unit's own scale, e.g. nT or
// mdeg/s), fed once per sample period:
//  * bus:    consecutive read failures >= bus_consecutive, or a leaky failure score
//            (+8 per failure, -1 per success) >= bus_score_limit;
//  * stuck:  stuck_samples consecutive samples with every axis within stuck_tol of the first;
//  * noisy:  more than a quarter of the samples in a noise_window have a squared second
//            difference above noise_d2_limit (white noise of std s has E[d2²] = 6 s²; a smooth
//            field trend contributes ~0, a step only two samples). Valid below ~100 deg/s at
//            10 Hz: faster tumbling makes the true field's second difference exceed the limit;
//  * range:  |v| outside [min_norm, max_norm] for range_samples consecutive samples (a dead
//            magnetometer reading 0, or saturated).
// Coils: after a commanded step, the measured field change at the magnetometer is compared
// with the expected one: ratio = <dB_meas, dB_exp> / |dB_exp|². Below ratio_min_pct: no field
// — classified Open (driver current below current_open_mA), Shorted (current above
// current_short_mA) or NoField (no current measurement). fail_limit consecutive failed trials
// latch the fault.
// Supervisor: magnetometer unit 0 (HMC6343) -> unit 1 (HMC5843, Table H.10); per coil axis the
// drivers in preference order (Table H.5 halves, Table H.1 magnetorquer sets; driver numbering
// 1-3 air-core first halves X/Y/Z, 4-6 second halves, 7-9 iron-core X/Y/Z, consistent with the
// Table H.2 defaults "1-3 enabled, 4-9 disabled"). No working magnetometer / no driver left on
// an axis / gyro failed -> FaultBits for the mode machine (-> IDLE, actuators prohibited).
// Reset storm: see ModeMachine (modes/mode_machine.hpp).
#pragma once
#include <cstdint>

#include "modes/event_queue.hpp"
#include "modes/mode_machine.hpp"

namespace adcs::modes {

struct SensorHealthConfig {
  std::uint16_t bus_consecutive = 10;    //!< [samples]
  std::uint16_t bus_score_limit = 200;
  std::uint16_t stuck_samples = 80;      //!< [samples] 8 s at 10 Hz
  std::int32_t stuck_tol = 0;            //!< [counts]
  std::uint16_t noise_window = 32;       //!< [samples]
  std::int64_t noise_d2_limit = 6000000; //!< [counts²] 6·(1000 nT)²: per-sample limit for magnetometers
  std::int64_t min_norm = 10000;         //!< [counts] |B| > 10 µT in LEO (IGRF 18..65 µT)
  std::int64_t max_norm = 80000;         //!< [counts]
  std::uint16_t range_samples = 20;      //!< [samples]
};

enum class SensorFault : std::uint8_t { None, Bus, Stuck, Noisy, OutOfRange };
constexpr const char* to_string(SensorFault f) {
  switch (f) {
    case SensorFault::None: return "none";
    case SensorFault::Bus: return "bus failures";
    case SensorFault::Stuck: return "stuck";
    case SensorFault::Noisy: return "noisy";
    case SensorFault::OutOfRange: return "out of range";
  }
  return "?";
}

/// Health of one 3-axis sensor unit. The first fault latches until clear().
class SensorMonitor {
 public:
  explicit SensorMonitor(const SensorHealthConfig& c = {}) : cfg_(c) {}
  SensorFault update(bool read_ok, const std::int32_t v[3]);
  SensorFault fault() const { return fault_; }
  void clear();

 private:
  void check_sample(const std::int32_t v[3]);
  SensorHealthConfig cfg_;
  SensorFault fault_ = SensorFault::None;
  std::uint16_t bus_run_ = 0;
  std::uint32_t bus_score_ = 0;
  std::int32_t stuck_ref_[3]{};
  std::uint16_t stuck_n_ = 0;
  std::int32_t prev_[2][3]{};
  std::uint8_t have_prev_ = 0;
  std::uint16_t d2_over_ = 0;
  std::uint16_t d2_n_ = 0;
  std::uint16_t range_n_ = 0;
};

struct CoilConfig {
  std::int32_t ratio_min_pct = 30;     //!< [%] of the expected field change
  std::int32_t current_open_mA = 2;    //!< [mA] (max 15.78 mA air core, Table 3.8)
  std::int32_t current_short_mA = 40;  //!< [mA] twice the 20.0 mA iron-core maximum (Table 3.10)
  std::uint8_t fail_limit = 3;         //!< consecutive failed trials
};

enum class CoilFault : std::uint8_t { None, Open, Shorted, NoField };

struct CoilTrial {
  std::int32_t expected_dB[3];  //!< [nT] field change the step should produce at the magnetometer
  std::int32_t measured_dB[3];  //!< [nT] after minus before
  bool current_valid = false;
  std::int32_t current_mA = 0;  //!< [mA] driver current during the step
  /// Second magnetometer unit of the same trial (all zero: not used); its dot product and
  /// expected norm are added to the first unit's (more signal against the sensor noise).
  std::int32_t expected2_dB[3] = {0, 0, 0};  //!< [nT]
  std::int32_t measured2_dB[3] = {0, 0, 0};  //!< [nT]
};

class CoilMonitor {
 public:
  explicit CoilMonitor(const CoilConfig& c = {}) : cfg_(c) {}
  /// One trial; returns the latched fault (None until fail_limit consecutive failures).
  CoilFault trial(const CoilTrial& t);
  CoilFault fault() const { return fault_; }
  /// Latches f at once (a failed DIAGNOSTICS actuator check); None is ignored.
  void latch(CoilFault f) {
    if (fault_ == CoilFault::None) fault_ = f;
  }
  void clear() {
    fault_ = CoilFault::None;
    fails_ = 0;
  }

 private:
  CoilConfig cfg_;
  CoilFault fault_ = CoilFault::None;
  std::uint8_t fails_ = 0;
};

/// ADCS2 analog gyro FDI, per axis (seed 001 §6.7; sensor IDG-1215/ISZ-1215, Table 3.5).
/// Samples: the raw ADC counts (stuck) and the rate in mdeg/s (noise), once per 10 Hz period.
///  * bus/dead: bus_consecutive consecutive samples with the axis unreadable (ADC read
///    error, or the output within the driver's rail margin: unpowered or shorted);
///  * stuck:    stuck_samples consecutive samples within ±stuck_tol_counts of the first: a
///    frozen analog output read through the ADC's own noise (1 count σ) or a frozen converter
///    (identical counts); a healthy axis (0.2 °/s white noise = 60 counts σ) leaves the band at
///    once, also at a constant rate;
///  * noisy:    more than a quarter of the samples of a noise_window have a squared second
///    difference above noise_d2_limit (E[d2²] = 6σ²; the limit is 9·6·σ_datasheet²: a
///    healthy axis exceeds it with p = 0.27 %, a 10× noisier one with p = 0.76);
///  * saturated: the driver's |ω| ≥ range flag. Not latched: a true rate above the 67 °/s full
///    scale (a fast tumble after deployment) looks the same; the axis is left out of the
///    sample (and of the stuck/noise checks) while it lasts and counted (saturated_samples).
/// bus/stuck/noisy latch per axis until the supervisor is reset (DIAGNOSTICS re-run).
struct GyroHealthConfig {
  std::uint16_t bus_consecutive = 0;  //!< [samples] 0: gyro FDI off (ADCS1, default)
  std::uint16_t stuck_samples = 0;    //!< [samples]
  std::int32_t stuck_tol_counts = 0;  //!< [counts]
  std::uint16_t noise_window = 0;     //!< [samples]
  std::int64_t noise_d2_limit = 0;    //!< [(mdeg/s)²]
};

/// Magnetometer noise limit of the flight firmware (ModeCore, both boards) for the seed's sensor,
/// 3° angular noise 1σ (seed 001 §4.6.1): the per-axis σ = |B| sin 3° grows with the field, so
/// the limit is sized at the strongest LEO field, 65 µT (second-difference σ 8.3 µT): a healthy
/// unit exceeds |d2| > √6 · 11 µT with p = 0.37 % per sample (3e-15 per window), a unit with
/// 10 µT noise with 61 %. Derivation and the false alarms of the earlier 6·(6 µT)²:
/// docs/MODES.md "Magnetometer noise limit".
inline constexpr std::int64_t kMagNoiseD2Limit_nT2 = 6LL * 11000 * 11000;

/// The ADCS2 defaults (ModeCore): 1 s dead, 2 s stuck within ±4 counts, 3.2 s noise window with
/// σ_datasheet = 200 mdeg/s (seed 001 §4.6.3: 0.2 °/s) -> limit 54·200² (mdeg/s)².
inline constexpr GyroHealthConfig kAdcs2GyroHealth{10, 20, 4, 32, 54LL * 200 * 200};

/// One 10 Hz gyro sample as the FDI sees it (drivers/gyro/analog_gyro.hpp GyroSample).
struct GyroReading {
  std::uint8_t read_ok = 0;     //!< bit a: axis a read (ADC ok, not at a rail)
  std::uint8_t saturated = 0;   //!< bit a: |ω| at or beyond the full scale
  std::uint16_t counts[3] = {0, 0, 0};     //!< [counts] raw ADC
  std::int32_t w_mdps[3] = {0, 0, 0};      //!< [mdeg/s] body rate (valid where read and not saturated)
};

/// Per-axis gyro health (GyroHealthConfig). The first fault of an axis latches.
class GyroMonitor {
 public:
  explicit GyroMonitor(const GyroHealthConfig& c = {}) : cfg_(c) {}
  /// One sample; returns the axes whose fault latched in this call (bit a).
  std::uint8_t update(const GyroReading& r);
  SensorFault fault(int axis) const { return axis_[axis].fault; }
  std::uint8_t failed_mask() const;
  std::uint32_t saturated_samples() const { return saturated_; }

 private:
  struct Axis {
    SensorFault fault = SensorFault::None;
    std::uint16_t bus_run = 0;
    std::int32_t stuck_ref = 0;
    std::uint16_t stuck_n = 0;
    std::int32_t prev[2] = {0, 0};
    std::uint8_t have_prev = 0;
    std::uint16_t d2_over = 0;
    std::uint16_t d2_n = 0;
  };
  SensorFault check(Axis& a, const GyroReading& r, int i);
  GyroHealthConfig cfg_;
  Axis axis_[3]{};
  std::uint32_t saturated_ = 0;
};

inline constexpr int kDrivers = 9;
inline constexpr int kMagUnits = 2;

enum class FdiEventKind : std::uint8_t { MagFault, GyroFault, CoilFault, MagSwitched, DriverSwitched, GroundOverride };
struct FdiEvent {
  FdiEventKind kind = FdiEventKind::MagFault;
  std::uint8_t unit = 0;    //!< magnetometer unit or driver index 0..8 (DriverSwitched: mask bits 0-7)
  std::uint8_t detail = 0;  //!< SensorFault / CoilFault value, or the unit switched to (DriverSwitched: mask bit 8)
};

struct SupervisorConfig {
  Board board = Board::Adcs2;
  std::uint8_t magnetorquer_set = 1;  //!< Table H.2: 1 air core preferred, 2 iron core
  /// Table H.2 driver*_enabled (bit d = driver d+1): the drivers used while healthy. 0: one
  /// driver per axis in preference order. An axis left without a healthy enabled driver gets
  /// the first healthy one in preference order (the automatic switch to the working set).
  std::uint16_t drivers_enabled = 0;
  SensorHealthConfig mag{};
  GyroHealthConfig gyro{};  //!< set by the firmware (ADCS2: kAdcs2GyroHealth); default off
  CoilConfig coil{};
};

class Supervisor {
 public:
  explicit Supervisor(const SupervisorConfig& c);
  /// Back to the constructed state with configuration c, in place (no temporary: the M0
  /// stack is 2 KB): every latch, inhibit and queued event cleared.
  void reset(const SupervisorConfig& c);

  void mag_sample(int unit, bool read_ok, const std::int32_t b_nT[3]);
  /// ADCS2 gyro, once per 10 Hz period (GyroMonitor); a latched axis: event GyroFault
  /// (unit = axis, detail = SensorFault) and kFaultNoPointingSensors.
  void gyro_sample(const GyroReading& r);
  /// DIAGNOSTICS gyro check failed on the axes in mask: latch them as f (event, fault bit).
  void latch_gyro(std::uint8_t axes, SensorFault f);
  void coil_trial(int driver, const CoilTrial& t);
  /// DIAGNOSTICS actuator check failed for driver 0..8: latch f now (event, working set).
  void latch_coil(int driver, CoilFault f);

  /// Table H.1 ADCS2_DIS_DRIVER / ADCS2_EN_DRIVER (driver 0..8): inhibit (never used), or
  /// clear the fault latch and the inhibit and force the driver into the working set (the
  /// ground wins over the supervisor until the opposite command).
  void ground_disable(int driver);
  void ground_enable(int driver);
  /// Replaces the preferred drivers (SupervisorConfig::drivers_enabled) keeping the latches.
  void set_drivers_enabled(std::uint16_t mask);
  std::uint16_t drivers_enabled() const { return cfg_.drivers_enabled; }
  /// Drivers with a latched coil fault (bit d = driver d+1).
  std::uint16_t failed_drivers() const;

  int active_mag() const { return active_mag_; }  //!< -1: none working
  /// Drivers in use (bit d = driver d+1): the healthy preferred ones, substitutes for axes
  /// without one, ground-forced ones; never a ground-disabled one.
  std::uint16_t driver_mask() const { return mask_; }
  std::uint8_t faults() const;  //!< FaultBits for ModeMachine::step
  SensorFault mag_fault(int unit) const { return mag_[unit].fault(); }
  SensorFault gyro_fault(int axis) const { return gyro_latched_[axis] != SensorFault::None ? gyro_latched_[axis] : gyro_.fault(axis); }
  /// Gyro axes with a latched fault (bit a); the estimator stops using the gyro when non-zero.
  std::uint8_t gyro_failed() const;
  std::uint32_t gyro_saturated_samples() const { return gyro_.saturated_samples(); }
  CoilFault coil_fault(int driver) const { return coil_[driver].fault(); }
  EventQueue<FdiEvent, 16>& events() { return events_; }

 private:
  void select();
  void push(FdiEventKind k, int unit, int detail);
  SupervisorConfig cfg_;
  SensorMonitor mag_[kMagUnits];
  GyroMonitor gyro_;
  SensorFault gyro_latched_[3]{};  //!< latched by the DIAGNOSTICS check (latch_gyro)
  CoilMonitor coil_[kDrivers];
  bool inhibited_[kDrivers]{};
  bool forced_[kDrivers]{};
  int active_mag_ = 0;
  std::uint16_t mask_ = 0;
  EventQueue<FdiEvent, 16> events_{};
};

}  // namespace adcs::modes
