// SGP4 host-vs-board check (acceptance item: ADCS2 under QEMU agrees with the host build to
// <= 1e-6 km). The same source runs on both; scripts/sgp4_qemu_check.sh compares the lines.
#pragma once
#include "hal/console.hpp"

namespace adcs::test {

/// Propagates the AAUSAT-II TLE (seed 001) and the 9 near-Earth TLEs of Vallado's
/// verification set (data/sgp4/SGP4-VER.TLE) at fixed tsince values and prints one line per
/// point:
///   SGP4 <catalog> <k> <tsince [1e-3 min]> <error> <rx ry rz [1e-10 km]> <vx vy vz [1e-13 km/s]>
///        <IEEE-754 bits of rx ry rz vx vy vz in hex>
/// (r/v are 0 when SGP4 does not write them, errors 1..4), or "SGP4 <catalog> init <error>"
/// if init() fails, then "SGP4_DONE <lines>". Returns the number of TLEs that failed to parse.
int run_sgp4_cases(hal::Console& out);

}  // namespace adcs::test
