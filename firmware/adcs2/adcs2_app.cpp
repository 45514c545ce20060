#include "firmware/adcs2/adcs2_app.hpp"

namespace adcs::fw {

Adcs2App::Adcs2App(const BoardHardware& hw)
    : clock_(hw.clock), arb_(hw.arbitration), chain_(hw), core_(hw.clock, {"estimation", &control_slot, &estimation_slot, this}) {
  chain_.set_enabled(true);
}

Adcs2App::Adcs2App(hal::Clock& clock)
    : clock_(clock),
      arb_(null_.arbitration),
      chain_(null_.hardware(clock)),
      core_(clock, {"estimation", &control_slot, &estimation_slot, this}) {
  chain_.set_enabled(true);
}

Status Adcs2App::init() {
  arb_.release();
  const Status s = chain_.init();
  if (!ok(s)) {
    return s;
  }
  return core_.init();
}

void Adcs2App::set_detumble_enabled(bool on) {
  chain_.set_enabled(on);
  // Lowered at the next control slot, after the coils are off (see control_slot).
}

void Adcs2App::poll_at(TimeUs now) {
  chain_.service(now, true);
  core_.poll_at(now);
}

void Adcs2App::control_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs2App*>(self);
  ++app->core_.counters().control_cycles;
  app->est_.sample_gyro(now_us);  // 10 Hz gyro into the 1 Hz estimation (issue G)
  if (app->chain_.enabled()) {
    app->arb_.claim();  // before the first coil write of the period
  }
  app->chain_.control(now_us, true);
  if (!app->chain_.enabled() && app->arb_.held()) {
    app->arb_.release();  // coils were just switched off by the zero-mask apply
  }
}

void Adcs2App::estimation_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs2App*>(self);
  ++app->core_.counters().slow_cycles;
  app->chain_.housekeeping(now_us);
  app->est_.step(now_us, app->chain_.telemetry());  // issue G: SGP4/IGRF/Sun + Wahba/UKF
}

}  // namespace adcs::fw
