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
  core_.set_watchdog(watchdog_);
  return core_.init();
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
  app->gyro_and_diagnostics(now_us, estimator_runs(d, app->modes_.mode()));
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
