// Scenario [[faults]] injection (docs/SCENARIOS.md "Faults"): applied by the runner at t_s on
// the firmware nodes and their device models.
//
//   kind          target                       value
//   reset         "adcs1" | "adcs2" | "" (all)  -            MCU reset (cause External)
//   brownout      board(s)                     off time [s] power cycle (cause Brownout); 0: 1 s
//   hang          board(s)                     [s]          firmware stops (watchdog resets it)
//   mag_dropout   "[board.]mag0|mag1|mag"      [s]          magnetometer NACKs everything
//   mag_fail      same                         -            dropout for the rest of the run
//   mag_stuck     same                         [s], 0: rest output frozen at the present field
//   coil_open     "driver1".."driver9" or      [s], 0: rest open circuit (no current, no field)
//                 "coil.x|y|z.air_a|air_b|iron"
//   coil_short    same                         [s], 0: rest short across the winding (no field;
//                                                            the driver current flows, CoilState)
//   gyro_stuck    "[adcs2.]gyro.x|y|z|gyro"     [s], 0: rest output voltage frozen at its present value
//                                                            (the ADC still adds its 1-count noise)
//   gyro_dead     same                         [s], 0: rest ADC channel read fails (bus / dead sensor)
//   gyro_noisy    same                         noise σ [°/s] added white noise for the rest of the run
// Gyro faults hit ADCS2 (the only board with gyros, sim_board.hpp kAdcGyro); "gyro" = all axes.
// "mag" means both units; without "board." the fault hits that unit on every board. The coils
// are shared by both boards: a coil fault is injected once whatever the boards.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/core/stamped.hpp"
#include "host_sim/devices/magnetometer_model.hpp"
#include "host_sim/runner/firmware_node.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

class FaultInjector {
 public:
  /// Checks every entry (kind, target, value); throws std::invalid_argument naming the entry.
  FaultInjector(const std::vector<Fault>& faults, const std::vector<std::string>& boards);

  /// Applies the faults due at or before t_us, and ends the transient ones that expired.
  void apply(TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes);
  std::size_t injected() const { return injected_; }

 private:
  struct Entry {
    TimeUs t_us = 0;
    std::string kind;
    std::string board;   // "" = all
    int unit = -1;       // -1 = both (mag faults); coil index 0..8 (coil faults)
    double value = 0.0;
    bool done = false;
  };
  struct Pending {       // end of a transient magnetometer fault
    TimeUs t_end_us = 0;
    std::size_t node = 0;
    int unit = 0;
    bool stuck = false;
    int coil = -1;       // >= 0: end of a coil fault
    int gyro_axis = -1;  // >= 0: end of a gyro fault (restore the saved ADC source)
    SimAdc::Source saved_source{};
    MagnetometerParams saved{};
  };
  void start(const Entry& e, TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes);
  void start_coil(const Entry& e, TimeUs t_us, std::vector<std::unique_ptr<FirmwareNode>>& nodes);
  void start_gyro(const Entry& e, TimeUs t_us, std::size_t n, FirmwareNode& node, int axis);
  void start_mag(const Entry& e, TimeUs t_us, std::size_t n, FirmwareNode& node, int unit);

  std::vector<Entry> entries_;
  std::vector<Pending> pending_;
  std::size_t injected_ = 0;
};

}  // namespace adcs::sim
