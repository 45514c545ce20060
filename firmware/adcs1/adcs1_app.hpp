// ADCS1 application: low-power detumble-only board (fixed point, Cortex-M0 class).
// Skeleton: the 10 Hz control slot and the 1 Hz housekeeping slot run on the shared
// scheduler; detumbling (issue D) and modes (issue F) plug into them.
#pragma once
#include "firmware/common/board_app.hpp"

namespace adcs::fw {

class Adcs1App {
 public:
  explicit Adcs1App(hal::Clock& clock)
      : core_(clock, {"housekeeping", &control_slot, &housekeeping_slot, this}) {}

  Status init() { return core_.init(); }
  void poll() { core_.poll(); }
  const AppCounters& counters() const { return core_.counters(); }

 private:
  static void control_slot(void* self, TimeUs now_us);
  static void housekeeping_slot(void* self, TimeUs now_us);

  BoardApp core_;
};

}  // namespace adcs::fw
