// Mode core: see mode_core.hpp (seed 001 §3.6.1, Table 3.11, §6.7, §6.8, App. H.1.1).
#include "firmware/common/mode_core.hpp"

#include "drivers/magnetometer/mag_units.hpp"

namespace adcs::fw {

RamNvm::RamNvm() {
  for (std::uint8_t& b : mem_) b = 0xFF;  // erased, like a blank EEPROM
}

Status RamNvm::read(std::size_t offset, std::uint8_t* data, std::size_t len) {
  if (offset > sizeof mem_ || len > sizeof mem_ - offset) return Status::OutOfRange;
  for (std::size_t i = 0; i < len; ++i) data[i] = mem_[offset + i];
  return Status::Ok;
}

Status RamNvm::write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) {
  if (offset > sizeof mem_ || len > sizeof mem_ - offset) return Status::OutOfRange;
  if (len > 0 && offset / kPageSize != (offset + len - 1) / kPageSize) return Status::InvalidArgument;
  for (std::size_t i = 0; i < len; ++i) mem_[offset + i] = data[i];
  return Status::Ok;
}

ModeCore::ModeCore(modes::Board board, const ModeHardware& mh)
    : board_(board),
      start_(mh.start),
      reset_cause_(mh.reset_cause),
      store_(mh.nvm != nullptr ? *mh.nvm : static_cast<hal::Nvm&>(ram_), modes::adcs_record_specs(),
             board == modes::Board::Adcs1 ? modes::kRecTle : modes::kRecCount),  // no TLE on ADCS1
      machine_(modes::ModeConfig{}),
      sup_(modes::SupervisorConfig{}) {}

modes::SupervisorConfig ModeCore::supervisor_config() const {
  modes::SupervisorConfig c{};
  c.board = board_;
  c.magnetorquer_set = cfg_.magnetorquer_set;
  c.drivers_enabled = cfg_.drivers_enabled;
  c.mag.noise_d2_limit = modes::kMagNoiseD2Limit_nT2;
  if (board_ == modes::Board::Adcs2) c.gyro = modes::kAdcs2GyroHealth;
  return c;
}

Status ModeCore::init(TimeUs now_us) {
  Status s = store_.init();
  std::uint8_t buf[modes::kConfigSize] = {};
  if (ok(store_.read(modes::kRecConfig, buf, modes::kConfigSize))) {
    const modes::ConfigParams p = modes::decode_config(buf);
    if (ok(modes::validate(p))) cfg_ = p;
  }
  modes::ModeConfig mc{};
  mc.board = board_;
  mc = modes::to_mode_config(cfg_, mc);
  if (!ok(modes::validate(mc))) {
    mc = modes::ModeConfig{};
    mc.board = board_;
  }
  modes::ModePersist boot{};
  std::uint8_t b[modes::kBootSize] = {};
  if (ok(store_.read(modes::kRecBoot, b, modes::kBootSize))) boot = modes::decode_boot(b);
  // docs/MODES.md: a lost boot record prefers detumbling to another 35-minute wait.
  if (store_.state(modes::kRecBoot) == modes::RecordState::DefaultsLoaded) boot.detumble_started = 1;
  if (start_ == StartMode::Detumble) {
    mc.diagnostics_enabled = false;  // bench start: straight into DETUMBLE
    boot.detumble_started = 1;
  }
  machine_.configure(mc);  // in place: no 400-byte temporary on the M0's 2 KB stack
  reset_supervisor();
  machine_.power_on(ms(now_us), reset_cause_, boot);
  last_mode_ = modes::Mode::Off;
  drain(ms(now_us));
  write_persist();
  init_status_ = s;
  return s;
}

ModeDecision ModeCore::decide() const {
  ModeDecision d{};
  const modes::StateActivities a = machine_.activities();
  d.sample_mag = (a.sensors & modes::kSensMagnetometer) != 0;
  d.estimate = a.estimator == modes::Estimator::Attitude;
  d.controller = a.controller;
  d.actuators_allowed = machine_.actuators_allowed();
  d.detumble = a.controller == modes::Controller::Simple && d.actuators_allowed;
  if (start_ == StartMode::Boot) {
    const int m = sup_.active_mag();
    // The working unit first; the other stays in the vote only while it is healthy too.
    std::uint8_t mask = 0;
    for (int u = 0; u < modes::kMagUnits; ++u) {
      if (sup_.mag_fault(u) == modes::SensorFault::None) mask = static_cast<std::uint8_t>(mask | (1U << u));
    }
    d.mag_unit_mask = m < 0 ? 0 : mask;
  }
  d.coil_driver_mask = sup_.driver_mask();
  d.coil_probe = start_ == StartMode::Boot && d.detumble && machine_.mode() == modes::Mode::Detumble;
  d.coil_test = start_ == StartMode::Boot && machine_.mode() == modes::Mode::Diagnostics && d.actuators_allowed;
  d.low_power = machine_.low_power();
  if (a.controller == modes::Controller::Manual && d.actuators_allowed) test_step(d);
  return d;
}

// The step of the TEST sequence for this period: steps run back to back from TEST entry, a
// step of duration 0 (or the end of the 8) ends the sequence (Table H.1 ADCS2_TEST_SEQ).
void ModeCore::test_step(ModeDecision& d) const {
  const std::uint64_t t_ms = std::uint64_t{test_periods_} * kControlPeriodMs;
  std::uint64_t end_ms = 0;
  for (const modes::TestStep& s : test_seq_.steps) {
    if (s.duration_s == 0) return;
    end_ms += std::uint64_t{s.duration_s} * 1000U;
    if (t_ms < end_ms) {
      d.test_drive = true;
      for (int i = 0; i < 3; ++i) d.test_m_B[i] = s.m_B[i];
      return;
    }
  }
}

void ModeCore::mag_samples(const drivers::MagCounts& a, const drivers::MagCounts& b, std::int32_t lsb_nT) {
  if (!fed_since_entry_) {
    fed_since_entry_ = true;  // first period after sampling (re)started: nothing was requested
    return;
  }
  const drivers::MagCounts* u[modes::kMagUnits] = {&a, &b};
  for (int i = 0; i < modes::kMagUnits; ++i) {
    std::int32_t nT[3];
    for (int k = 0; k < 3; ++k) nT[k] = drivers::counts_to_nT(u[i]->b_B[k], lsb_nT);
    sup_.mag_sample(i, u[i]->valid, nT);
  }
  if (machine_.mode() == modes::Mode::Diagnostics) ++diag_periods_;
}

void ModeCore::coil_probe(const drivers::CoilProbe& p, std::int32_t lsb_nT) {
  if (p.driver < 1 || p.driver > modes::kDrivers) return;
  modes::CoilTrial t{};
  std::int32_t* exp[modes::kMagUnits] = {t.expected_dB, t.expected2_dB};
  std::int32_t* meas[modes::kMagUnits] = {t.measured_dB, t.measured2_dB};
  int n = 0;
  const int board = board_ == modes::Board::Adcs1 ? 1 : 2;
  for (int u = 0; u < modes::kMagUnits; ++u) {
    if (!p.unit_valid[u] || sup_.mag_fault(u) != modes::SensorFault::None) continue;
    drivers::expected_coil_field_nT(board, u, p.driver, p.voltage_mV, exp[n]);
    for (int i = 0; i < 3; ++i) meas[n][i] = p.dB_counts[u][i] * lsb_nT;
    ++n;
  }
  if (n == 0) return;
  if (machine_.mode() == modes::Mode::Diagnostics) diag_coil_check(p.driver - 1, t);
  else sup_.coil_trial(p.driver - 1, t);
}

void ModeCore::diag_coil_check(int driver, const modes::CoilTrial& t) {
  std::int64_t e2 = 0, dot = 0;
  for (int i = 0; i < 3; ++i) {
    e2 += std::int64_t{t.expected_dB[i]} * t.expected_dB[i] + std::int64_t{t.expected2_dB[i]} * t.expected2_dB[i];
    dot += std::int64_t{t.measured_dB[i]} * t.expected_dB[i] + std::int64_t{t.measured2_dB[i]} * t.expected2_dB[i];
  }
  const auto bit = static_cast<std::uint16_t>(1U << driver);
  if (diag_probes_ < 0xFF) ++diag_probes_;
  if (e2 == 0 || ((diag_pass_ | diag_fail_) & bit) != 0) return;
  if (dot * 100 >= e2 * kDiagRatioMinPct && dot * 100 <= e2 * kDiagRatioMaxPct) {
    diag_pass_ = static_cast<std::uint16_t>(diag_pass_ | bit);
  } else if (++diag_fails_[driver] >= kDiagCoilFails) {
    diag_fail_ = static_cast<std::uint16_t>(diag_fail_ | bit);
    sup_.latch_coil(driver, modes::CoilFault::NoField);
  }
}

void ModeCore::sensor_diag(const SensorDiagResult& r) {
  if (machine_.mode() != modes::Mode::Diagnostics) return;
  sensor_diag_ = r;
  for (int a = 0; a < 3; ++a) sup_.latch_gyro(static_cast<std::uint8_t>(1U << a), r.gyro_fault[a]);
}

modes::DiagResult ModeCore::diagnostics_verdict() {
  if (diag_periods_ < kDiagSamples) return modes::DiagResult::Pending;
  const bool coils_done = (diag_pass_ | diag_fail_) == 0x01FF;  // all nine drivers checked
  // The coil check is waited for (up to kDiagMaxSamples) only while probes arrive: a board whose
  // coils are held by the other one (arbitration) or without a chain does not wait.
  if (diag_probes_ > 0 && !coils_done && diag_periods_ < kDiagMaxSamples) return modes::DiagResult::Pending;
  const std::uint8_t f = sup_.faults();
  if ((f & (modes::kFaultNoMagnetometer | modes::kFaultNoActuators)) != 0) return modes::DiagResult::FailNoWorkingSet;
  for (int u = 0; u < modes::kMagUnits; ++u) {
    if (sup_.mag_fault(u) != modes::SensorFault::None) return modes::DiagResult::Recovered;
  }
  if (diag_fail_ != 0) return modes::DiagResult::Recovered;
  if ((sensor_diag_.gyro & static_cast<std::uint16_t>(~kDiagGyroRan)) != 0 ||
      (sensor_diag_.sun & ~static_cast<std::uint32_t>(kDiagSunRan)) != 0) {
    return modes::DiagResult::Recovered;
  }
  return modes::DiagResult::Pass;
}

void ModeCore::step(TimeUs now_us, bool detumble_done, modes::RateInput rate) {
  const std::uint64_t t = ms(now_us);
  modes::StepInput in{};
  in.t_ms = t;
  in.rate = rate;
  in.detumble_done = detumble_done;
  in.diag = machine_.mode() == modes::Mode::Diagnostics ? diagnostics_verdict() : modes::DiagResult::Pending;
  in.faults = start_ == StartMode::Boot ? sup_.faults() : 0;
  if (sup_.drivers_enabled() != cfg_.drivers_enabled) sup_.set_drivers_enabled(cfg_.drivers_enabled);
  if (machine_.mode() == modes::Mode::Test && test_periods_ < 0xFFFFFFFFU) ++test_periods_;
  if (in.diag != modes::DiagResult::Pending) {
    report_.t_s = static_cast<std::uint32_t>(t / 1000U);
    report_.result = static_cast<std::uint8_t>(in.diag);
    report_.mag = static_cast<std::uint8_t>(static_cast<unsigned>(sup_.mag_fault(0)) |
                                            (static_cast<unsigned>(sup_.mag_fault(1)) << 4U));
    report_.coil_pass = diag_pass_;
    report_.coil_fail = diag_fail_;
    report_.gyro = sensor_diag_.gyro;
    report_.sun = sensor_diag_.sun;
  }
  machine_.step(in);
  maybe_retry(t);
  drain(t);
  write_persist();
}

void ModeCore::reset_supervisor() {
  sup_.reset(supervisor_config());
  for (int d = 0; d < modes::kDrivers; ++d) {
    if (((override_on_ >> d) & 1U) != 0) sup_.ground_enable(d);
    if (((override_off_ >> d) & 1U) != 0) sup_.ground_disable(d);
  }
  modes::FdiEvent e{};
  while (sup_.events().pop(e)) {
  }  // re-applied overrides were logged when commanded
}

void ModeCore::driver_override(std::uint8_t driver, bool enabled) {
  if (driver < 1 || driver > modes::kDrivers) return;
  const auto bit = static_cast<std::uint16_t>(1U << (driver - 1U));
  override_on_ = static_cast<std::uint16_t>(enabled ? (override_on_ | bit) : (override_on_ & ~bit));
  override_off_ = static_cast<std::uint16_t>(enabled ? (override_off_ & ~bit) : (override_off_ | bit));
  if (enabled) sup_.ground_enable(driver - 1);
  else sup_.ground_disable(driver - 1);
}

void ModeCore::maybe_retry(std::uint64_t t_ms) {
  if (start_ != StartMode::Boot || machine_.mode() != modes::Mode::Idle || !machine_.actuators_prohibited() ||
      machine_.storm_hold() || !machine_.detumble_due(t_ms) || retries_ >= kDiagRetries) {
    return;
  }
  if (retries_ > 0 && t_ms - last_retry_ms_ < kDiagRetryGapMs) return;
  if (machine_.retry_diagnostics(t_ms)) {
    ++retries_;
    ++counters_.diag_retries;
    last_retry_ms_ = t_ms;
  }
}

void ModeCore::drain(std::uint64_t t_ms) {
  const modes::Mode now = machine_.mode();
  if (now != last_mode_ && now == modes::Mode::Diagnostics) {
    // A fresh check: the monitors start from no fault (a reset gives the same).
    modes::FdiEvent e{};
    while (sup_.events().pop(e)) {
      ModeLogEntry l{};
      l.t_ms = t_ms;
      l.fdi = true;
      l.fault = e;
      log_.push(l);
    }
    reset_supervisor();
    diag_periods_ = 0;
    diag_pass_ = 0;
    diag_fail_ = 0;
    diag_probes_ = 0;
    sensor_diag_ = SensorDiagResult{};
    for (std::uint8_t& f : diag_fails_) f = 0;
    fed_since_entry_ = false;
  }
  if (now != last_mode_ && !machine_.activities().sensors) fed_since_entry_ = false;
  if (now != last_mode_ && now == modes::Mode::Test) {
    // TEST entry: the sequence as last written by telecommand (AppTcTarget persists it).
    std::uint8_t b[modes::kTestSeqSize] = {};
    test_seq_ = ok(store_.read(modes::kRecTestSeq, b, modes::kTestSeqSize)) ? modes::decode_test_seq(b)
                                                                           : modes::TestSequence{};
    test_periods_ = 0;
  }
  last_mode_ = now;

  modes::Event ev{};
  while (machine_.events().pop(ev)) {
    if (ev.from != ev.to) ++counters_.transitions;
    if (ev.command && ev.reject != modes::Reject::None) ++counters_.commands_rejected;
    ModeLogEntry l{};
    l.t_ms = ev.t_ms;
    l.mode = ev;
    log_.push(l);
  }
  modes::FdiEvent f{};
  while (sup_.events().pop(f)) {
    if ((f.kind == modes::FdiEventKind::MagFault || f.kind == modes::FdiEventKind::GyroFault ||
         f.kind == modes::FdiEventKind::CoilFault) && f.detail != 0) {
      ++counters_.faults_detected;
    }
    if (f.kind == modes::FdiEventKind::MagSwitched) ++counters_.mag_switches;
    ModeLogEntry l{};
    l.t_ms = t_ms;
    l.fdi = true;
    l.fault = f;
    log_.push(l);
  }
  modes::StoreEvent se{};
  while (store_.events().pop(se)) ++counters_.store_events;
}

void ModeCore::write_persist() {
  if (!machine_.persist_due()) return;
  std::uint8_t b[modes::kBootSize];
  modes::encode(machine_.persist(), b);
  if (ok(store_.write(modes::kRecBoot, b, modes::kBootSize))) {
    machine_.persist_written();
    ++counters_.persist_writes;
  } else {
    ++counters_.persist_failures;  // retried at the next step
  }
}

void ModeCore::housekeeping(TimeUs now_us) {
  (void)store_.scrub_step();  // failures are store events, counted by drain()
  drain(ms(now_us));
}

modes::CommandResult ModeCore::request(TimeUs now_us, modes::Mode target) {
  const modes::CommandResult r = machine_.request(ms(now_us), target);
  if (r.accepted) retries_ = 0;
  drain(ms(now_us));
  write_persist();
  return r;
}

modes::CommandResult ModeCore::request_diagnostics(TimeUs now_us) {
  const modes::CommandResult r = machine_.request_diagnostics(ms(now_us));
  drain(ms(now_us));
  return r;
}

Status ModeCore::apply_config(const modes::ConfigParams& c) {
  if (!ok(modes::validate(c))) return Status::InvalidArgument;
  modes::ModeConfig mc = modes::to_mode_config(c, machine_.config());
  if (start_ == StartMode::Detumble) mc.diagnostics_enabled = false;  // as init() does
  if (!ok(modes::validate(mc))) return Status::InvalidArgument;
  cfg_ = c;  // drivers_enabled reaches the supervisor at the next step()
  machine_.configure(mc);
  return Status::Ok;
}

Status ModeCore::prepare_commanded_reset(TimeUs now_us) {
  machine_.prepare_commanded_reset(ms(now_us));
  const std::uint32_t failures = counters_.persist_failures;
  write_persist();
  return counters_.persist_failures == failures && !machine_.persist_due() ? Status::Ok : Status::Fault;
}

modes::CommandResult ModeCore::request_clear_prohibition(TimeUs now_us) {
  const modes::CommandResult r = machine_.request_clear_prohibition(ms(now_us));
  drain(ms(now_us));
  return r;
}

}  // namespace adcs::fw
