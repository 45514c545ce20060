#include "firmware/adcs1/adcs1_app.hpp"

namespace adcs::fw {

Adcs1App::Adcs1App(const BoardHardware& hw)
    : clock_(hw.clock), arb_(hw.arbitration), chain_(hw), core_(hw.clock, {"housekeeping", &control_slot, &housekeeping_slot, this}) {
  chain_.set_enabled(true);
}

Adcs1App::Adcs1App(hal::Clock& clock)
    : clock_(clock),
      arb_(null_.arbitration),
      chain_(null_.hardware(clock)),
      core_(clock, {"housekeeping", &control_slot, &housekeeping_slot, this}) {
  chain_.set_enabled(true);
}

Status Adcs1App::init() {
  const Status s = chain_.init();
  if (!ok(s)) {
    return s;
  }
  return core_.init();
}

void Adcs1App::poll_at(TimeUs now) {
  chain_.service(now, arb_.actuators_free());
  core_.poll_at(now);
}

void Adcs1App::control_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs1App*>(self);
  ++app->core_.counters().control_cycles;
  app->chain_.control(now_us, app->arb_.actuators_free());
}

void Adcs1App::housekeeping_slot(void* self, TimeUs now_us) {
  auto* app = static_cast<Adcs1App*>(self);
  ++app->core_.counters().slow_cycles;
  app->chain_.housekeeping(now_us);
}

}  // namespace adcs::fw
