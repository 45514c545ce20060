#include "firmware/adcs2/adcs2_app.hpp"

namespace adcs::fw {
namespace {

/// Table 3.11 gating of the ADCS2 estimator, plus DETUMBLE (rate for the omega_hys1 guard).
bool estimator_runs(const ModeDecision& d, modes::Mode m) { return d.estimate || m == modes::Mode::Detumble; }

/// POINTING drives the coils (controller Advanced, actuators allowed).
bool pointing_drives(const ModeDecision& d) { return d.controller == modes::Controller::Advanced && d.actuators_allowed; }

control::bdot::Vec3T<float> to_vec3t(const math::Vec3f& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

Adcs2App::Adcs2App(const BoardHardware& hw, const ModeHardware& mh)
    : clock_(hw.clock),
      arb_(hw.arbitration),
      chain_(hw),
      modes_(modes::Board::Adcs2, mh),
      core_(hw.clock, {"estimation", &control_slot, &estimation_slot, this}),
      watchdog_(mh.watchdog) {}

Adcs2App::Adcs2App(hal::Clock& clock, const ModeHardware& mh)
    : clock_(clock),
      arb_(null_.arbitration),
      chain_(null_.hardware(clock)),
      modes_(modes::Board::Adcs2, mh),
      core_(clock, {"estimation", &control_slot, &estimation_slot, this}),
      watchdog_(mh.watchdog) {}

Status Adcs2App::init() {
  arb_.release();
  const Status s = chain_.init();
  if (!ok(s)) {
    return s;
  }
  (void)modes_.init(clock_.now_us());  // a failed store leaves defaults (init_status())
  load_stored_tle();
  core_.set_watchdog(watchdog_);
  return core_.init();
}

// After a successful parse: both lines hold at least their 69 columns.
void Adcs2App::copy_tle(const char* line1, const char* line2) {
  for (std::size_t k = 0; k < modes::kTleLineChars; ++k) {
    tle_[0][k] = line1[k];
    tle_[1][k] = line2[k];
  }
  tle_[0][modes::kTleLineChars] = '\0';
  tle_[1][modes::kTleLineChars] = '\0';
  tle_ok_ = true;
}

// The ADCS_TLE record (three copies): a stored orbit survives the reset.
void Adcs2App::load_stored_tle() {
  modes::TleRecord r;
  if (modes_.store().read(modes::kRecTle, r.lines, sizeof r.lines) != Status::Ok || !r.present()) return;
  char l1[modes::kTleLineChars + 1]{};
  char l2[modes::kTleLineChars + 1]{};
  for (std::size_t k = 0; k < modes::kTleLineChars; ++k) {
    l1[k] = static_cast<char>(r.lines[k]);
    l2[k] = static_cast<char>(r.lines[modes::kTleLineChars + k]);
  }
  if (!ok(est_.set_tle(l1, l2))) return;  // parse + SGP4 check (CRC-valid, so only a layout change)
  copy_tle(l1, l2);
  tle_stored_ = true;
}

Status Adcs2App::apply_estimation() {
  if (!est_base_set_ || !est_time_ || !tle_ok_) return Status::NotReady;
  EstimationConfig c = est_base_;
  c.tle_line1 = tle_[0];
  c.tle_line2 = tle_[1];
  return est_.configure(c, est_adc_);
}

Status Adcs2App::set_estimation_config(const EstimationConfig& base, hal::Adc* adc, bool has_time) {
  const est::JulianDate synced = est_base_.utc_at_t0;  // a TIME_SYNC of this boot stays
  const TimeUs synced_at = est_base_.t0_us;
  est_base_ = base;
  est_base_.tle_line1 = nullptr;
  est_base_.tle_line2 = nullptr;
  if (!has_time) {
    est_base_.utc_at_t0 = synced;
    est_base_.t0_us = synced_at;
  }
  est_adc_ = adc;
  est_base_set_ = true;
  est_time_ = est_time_ || has_time;
  if (!tle_stored_ && base.tle_line1 != nullptr && base.tle_line2 != nullptr) {
    if (!ok(est_.set_tle(base.tle_line1, base.tle_line2))) return Status::InvalidArgument;
    copy_tle(base.tle_line1, base.tle_line2);
  }
  const Status s = apply_estimation();
  return s == Status::NotReady ? Status::Ok : s;  // waits for its orbit / time
}

Status Adcs2Orbit::install_tle(const est::Tle& /*tle*/, const char* line1, const char* line2) {
  return app_.install_tle(line1, line2);
}

void Adcs2Orbit::set_utc(std::uint64_t unix_ms, TimeUs at_us) { app_.set_utc(unix_ms, at_us); }

OrbitInputs& Adcs2App::orbit_inputs() { return orbit_; }

Status Adcs2App::install_tle(const char* line1, const char* line2) {
  const Status s = est_.set_tle(line1, line2);  // keeps the filter when running
  if (!ok(s)) return s;
  copy_tle(line1, line2);
  tle_stored_ = true;  // the telecommand target persists it next
  if (!est_.configured()) {
    const Status a = apply_estimation();
    if (a != Status::NotReady) return a;
  }
  return Status::Ok;
}

// TIME_SYNC: board time 0 is UTC(at_us) - at_us; the Julian date of unix_ms (1970-01-01T00:00Z
// = JD 2440587.5) at board time at_us.
void Adcs2App::set_utc(std::uint64_t unix_ms, TimeUs at_us) {
  est::JulianDate jd;
  const std::uint64_t days = unix_ms / 86400000U;
  jd.day = 2440587.5 + static_cast<double>(days);
  jd.frac = static_cast<double>(unix_ms % 86400000U) / 86400000.0;
  est_base_.utc_at_t0 = jd;
  est_base_.t0_us = at_us;
  est_time_ = true;
  if (est_.configured()) {
    est_.set_time_reference(jd, at_us);
  } else {
    (void)apply_estimation();  // NotReady until an orbit is known
  }
}

void Adcs2App::set_detumble_enabled(bool on) {
  detumble_permit_ = on;
  // Lowered at the next control slot, after the coils are off (see control_slot).
}

void Adcs2App::poll_at(TimeUs now) {
  chain_.service(now, true);
  core_.poll_at(now);
}

void Adcs2App::control_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs2App*>(self);
  ++app->core_.counters().control_cycles;
  const ModeDecision d = app->modes_.decide();  // Table 3.11 for the present mode
  const bool estimating = estimator_runs(d, app->modes_.mode());  // the mode changes only in modes_.step below
  app->gyro_and_diagnostics(now_us, estimating);
  const bool point = pointing_drives(d);
  if (point) {
    const auto& m = app->point_.dipole();  // zero while the pointing task has no valid command
    app->chain_.set_external_dipole(to_vec3t(m.valid ? m.value : math::Vec3f(math::Vec3f::Zero())));
  } else if (d.test_drive) {
    app->chain_.set_test_dipole(d.test_m_B);  // TEST sequence step
  } else {
    app->chain_.clear_external_dipole();
  }
  app->chain_.set_enabled((d.detumble || d.coil_test || point || d.test_drive) && app->detumble_permit_);
  // Raise the line one period before driving: ADCS1 reads it at its next control slot, so
  // the two boards never command the coils in the same period (§3.5.2, issue F acceptance).
  const bool held_before = app->arb_.held();
  if (app->chain_.enabled()) {
    app->arb_.claim();  // before the first coil write of the period
  }
  if (d.sample_mag) {
    app->chain_.set_unit_mask(d.mag_unit_mask);
    app->chain_.set_driver_mask(d.coil_driver_mask);
    app->chain_.set_probe(d.coil_probe || d.coil_test, d.coil_test);
    app->chain_.control(now_us, held_before);
    app->modes_.mag_samples(app->chain_.unit_sample(0), app->chain_.unit_sample(1), app->chain_.lsb_nT());
    drivers::CoilProbe probe{};
    if (app->chain_.take_probe(probe)) app->modes_.coil_probe(probe, app->chain_.lsb_nT());
  } else {
    app->chain_.idle();
  }
  if (!app->chain_.enabled() && app->arb_.held()) {
    app->arb_.release();  // coils were just switched off by the zero-mask apply
  }
  const DetumbleTelemetry& tm = app->chain_.telemetry();
  if (estimating) app->est_.sample_dipole(tm);  // actuation into the UKF (issue H)
  app->modes_.step(now_us, tm.detumbled && tm.detumbled_valid, app->rate());
}

// 10 Hz gyro into the 1 Hz estimation (issue G) and the gyro FDI; in DIAGNOSTICS the gyro and
// the sun panels into the sensor checks (issue F, sensor_diag.hpp), whose verdict reaches the
// mode core after ModeCore::kDiagSamples periods. A gyro axis latched by the FDI takes the gyro
// out of the filter (EstimationTask::set_gyro_usable: UKF on its dynamics model).
void Adcs2App::gyro_and_diagnostics(TimeUs now_us, bool estimating) {
  const bool diag = modes_.mode() == modes::Mode::Diagnostics;
  if (!diag) {
    diag_sent_ = false;
    if (diag_.gyro_samples() != 0 || diag_.sun_samples() != 0) diag_.start();  // a run cut short
  }
  if (!est_.configured() || (!estimating && !diag)) return;  // no gyro sampled (Table 3.11)
  if (estimating) est_.sample_gyro(now_us);
  else est_.read_gyro(now_us);
  const Stamped<drivers::GyroSample>& g = est_.last_gyro();
  modes::GyroReading r{};
  r.read_ok = g.value.axis_read;
  r.saturated = g.value.axis_saturated;
  for (int a = 0; a < 3; ++a) {
    r.counts[a] = g.value.counts[a];
    r.w_mdps[a] = std::int32_t(g.value.omega_B[a] * 57295.78f);  // [rad/s] -> [mdeg/s]
  }
  modes_.gyro_sample(r);
  if (diag && !diag_sent_) {
    diag_.gyro(g);
    diag_.sun(est_.read_sun_panels(now_us));
    if (diag_.gyro_samples() >= int(ModeCore::kDiagSamples)) {
      modes_.sensor_diag(diag_.result());
      diag_.start();
      diag_sent_ = true;
    }
  }
  est_.set_gyro_usable(modes_.supervisor().gyro_failed() == 0);
}

void Adcs2App::estimation_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs2App*>(self);
  ++app->core_.counters().slow_cycles;
  app->chain_.housekeeping(now_us);
  const ModeDecision d = app->modes_.decide();
  const bool run = estimator_runs(d, app->modes_.mode());
  const bool nadir = pointing_drives(d) && app->point_.nadir_law();  // the previous step's law
  app->est_.set_rate_noise(!nadir                      ? RateNoise::Default
                           : app->point_.nadir_held() ? RateNoise::NadirHold
                                                      : RateNoise::NadirCapture);
  if (run) app->est_.step(now_us, app->chain_.telemetry());  // issue G: SGP4/IGRF/Sun + Wahba/UKF
  if (app->est_.configured()) {
    const auto& e = app->est_.output();
    app->rate_.valid = run && e.valid;
    app->rate_.omega_mdps = app->rate_.valid ? std::int32_t(e.value.omega_BN_B.norm() * 57295.78f) : 0;
  }
  app->point_.step(now_us, pointing_drives(d) && run, app->modes_.config(), app->est_, app->chain_.telemetry());
  app->modes_.housekeeping(now_us);
}

}  // namespace adcs::fw
