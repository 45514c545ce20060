// Two element sets of one satellite for the ADCS_TLE tests (parameter store, application,
// ground): A = the scenarios' orbit (host_sim/scenarios/*.toml: catalogue 32788, epoch
// 2009-10-06 19:53:57 UTC, day 279.82913737); B = the same elements 0.67 day later (epoch day
// 280.5, RAAN advanced by the sun-synchronous 0.9856 deg/day to 343.3774 deg), column-69
// checksums recomputed (mod 10). Both parse strictly (estimation/sgp4/tle.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <cstring>

namespace adcs::test {

inline constexpr const char* kTleA1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
inline constexpr const char* kTleA2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";
inline constexpr const char* kTleB1 = "1 32788U 08021F   09280.50000000  .00000416  00000-0  59418-4 0  4776";
inline constexpr const char* kTleB2 = "2 32788  97.9326 343.3774 0016322  34.9001 325.3249 14.81792083 77980";

/// The ADCS_TLE argument / parameter record: line 1 then line 2, 69 bytes each.
inline std::array<std::uint8_t, 138> tle_bytes(const char* line1, const char* line2) {
  std::array<std::uint8_t, 138> b{};
  std::memcpy(b.data(), line1, 69);
  std::memcpy(b.data() + 69, line2, 69);
  return b;
}

}  // namespace adcs::test
