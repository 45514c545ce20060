#include "host_sim/runner/firmware_node.hpp"

#include <optional>
#include <stdexcept>
#include <type_traits>

#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "host_sim/scenario/random.hpp"

namespace adcs::sim {
namespace {

/// The firmware's view of a SimBoard: both magnetometers on the board's I2C bus at their
/// addresses, the shared per-axis PWM and the nine driver enables, the arbitration line.
fw::BoardHardware hardware(SimBoard& b) {
  fw::BoardHardware hw{b.clock(), b.arbitration()};
  for (int u = 0; u < fw::kMagUnits; ++u) {
    hw.mag_bus[u] = &b.i2c();
    hw.mag_addr7[u] = kMagAddr7[u];
  }
  for (int axis = 0; axis < 3; ++axis) hw.coils.pwm[axis] = &b.coil_pwm(axis, 0);
  for (int d = 0; d < kNumCoils; ++d) hw.coils.enable[d] = &b.driver_enable(d + 1);
  return hw;
}

const char* lower_name(modes::Mode m) {
  switch (m) {
    case modes::Mode::Off: return "off";
    case modes::Mode::Idle: return "idle";
    case modes::Mode::Diagnostics: return "diagnostics";
    case modes::Mode::Standby: return "standby";
    case modes::Mode::Test: return "test";
    case modes::Mode::Detumble: return "detumble";
    case modes::Mode::Pointing: return "pointing";
  }
  return "?";
}

const char* reset_name(modes::ResetCause c) {
  switch (c) {
    case modes::ResetCause::PowerOn: return "power-on";
    case modes::ResetCause::Brownout: return "brown-out";
    case modes::ResetCause::Watchdog: return "watchdog";
    case modes::ResetCause::Software: return "software";
    case modes::ResetCause::External: return "external";
    case modes::ResetCause::Unknown: return "unknown";
    case modes::ResetCause::Commanded: return "commanded";
  }
  return "?";
}

template <class App>
class Node final : public FirmwareNode {
 public:
  Node(const char* name, double power_mW, const SimBoardConfig& cfg, SimActuators& act, const NodeOptions& o)
      : name_(name), power_mW_(power_mW), board_(cfg, act), hw_(hardware(board_)), opt_(o) {
    boot(0, modes::ResetCause::PowerOn);
  }
  /// Scenario firmware.bdot / firmware.bdot_wc_rad_s (seed replication, fast-tumble w_c);
  /// kept and applied again at every boot.
  void configure_bdot(BdotPreset preset, double wc_rad_s) {
    preset_ = preset;
    wc_rad_s_ = wc_rad_s;
    apply_bdot();
  }
  /// Scenario firmware.pointing_kp / pointing_kd (> 0 replaces the designed gain; ADCS2) and
  /// firmware.pointing_law (lqr: the nadir LQR of PointingTask), kept and applied again at
  /// every boot.
  void configure_pointing(double kp, double kd, const std::optional<math::Vec3d>& ki_B, bool lqr) {
    kp_ = kp;
    kd_ = kd;
    ki_B_ = ki_B;
    lqr_ = lqr;
    apply_pointing();
  }
  const char* name() const override { return name_; }
  SimBoard& board() override { return board_; }

  void poll_at(TimeUs t_us) override {
    board_.set_time_us(t_us);
    if (!app_) {
      if (t_us < power_back_us_) return;
      boot(t_us, modes::ResetCause::Brownout);
    }
    if (t_us >= hang_until_us_) {
      app_->poll_at(t_us);
      drain();
    }
    if (board_.sim_watchdog().expired()) reset_now(t_us, modes::ResetCause::Watchdog);
  }

  const char* mode() const override {
    if (!app_) return "off";
    if (!app_->detumble_enabled()) return "none";
    return lower_name(app_->modes().mode());
  }
  drivers::ActuationWindow window() const override {
    return app_ ? app_->detumble().hbridge().window() : drivers::ActuationWindow{};
  }
  const fw::DetumbleTelemetry& telemetry() const override { return app_ ? app_->telemetry() : off_tm_; }
  double board_power_mW() const override { return power_mW_; }
  std::uint32_t control_cycles() const override {
    return cycles_before_ + (app_ ? app_->counters().control_cycles : 0U);
  }

  const fw::ModeCore* mode_core() const override { return app_ ? &app_->modes() : nullptr; }
  fw::ModeCore* mode_core() override { return app_ ? &app_->modes() : nullptr; }
  fw::EstimationTask* estimation() override {  // issue G (ADCS2 only; lost at a reset)
    if constexpr (std::is_same_v<App, fw::Adcs2App>) return app_ ? &app_->estimation() : nullptr;
    return nullptr;
  }
  Status set_estimation(const fw::EstimationConfig& base) override {
    if constexpr (std::is_same_v<App, fw::Adcs2App>) {
      est_line1_ = base.tle_line1 != nullptr ? base.tle_line1 : "";
      est_line2_ = base.tle_line2 != nullptr ? base.tle_line2 : "";
      est_base_ = base;
      est_base_->tle_line1 = est_line1_.empty() ? nullptr : est_line1_.c_str();
      est_base_->tle_line2 = est_line2_.empty() ? nullptr : est_line2_.c_str();
      return app_ ? app_->set_estimation_config(*est_base_, &board_.adc(), true) : Status::Ok;
    }
    return Status::Ok;
  }
  fw::OrbitInputs* orbit_inputs() override {
    if constexpr (std::is_same_v<App, fw::Adcs2App>) return app_ ? &app_->orbit_inputs() : nullptr;
    return nullptr;
  }
  const fw::PointingTask* pointing() const override {  // issue H (ADCS2 only)
    if constexpr (std::is_same_v<App, fw::Adcs2App>) return app_ ? &app_->pointing() : nullptr;
    return nullptr;
  }
  const std::vector<ModeTransition>& transitions() const override { return timeline_; }
  const std::vector<FdiRecord>& fdi_events() const override { return fdi_; }
  void reset(TimeUs t_us, modes::ResetCause cause) override {
    if (!app_) return;  // an unpowered MCU has nothing to reset
    board_.set_time_us(t_us);
    reset_now(t_us, cause);
  }
  void power_cycle(TimeUs t_us, double off_s) override {
    board_.set_time_us(t_us);
    shutdown(t_us, "power loss");
    board_.sim_watchdog().note_reset(false);
    const TimeUs back = t_us + static_cast<TimeUs>(off_s * 1e6 + 0.5);
    power_back_us_ = back > power_back_us_ ? back : power_back_us_;  // overlapping losses merge
  }
  void hang(TimeUs t_us, double hang_s) override {
    hang_until_us_ = t_us + static_cast<TimeUs>(hang_s * 1e6 + 0.5);
  }
  bool powered() const override { return app_.has_value(); }
  std::uint32_t resets() const override { return resets_; }
  std::uint32_t watchdog_resets() const override { return board_.sim_watchdog().watchdog_resets(); }
  std::uint32_t faults_detected() const override {
    return faults_before_ + (app_ ? app_->modes().counters().faults_detected : 0U);
  }
  const fw::AppCounters* app_counters() const override { return app_ ? &app_->counters() : nullptr; }
  drivers::MagCounts mag_counts(int unit) const override {
    return app_ && (unit == 0 || unit == 1) ? app_->detumble().unit_sample(unit) : drivers::MagCounts{};
  }
  modes::RateInput rate() const override {
    if constexpr (std::is_same_v<App, fw::Adcs2App>) return app_ ? app_->rate() : modes::RateInput{};
    return modes::RateInput{};
  }
  void set_bench_rate(const modes::RateInput& w) override {
    bench_rate_ = w;
    if constexpr (std::is_same_v<App, fw::Adcs2App>) {
      if (app_) app_->set_bench_rate(w);
    }
  }
  std::uint32_t boots() const override { return boots_; }
  bool enables_high() const override {
    for (int d = 1; d <= kNumCoils; ++d) {
      if (board_.driver_enable(d).read()) return true;
    }
    return false;
  }

 private:
  void apply_bdot() {
    using Cfg = control::bdot::BdotConfig<typename App::Chain::Scalar>;
    Cfg c = preset_ == BdotPreset::kSeed ? Cfg::seed() : Cfg::designed();
    if (wc_rad_s_ > 0.0) c.wc_rad_s = App::Chain::N::template from<typename Cfg::Real>(wc_rad_s_);
    if (!ok(app_->configure_bdot(c))) throw std::invalid_argument(std::string(name_) + ": B-dot configuration refused");
  }

  void apply_pointing() {
    if constexpr (std::is_same_v<App, fw::Adcs2App>) {
      if (!ok(app_->pointing().configure_lqr(control::pointing::LqrConfig::designed(), lqr_)))
        throw std::invalid_argument(std::string(name_) + ": LQR configuration refused");
      if (kp_ <= 0.0 && kd_ <= 0.0 && !ki_B_) return;
      control::pointing::PointingConfig c = control::pointing::PointingConfig::designed();
      if (kp_ > 0.0) c.kp = static_cast<float>(kp_);
      if (kd_ > 0.0) c.kd = static_cast<float>(kd_);
      if (ki_B_) c.ki_B = ki_B_->cast<float>();
      if (!ok(app_->pointing().configure(c))) throw std::invalid_argument(std::string(name_) + ": pointing gains refused");
    }
  }

  void boot(TimeUs t_us, modes::ResetCause cause) {
    board_.set_time_us(t_us);
    hang_until_us_ = 0;
    hal::Nvm* nvm = opt_.eeprom != nullptr ? opt_.eeprom : &board_.eeprom();
    const fw::ModeHardware mh{nvm, &board_.watchdog(), cause, opt_.start};
    app_.emplace(hw_, mh);
    ++boots_;
    if constexpr (std::is_same_v<App, fw::Adcs2App>) app_->set_bench_rate(bench_rate_);
    app_->set_detumble_enabled(opt_.detumble_enabled);
    if (!ok(app_->init())) throw std::runtime_error(std::string(name_) + ": init failed");
    if (preset_ != BdotPreset::kDesigned || wc_rad_s_ > 0.0) apply_bdot();
    apply_pointing();
    if constexpr (std::is_same_v<App, fw::Adcs2App>) {
      // A refused set-up leaves the estimator unconfigured (telemetry NotConfigured).
      if (est_base_) (void)app_->set_estimation_config(*est_base_, &board_.adc(), true);
    }
    drain();
  }

  /// The MCU stops: outputs to their reset state (enables low, arbitration released).
  void shutdown(TimeUs t_us, const char* why) {
    if (!app_) return;
    drain();
    cycles_before_ += app_->counters().control_cycles;
    faults_before_ += app_->modes().counters().faults_detected;
    off_tm_ = app_->telemetry();
    app_.reset();
    for (int d = 1; d <= kNumCoils; ++d) board_.driver_enable(d).write(false);
    if (board_.board() == 2) board_.arbitration().write(false);
    ++resets_;
    timeline_.push_back({static_cast<double>(t_us) * 1e-6, "off", why});
  }

  void reset_now(TimeUs t_us, modes::ResetCause cause) {
    shutdown(t_us, cause == modes::ResetCause::Watchdog ? "reset: watchdog" : "reset");
    board_.sim_watchdog().note_reset(cause == modes::ResetCause::Watchdog);
    if (!timeline_.empty()) timeline_.back().cause = std::string("reset: ") + reset_name(cause);
    boot(t_us, cause);
  }

  /// Mode-machine transitions from the core's log into the timeline (the log is bounded: the
  /// node drains it after every pass, so nothing is dropped).
  void drain() {
    fw::ModeLogEntry e{};
    while (app_->modes().log().pop(e)) {
      if (e.fdi) {
        fdi_.push_back({static_cast<double>(e.t_ms) * 1e-3, e.fault});
        continue;
      }
      if (e.mode.command || e.mode.from == e.mode.to) continue;
      timeline_.push_back({static_cast<double>(e.mode.t_ms) * 1e-3, lower_name(e.mode.to), modes::to_string(e.mode.cause)});
    }
  }

  const char* name_;
  double power_mW_;
  mutable SimBoard board_;  // inspection of the device models from const queries
  fw::BoardHardware hw_;
  NodeOptions opt_;
  std::optional<App> app_;
  fw::DetumbleTelemetry off_tm_{};
  BdotPreset preset_ = BdotPreset::kDesigned;
  double wc_rad_s_ = 0.0;
  double kp_ = 0.0, kd_ = 0.0;  //!< pointing gain overrides (0: designed)
  std::optional<math::Vec3d> ki_B_;
  bool lqr_ = true;  //!< firmware.pointing_law = "lqr"
  TimeUs power_back_us_ = 0;
  TimeUs hang_until_us_ = 0;
  std::uint32_t cycles_before_ = 0;
  std::uint32_t faults_before_ = 0;
  std::uint32_t resets_ = 0;
  std::uint32_t boots_ = 0;
  modes::RateInput bench_rate_{};
  std::optional<fw::EstimationConfig> est_base_;  //!< set_estimation (ADCS2), lines in est_line*_
  std::string est_line1_, est_line2_;
  std::vector<ModeTransition> timeline_;
  std::vector<FdiRecord> fdi_;
};

template <class App>
std::unique_ptr<FirmwareNode> make(const char* name, double mW, const SimBoardConfig& cfg, SimActuators& act,
                                   const Scenario& s, const NodeOptions& o) {
  auto n = std::make_unique<Node<App>>(name, mW, cfg, act, o);
  n->configure_bdot(s.bdot_preset, s.bdot_wc_rad_s);
  n->configure_pointing(s.pointing_kp, s.pointing_kd, s.pointing_ki_B, s.pointing_law == "lqr");
  return n;
}

}  // namespace

SimBoardConfig board_config(int board, const Scenario& s) {
  SimBoardConfig c = default_board_config(board, splitmix64(s.seed ^ (0x100u * static_cast<unsigned>(board))));
  const SensorErrors& e = s.sensors;
  const math::Mat3d mis =
      math::to_dcm(math::from_rotation_vector<double>(e.mag_misalignment_deg * (M_PI / 180.0)));
  for (MagnetometerParams& m : c.mag) {
    m.dcm_SB = mis * m.dcm_SB;
    m.bias_S = e.mag_bias_nT * 1e-9;
    m.noise_angle_rad = e.mag_noise_deg * (M_PI / 180.0);
    m.noise_sigma_T = e.mag_noise_nT * 1e-9;
  }
  c.gyro.bias_rad_s = e.gyro_bias_deg_s * (M_PI / 180.0);
  c.gyro.white_sigma_rad_s = e.gyro_noise_deg_s * (M_PI / 180.0);
  c.magnet_dipole_B = s.spacecraft.permanent_magnet_B;
  return c;
}

fw::StartMode parse_start_mode(const std::string& s) {
  if (s == "detumble") return fw::StartMode::Detumble;
  if (s == "boot") return fw::StartMode::Boot;
  throw std::invalid_argument("firmware.start_mode: expected \"detumble\" or \"boot\", got \"" + s + "\"");
}

std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s, SimActuators& act,
                                                 const NodeOptions& o) {
  if (board == "adcs1") return make<fw::Adcs1App>("adcs1", s.adcs1_board_mW, board_config(1, s), act, s, o);
  if (board == "adcs2") return make<fw::Adcs2App>("adcs2", s.adcs2_board_mW, board_config(2, s), act, s, o);
  throw std::invalid_argument("unknown board '" + board + "'");
}

std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s, SimActuators& act) {
  NodeOptions o;
  o.detumble_enabled = s.detumble_enabled;
  o.start = parse_start_mode(s.start_mode);
  return make_firmware_node(board, s, act, o);
}

}  // namespace adcs::sim
