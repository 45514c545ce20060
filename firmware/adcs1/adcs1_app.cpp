#include "firmware/adcs1/adcs1_app.hpp"

namespace adcs::fw {

void Adcs1App::control_slot(void* self, TimeUs /*now_us*/) {
  ++static_cast<Adcs1App*>(self)->core_.counters().control_cycles;
}

void Adcs1App::housekeeping_slot(void* self, TimeUs /*now_us*/) {
  ++static_cast<Adcs1App*>(self)->core_.counters().slow_cycles;
}

}  // namespace adcs::fw
