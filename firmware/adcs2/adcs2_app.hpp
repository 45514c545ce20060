// ADCS2 application: full board (estimation, detumble, pointing; float, Cortex-M4F class).
// Skeleton: the 10 Hz control slot and the 1 Hz estimation slot run on the shared
// scheduler; estimation (B, G), detumble (D), pointing (H) and modes (F) plug into them.
#pragma once
#include "firmware/common/board_app.hpp"

namespace adcs::fw {

class Adcs2App {
 public:
  explicit Adcs2App(hal::Clock& clock)
      : core_(clock, {"estimation", &control_slot, &estimation_slot, this}) {}

  Status init() { return core_.init(); }
  void poll() { core_.poll(); }
  const AppCounters& counters() const { return core_.counters(); }

 private:
  static void control_slot(void* self, TimeUs now_us);
  static void estimation_slot(void* self, TimeUs now_us);

  BoardApp core_;
};

}  // namespace adcs::fw
