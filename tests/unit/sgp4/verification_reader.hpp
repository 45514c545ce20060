// Host-only readers for Vallado's SGP4 verification set (data/sgp4/SGP4-VER.TLE and
// data/sgp4/tcppver.out). Flight code never opens files; this lives with the tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace adcs::est::test {

/// One test case of SGP4-VER.TLE. Line 2 is cut to its 69 TLE columns, as Vallado's test
/// driver does; the start/stop/step times that follow column 69 are returned separately.
struct VerificationTle {
  char line1[70];
  char line2[70];
  double start_min;
  double stop_min;
  double step_min;
};

/// One output row of tcppver.out: tsince [min], r [km] and v [km/s] in TEME.
struct ReferenceRow {
  double t_min;
  double r_km[3];
  double v_km_s[3];
};

/// One "<satnum> xx" block of tcppver.out.
struct ReferenceBlock {
  std::uint32_t catalog_number;
  std::vector<ReferenceRow> rows;
};

/// Reads all cases in file order (comment lines '#' skipped). Empty on I/O error.
std::vector<VerificationTle> read_verification_tle(const std::string& path);

/// Reads all blocks in file order. Empty on I/O error.
std::vector<ReferenceBlock> read_reference_output(const std::string& path);

/// Vallado's test-driver time grid: the t = 0 row comes first; then from start (if start is
/// not 0, the first step lands on start) by step, the last step clipped to stop.
std::vector<double> driver_times(double start_min, double stop_min, double step_min);

}  // namespace adcs::est::test
