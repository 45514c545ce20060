#include "firmware/adcs2/adcs2_app.hpp"

namespace adcs::fw {

void Adcs2App::control_slot(void* self, TimeUs /*now_us*/) {
  ++static_cast<Adcs2App*>(self)->core_.counters().control_cycles;
}

void Adcs2App::estimation_slot(void* self, TimeUs /*now_us*/) {
  ++static_cast<Adcs2App*>(self)->core_.counters().slow_cycles;
}

}  // namespace adcs::fw
