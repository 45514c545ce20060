#include "firmware/adcs1/adcs1_app.hpp"

namespace adcs::fw {

Adcs1App::Adcs1App(const BoardHardware& hw, const ModeHardware& mh)
    : clock_(hw.clock),
      arb_(hw.arbitration),
      chain_(hw),
      modes_(modes::Board::Adcs1, mh),
      core_(hw.clock, {"housekeeping", &control_slot, &housekeeping_slot, this}),
      watchdog_(mh.watchdog) {}

Adcs1App::Adcs1App(hal::Clock& clock, const ModeHardware& mh)
    : clock_(clock),
      arb_(null_.arbitration),
      chain_(null_.hardware(clock)),
      modes_(modes::Board::Adcs1, mh),
      core_(clock, {"housekeeping", &control_slot, &housekeeping_slot, this}),
      watchdog_(mh.watchdog) {}

Status Adcs1App::init() {
  const Status s = chain_.init();
  if (!ok(s)) {
    return s;
  }
  (void)modes_.init(clock_.now_us());  // a failed store leaves defaults (init_status())
  core_.set_watchdog(watchdog_);
  return core_.init();
}

void Adcs1App::poll_at(TimeUs now) {
  chain_.service(now, arb_.actuators_free());
  core_.poll_at(now);
}

void Adcs1App::control_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs1App*>(self);
  ++app->core_.counters().control_cycles;
  const ModeDecision d = app->modes_.decide();  // Table 3.11 for the present mode
  if (d.test_drive) app->chain_.set_test_dipole(d.test_m_B);  // TEST sequence step
  else app->chain_.clear_external_dipole();
  app->chain_.set_enabled((d.detumble || d.coil_test || d.test_drive) && app->detumble_permit_);
  if (d.sample_mag) {
    app->chain_.set_unit_mask(d.mag_unit_mask);
    app->chain_.set_driver_mask(d.coil_driver_mask);
    app->chain_.set_probe(d.coil_probe || d.coil_test, d.coil_test);
    app->chain_.control(now_us, app->arb_.actuators_free());
    app->modes_.mag_samples(app->chain_.unit_sample(0), app->chain_.unit_sample(1), app->chain_.lsb_nT());
    drivers::CoilProbe probe{};
    if (app->chain_.take_probe(probe)) app->modes_.coil_probe(probe, app->chain_.lsb_nT());
  } else {
    app->chain_.idle();
  }
  const DetumbleTelemetry& tm = app->chain_.telemetry();
  app->modes_.step(now_us, tm.detumbled && tm.detumbled_valid, modes::RateInput{});  // no rate on ADCS1
}

void Adcs1App::housekeeping_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs1App*>(self);
  ++app->core_.counters().slow_cycles;
  app->chain_.housekeeping(now_us);
  app->modes_.housekeeping(now_us);
}

}  // namespace adcs::fw
