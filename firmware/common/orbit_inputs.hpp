// Where the orbit and the clock of the attitude estimation come from: the telecommand target
// (firmware/common/app_tc_target.hpp) hands ADCS_TLE and TIME_SYNC to it. ADCS2's application
// implements it over its EstimationTask (firmware/adcs2/adcs2_app.hpp); ADCS1 has none.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "common/core/stamped.hpp"
#include "estimation/sgp4/tle.hpp"

namespace adcs::fw {

class OrbitInputs {
 public:
  /// A strictly parsed TLE (the two 69-character lines are NUL-terminated): replaces the
  /// one in use. Non-Ok: refused (the estimation keeps the previous one).
  [[nodiscard]] virtual Status install_tle(const est::Tle& tle, const char* line1, const char* line2) = 0;
  /// UTC [ms since 1970] at board time at_us (TIME_SYNC).
  virtual void set_utc(std::uint64_t unix_ms, TimeUs at_us) = 0;

 protected:
  ~OrbitInputs() = default;
};

}  // namespace adcs::fw
