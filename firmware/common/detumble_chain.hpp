// The detumble chain of one board, per 100 ms control period (seed 001 §3.4.3, §7; docs/BDOT.md):
//
//   service(now) (every main-loop pass): H-bridge off edge at t_a + on_time; in the
//       measurement window (coils quiet) send "post mag data" to both magnetometers
//   control(now) (10 Hz slot, = t_a of the next period):
//       read both magnetometers -> vote -> counts to B-dot units -> Bdot<S>::step()
//       -> scale<S>() -> H-bridge apply() (coils on for on_time) — or coils off when
//       detumble is disabled or the actuators are not ours (arbitration)
//   housekeeping(now) (1 Hz slot): detumble-done state and fault snapshot
//
// S = control::bdot::QB on ADCS1 (integer only), float on ADCS2. The first period has no
// sample (nothing was requested yet): B-dot counts one "missing" sample and commands zero.
#pragma once
#include <cstdint>
#include <type_traits>

#include "control/bdot/bdot.hpp"
#include "control/bdot/scaling.hpp"
#include "drivers/hbridge/coil_signature.hpp"
#include "drivers/hbridge/hbridge.hpp"
#include "drivers/magnetometer/hmc6343.hpp"
#include "drivers/magnetometer/mag_units.hpp"
#include "drivers/magnetometer/mag_voter.hpp"
#include "firmware/common/board_hardware.hpp"

namespace adcs::fw {

/// Board-independent integer telemetry of the detumble chain (simulator log, later CAN).
struct DetumbleTelemetry {
  std::int32_t b_B_nT[3] = {0, 0, 0};   //!< [nT] voted field, body axes
  TimeUs b_t_us = 0;                    //!< [us] sample time
  bool b_valid = false;
  drivers::MagVote vote = drivers::MagVote::kNone;
  std::int32_t m_B_uAm2[3] = {0, 0, 0};  //!< [uA m²] commanded coil dipole (after B-dot)
  bool m_valid = false;                  //!< false: held or zero (safe)
  //! [uA m²] coil dipole realised this period, on-time average: the command (within ±m_max)
  //! times the on-time fraction on the axes driven; 0 where nothing was driven (the
  //! estimator's actuation input, issue H).
  std::int32_t m_avg_B_uAm2[3] = {0, 0, 0};
  control::bdot::SampleVerdict verdict = control::bdot::SampleVerdict::kNotConfigured;
  bool detumbled = false;                //!< detumble-done flag (hysteresis)
  bool detumbled_valid = false;
  std::uint32_t detumbled_seconds = 0;   //!< [s] consecutive housekeeping ticks with the flag
  bool enabled = false;                  //!< detumble mode flag
  bool actuators_allowed = false;        //!< last period: arbitration let us drive
  std::uint32_t steps = 0;               //!< control periods run
};

template <class S>
class DetumbleChain {
 public:
  using Scalar = S;
  using N = control::bdot::Num<S>;
  static constexpr control::bdot::BdotConfig<S> kBdotConfig = control::bdot::BdotConfig<S>::designed();
  static constexpr control::bdot::ScalingConfig<S> kScaling = control::bdot::ScalingConfig<S>::seed();

  explicit DetumbleChain(const BoardHardware& hw)
      : mag_{drivers::Hmc6343(hw.mag_bus[0], mag_config(hw, 0)), drivers::Hmc6343(hw.mag_bus[1], mag_config(hw, 1))},
        hb_(hw.coils),
        m_q26_(drivers::uT_per_count_q26(mag_config(hw, 0).lsb_nT)) {}

  [[nodiscard]] Status init() {
    hb_.init();
    return bdot_.configure(kBdotConfig);
  }

  /// Replaces the B-dot configuration (e.g. BdotConfig::seed() for seed replication, a
  /// parameter-store value later); on error the controller commands zero (Bdot::configure).
  [[nodiscard]] Status configure(const control::bdot::BdotConfig<S>& cfg) { return bdot_.configure(cfg); }

  void set_enabled(bool on) { tm_.enabled = on; }
  bool enabled() const { return tm_.enabled; }
  /// Units allowed into the vote (bit u = unit u; the mode core's FDI selection). A masked
  /// unit is still read (its driver keeps counting) but enters the vote as invalid.
  void set_unit_mask(std::uint8_t mask) { unit_mask_ = mask; }
  /// H-bridge drivers that may be driven (bit d-1 = driver d; the mode core's
  /// coil_driver_mask). An axis whose air-core drivers are all masked is carried by its
  /// iron-core driver when that one is in the mask (and vice versa); a driver outside the
  /// mask is never enabled.
  void set_driver_mask(std::uint16_t mask) { driver_mask_ = static_cast<std::uint16_t>(mask & drivers::kAllDriversMask); }
  std::uint16_t driver_mask() const { return driver_mask_; }
  /// Pointing (issue H, firmware/adcs2/pointing_task.hpp): while set, control() drives this
  /// coil dipole [A m²] (within m_max) instead of B-dot's, through the same scaling, PWM and
  /// measurement window; B-dot keeps running (filter and detumble flag stay current).
  void set_external_dipole(const control::bdot::Vec3T<typename N::Dipole>& m_B) {
    ext_m_B_ = m_B;
    ext_ = true;
  }
  void clear_external_dipole() { ext_ = false; }
  /// TEST step (ModeDecision::test_m_B): frac[i]/127 of the B-dot per-axis limit m_max_B
  /// (the full scale of one coil per axis) as the external dipole.
  void set_test_dipole(const std::int8_t frac[3]) {
    const auto& mmax = bdot_.config().m_max_B;
    control::bdot::Vec3T<typename N::Dipole> m{};
    for (int i = 0; i < 3; ++i) {
      if constexpr (std::is_same_v<S, float>) {
        m[i] = mmax[i] * static_cast<float>(frac[i]) / 127.0f;
      } else {
        m[i] = N::Dipole::from_raw(static_cast<std::int32_t>(std::int64_t{mmax[i].raw()} * frac[i] / 127));
      }
    }
    set_external_dipole(m);
  }
  bool external_dipole() const { return ext_; }
  /// Coil probes (drivers/hbridge/coil_signature.hpp) while on: every kProbeEvery periods one
  /// driver of the mask, in turn, is driven alone at the probe voltage and both magnetometers
  /// are sampled once in the on-time; take_probe() then returns the result after the
  /// following control(). Only periods in which the chain drives (enabled, allowed).
  /// all = the DIAGNOSTICS actuator check: every driver in turn (mask ignored), a probe every
  /// kTestEvery periods, nothing driven in between.
  void set_probe(bool on, bool all = false) {
    probe_on_ = on;
    probe_all_ = on && all;
  }
  /// The latest completed probe (once), false if none.
  bool take_probe(drivers::CoilProbe& out) {
    if (!probe_ready_) return false;
    out = probe_;
    probe_ready_ = false;
    return true;
  }
  /// The unit's sample of the last control() (before masking), for the FDI.
  const drivers::MagCounts& unit_sample(int unit) const { return unit_[unit]; }
  std::int32_t lsb_nT() const { return mag_[0].config().lsb_nT; }

  /// A period without sampling or control (IDLE, Table 3.11): coils off once, no window.
  void idle() {
    if (!idle_) {
      hb_.init();
      idle_ = true;
    }
    for (std::int32_t& m : tm_.m_B_uAm2) m = 0;
    for (std::int32_t& m : tm_.m_avg_B_uAm2) m = 0;
    tm_.m_valid = false;
    tm_.actuators_allowed = false;
  }

  static constexpr std::uint8_t kProbeEvery = 10;     //!< [periods] one probe per second
  static constexpr std::uint8_t kTestEvery = 2;       //!< [periods] DIAGNOSTICS: probe, quiet, ...
  static constexpr std::uint32_t kIronProbeOnUs = 40000;     //!< [us] iron-core probe on-time
  static constexpr std::uint32_t kIronProbeQuietUs = 40000;  //!< [us] then 7 τ before the window
  static constexpr TimeUs kProbeFirstUs = 20000;      //!< [us] earliest sample after t_a (coil settled)
  static constexpr TimeUs kProbeFetchUs = 2000;       //!< [us] request -> read (datasheet: 1 ms)
  static constexpr TimeUs kProbeSpanUs = 100000;      //!< [us] window to window (one period)
  static constexpr std::int16_t kProbeAir_mV = 1250;  //!< [mV] the coil voltage limit (§3.4.3)
  static constexpr std::int16_t kProbeIron_mV = 300;  //!< [mV] keeps |B| inside the ±2 G range

  /// Main-loop pass: probe sample, actuation edges, the magnetometer request in the window.
  /// The probe sample is requested at the first pass >= kProbeFirstUs into the on-time and read
  /// at the first pass >= kProbeFetchUs later (before the window request, which would replace it).
  void service(TimeUs now_us, bool allowed) {
    if (pr_.active) probe_service(now_us);
    if (hb_.service(now_us, allowed)) {
      for (auto& m : mag_) {
        (void)m.request(now_us);  // failures are counted by the driver; fetch sees no request
      }
    }
  }

  /// 10 Hz: sample -> vote -> B-dot -> scaling -> H-bridges.
  void control(TimeUs now_us, bool allowed) {
    idle_ = false;
    unit_[0] = mag_[0].fetch(now_us);
    unit_[1] = mag_[1].fetch(now_us);
    finish_probe();
    drivers::MagCounts a = unit_[0];
    drivers::MagCounts b = unit_[1];
    a.valid = a.valid && (unit_mask_ & 1U) != 0;
    b.valid = b.valid && (unit_mask_ & 2U) != 0;
    const drivers::MagCounts v = voter_.vote(a, b);
    control::bdot::MagSample<S> s{};
    for (int i = 0; i < 3; ++i) {
      s.b_B_uT[i] = to_uT(v.b_B[i]);
    }
    s.valid = v.valid;
    out_ = bdot_.step(s, v.valid ? v.t_us : now_us);
    const control::bdot::CoilCommand cmd = scale_masked(ext_ ? ext_m_B_ : out_.m_B.value);
    drivers::CoilDrive d = drivers::to_drive(cmd);
    if (probe_all_) d.driver_enable_mask = 0;  // actuator check: only the probes drive
    if (probe_on_ && allowed && tm_.enabled && ++probe_wait_ >= (probe_all_ ? kTestEvery : kProbeEvery)) {
      start_probe(d, cmd, now_us);
    }
    if (!tm_.enabled) {
      d.driver_enable_mask = 0;  // keep the period and window, drive nothing
    }
    hb_.apply(d, now_us, allowed);
    record(v, allowed);
    record_average(allowed ? d.driver_enable_mask : 0, cmd.on_per_10k);
  }

  /// 1 Hz: detumble-done bookkeeping.
  void housekeeping(TimeUs /*now_us*/) {
    tm_.detumbled_seconds = (tm_.detumbled && tm_.detumbled_valid) ? tm_.detumbled_seconds + 1 : 0;
  }

  const DetumbleTelemetry& telemetry() const { return tm_; }
  const control::bdot::BdotOutput<S>& last_output() const { return out_; }
  const control::bdot::Bdot<S>& bdot() const { return bdot_; }
  const drivers::Hmc6343& magnetometer(int unit) const { return mag_[unit]; }
  const drivers::MagVoter& voter() const { return voter_; }
  const drivers::HbridgeDriver& hbridge() const { return hb_; }

 private:
  static drivers::Hmc6343Config mag_config(const BoardHardware& hw, int unit) {
    drivers::Hmc6343Config c{};
    c.addr7 = hw.mag_addr7[unit];
    return c;
  }

  typename N::Field to_uT(std::int32_t counts) const {
    if constexpr (std::is_same_v<S, float>) {
      return drivers::counts_to_uT(counts, mag_[0].config().lsb_nT);
    } else {
      return drivers::counts_to_uT_q16(counts, m_q26_);
    }
  }

  /// Probe period: driver `driver` alone at ±probe voltage (sign of the commanded voltage of
  /// its axis, so the probe still opposes Ḃ), the other axes at 0 V.
  void start_probe(drivers::CoilDrive& d, const control::bdot::CoilCommand& cmd, TimeUs now_us) {
    probe_wait_ = 0;
    int drv = -1;
    const std::uint16_t pool = probe_all_ ? drivers::kAllDriversMask : driver_mask_;
    for (int n = 0; n < drivers::kCoilDrivers && drv < 0; ++n) {
      const int c = (probe_next_ + n) % drivers::kCoilDrivers;
      if (((pool >> c) & 1U) != 0) drv = c;
    }
    if (drv < 0) return;
    probe_next_ = static_cast<std::uint8_t>((drv + 1) % drivers::kCoilDrivers);
    const int axis = drv % drivers::kCoilAxes;
    const std::int16_t mag = drv >= 6 ? kProbeIron_mV : kProbeAir_mV;
    const std::int16_t mv = cmd.voltage_mV[axis] < 0 ? static_cast<std::int16_t>(-mag) : mag;
    for (int i = 0; i < drivers::kCoilAxes; ++i) d.duty_per_10k[i] = 5000;
    d.duty_per_10k[axis] = static_cast<std::uint16_t>(5000 + mv);  // 1000 per V (scaling.hpp)
    d.driver_enable_mask = static_cast<std::uint16_t>(1U << drv);
    if (drv >= 6 && d.on_time_us > kIronProbeOnUs) {  // iron core: τ = 5.6 ms, quiet window after 7 τ
      d.on_time_us = kIronProbeOnUs;
      d.measure_start_us = kIronProbeOnUs + kIronProbeQuietUs;
      d.measure_window_us = d.period_us - d.measure_start_us;
    }
    pr_ = ProbeRun{};
    pr_.active = true;
    pr_.t_a_us = now_us;
    probe_.driver = static_cast<std::uint8_t>(drv + 1);
    probe_.voltage_mV = mv;
  }

  void probe_service(TimeUs now_us) {
    if (!pr_.requested) {
      if (pr_.done || !hb_.driving() || now_us < pr_.t_a_us + kProbeFirstUs) return;
      for (auto& m : mag_) (void)m.request(now_us);
      pr_.requested = true;
      pr_.t_req_us = now_us;
      return;
    }
    if (now_us < pr_.t_req_us + kProbeFetchUs) return;
    for (int u = 0; u < kMagUnits; ++u) pr_.on[u] = mag_[u].fetch(now_us);
    pr_.requested = false;
    pr_.done = true;
  }

  /// After the probe period's window sample: mean on-time sample minus the background
  /// interpolated between the quiet-window samples before and after.
  void finish_probe() {
    if (pr_.active && pr_.done) {
      for (int u = 0; u < kMagUnits; ++u) {
        const drivers::MagCounts& b0 = before_[u];
        const drivers::MagCounts& b1 = unit_[u];
        const drivers::MagCounts& on = pr_.on[u];
        probe_.unit_valid[u] = on.valid && b0.valid && b1.valid && b0.t_us < on.t_us && on.t_us < b1.t_us &&
                               b1.t_us - b0.t_us <= 2 * kProbeSpanUs;
        for (int i = 0; i < 3 && probe_.unit_valid[u]; ++i) {
          const auto span = static_cast<std::int64_t>(b1.t_us - b0.t_us);
          const std::int64_t bg = b0.b_B[i] + (static_cast<std::int64_t>(b1.b_B[i] - b0.b_B[i]) *
                                               static_cast<std::int64_t>(on.t_us - b0.t_us)) / span;
          probe_.dB_counts[u][i] = static_cast<std::int32_t>(on.b_B[i] - bg);
        }
      }
      probe_ready_ = probe_.unit_valid[0] || probe_.unit_valid[1];
    }
    pr_.active = false;
    before_[0] = unit_[0];
    before_[1] = unit_[1];
  }

  /// scale<S>() with the driver mask: per axis the air-core drivers of the mask, else its
  /// iron-core driver (Eq. 7.12 with that coil's parameters). The timing is the iron-core one
  /// as soon as an iron-core coil is driven (its slow discharge), else the air-core one.
  control::bdot::CoilCommand scale_masked(const control::bdot::Vec3T<typename N::Dipole>& m_B) const {
    constexpr std::uint16_t kAirMask = 0x03F, kIronMask = 0x1C0;
    control::bdot::ScalingConfig<S> c = kScaling;
    c.set = control::bdot::CoilSet::kAirCore;
    c.driver_enable_mask = static_cast<std::uint16_t>(driver_mask_ & kAirMask);
    control::bdot::CoilCommand cmd = control::bdot::scale<S>(m_B, c);
    if ((driver_mask_ & kIronMask) == 0 || cmd.dead_axes == 0) return cmd;
    c.set = control::bdot::CoilSet::kIronCore;
    c.driver_enable_mask = static_cast<std::uint16_t>(driver_mask_ & kIronMask);
    const control::bdot::CoilCommand iron = control::bdot::scale<S>(m_B, c);
    if (cmd.dead_axes == 0x7) return iron;  // no air-core coil at all: the iron-core set
    // Mixed: the iron-core timing for all (τ_iron = L/R ≈ 5.6 ms, Table 3.10 coil: its
    // current must have decayed before the measurement window), air-core axes at 27 %.
    cmd.on_per_10k = iron.on_per_10k;
    cmd.on_time_us = iron.on_time_us;
    cmd.measure_start_us = iron.measure_start_us;
    cmd.measure_window_us = iron.measure_window_us;
    for (int i = 0; i < drivers::kCoilAxes; ++i) {
      const auto bit = static_cast<std::uint8_t>(1U << i);
      if ((cmd.dead_axes & bit) == 0 || (iron.dead_axes & bit) != 0) continue;
      cmd.duty_per_10k[i] = iron.duty_per_10k[i];
      cmd.voltage_mV[i] = iron.voltage_mV[i];
      cmd.dead_axes = static_cast<std::uint8_t>(cmd.dead_axes & ~bit);
      cmd.saturated_axes = static_cast<std::uint8_t>(cmd.saturated_axes | (iron.saturated_axes & bit));
      cmd.driver_enable_mask = static_cast<std::uint16_t>(cmd.driver_enable_mask | (1U << (i + 6)));
    }
    return cmd;
  }

  static std::int32_t to_uAm2(typename N::Dipole m) {
    if constexpr (std::is_same_v<S, float>) {
      const float u = m * 1.0e6f;
      return static_cast<std::int32_t>(u >= 0.0f ? u + 0.5f : u - 0.5f);
    } else {
      return static_cast<std::int32_t>(fixed::round_shift(std::int64_t{m.raw()} * 1000000, N::Dipole::kFracBits));
    }
  }

  void record(const drivers::MagCounts& v, bool allowed) {
    for (int i = 0; i < 3; ++i) {
      tm_.b_B_nT[i] = drivers::counts_to_nT(v.b_B[i], mag_[0].config().lsb_nT);
      tm_.m_B_uAm2[i] = to_uAm2(ext_ ? ext_m_B_[i] : out_.m_B.value[i]);
    }
    tm_.b_t_us = v.t_us;
    tm_.b_valid = v.valid;
    tm_.vote = voter_.last_vote();
    tm_.m_valid = ext_ || out_.m_B.valid;
    tm_.verdict = out_.verdict;
    tm_.detumbled = out_.detumbled.value;
    tm_.detumbled_valid = out_.detumbled.valid;
    tm_.actuators_allowed = allowed;
    ++tm_.steps;
  }

  /// m_avg_B_uAm2: axis i is driven when a driver of it (air A bit i, air B bit i+3, iron
  /// bit i+6) is enabled; its command is clipped to the B-dot per-axis limit.
  void record_average(std::uint16_t enable_mask, std::uint16_t on_per_10k) {
    const auto& mmax = bdot_.config().m_max_B;
    for (int i = 0; i < 3; ++i) {
      const unsigned axis_bits = (1U << i) | (1U << (i + 3)) | (1U << (i + 6));
      const std::int64_t lim = to_uAm2(mmax[i]);
      std::int64_t m = tm_.m_B_uAm2[i];
      m = m > lim ? lim : (m < -lim ? -lim : m);
      tm_.m_avg_B_uAm2[i] = (enable_mask & axis_bits) != 0 ? static_cast<std::int32_t>(m * on_per_10k / 10000) : 0;
    }
  }

  drivers::Hmc6343 mag_[kMagUnits];
  drivers::MagVoter voter_{};
  drivers::MagCounts unit_[kMagUnits]{};
  std::uint8_t unit_mask_ = 0x3;
  std::uint16_t driver_mask_ = control::bdot::kDefaultDriverMask;
  struct ProbeRun {
    bool active = false;
    bool requested = false;
    bool done = false;                  //!< on-time sample read
    TimeUs t_a_us = 0;                  //!< [us] probe period start
    TimeUs t_req_us = 0;                //!< [us] pending request
    drivers::MagCounts on[kMagUnits]{};  //!< on-time samples
  };
  bool probe_on_ = false;
  bool probe_all_ = false;
  bool probe_ready_ = false;
  std::uint8_t probe_wait_ = 0;
  std::uint8_t probe_next_ = 0;
  ProbeRun pr_{};
  drivers::CoilProbe probe_{};
  drivers::MagCounts before_[kMagUnits]{};
  bool idle_ = false;
  bool ext_ = false;                                      //!< pointing drives the coils
  control::bdot::Vec3T<typename N::Dipole> ext_m_B_{};    //!< [A m²] pointing dipole
  drivers::HbridgeDriver hb_;
  control::bdot::Bdot<S> bdot_{};
  control::bdot::BdotOutput<S> out_{};
  DetumbleTelemetry tm_{};
  std::int64_t m_q26_;
};

}  // namespace adcs::fw
