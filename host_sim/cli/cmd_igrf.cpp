// ./adcs model igrf: IGRF-14 main field (estimation/igrf, Alken et al. 2021) at a point.
#include "estimation/igrf/igrf_model.hpp"
#include "host_sim/cli/cli_common.hpp"
#include "host_sim/cli/commands.hpp"
#include "host_sim/cli/igrf_dispatch.hpp"
#include "common/math/types.hpp"

namespace adcs::cli {

CLI::App* add_igrf_command(CLI::App& app, IgrfOptions& o) {
  CLI::App* c = app.add_subcommand("igrf", "IGRF-14 geomagnetic main field in NED, nT");
  c->add_option("--year", o.year, "decimal year, 1900..2030")->required();
  o.colat = c->add_option("--colat-deg", o.colat_deg, "geocentric colatitude [deg]");
  o.radius = c->add_option("--radius-km", o.radius_km, "geocentric radius [km]");
  o.lat = c->add_option("--lat-deg", o.lat_deg, "WGS-84 geodetic latitude [deg]");
  o.alt = c->add_option("--alt-km", o.alt_km, "height above the WGS-84 ellipsoid [km]");
  o.lon = c->add_option("--lon-deg", o.lon_deg, "east longitude [deg]")->required();
  c->add_option("--max-degree", o.max_degree, "truncation degree 1..13 (onboard: 10)")
      ->default_val(13);
  c->add_option("--precision", o.precision, "double (reference) or float (as onboard)")
      ->default_val("double")
      ->check(CLI::IsMember({"double", "float"}));
  c->footer(
      "Input: either --colat-deg --lon-deg --radius-km (geocentric; output geocentric NED)\n"
      "       or --lat-deg --lon-deg --alt-km (WGS-84 geodetic; output geodetic NED, Z along\n"
      "       the ellipsoid normal, as BGS/NOAA calculators print).\n"
      "Output: {\"x_nT\":X,\"y_nT\":Y,\"z_nT\":Z,\"frame\":\"geocentric_ned\"|\"geodetic_ned\",\n"
      "         \"max_degree\":N}  X north, Y east, Z down.");
  return c;
}

nlohmann::ordered_json run_igrf(const IgrfOptions& o) {
  const bool geocentric = (*o.colat) || (*o.radius);
  const bool geodetic = (*o.lat) || (*o.alt);
  if (geocentric == geodetic) {
    throw UsageError(
        "igrf: give either --colat-deg and --radius-km (geocentric) or --lat-deg and --alt-km "
        "(geodetic), not both or neither");
  }
  IgrfQuery q;
  q.year = require_finite(o.year, "--year");
  const double lon = math::deg2rad(require_finite(o.lon_deg, "--lon-deg"));
  if (geocentric) {
    if (!*o.colat || !*o.radius) throw UsageError("igrf: geocentric input needs --colat-deg and --radius-km");
    const double colat = require_finite(o.colat_deg, "--colat-deg");
    if (colat < 0.0 || colat > 180.0) throw UsageError("--colat-deg: must be in [0, 180]");
    if (!(require_finite(o.radius_km, "--radius-km") > 0.0)) throw UsageError("--radius-km: must be > 0");
    q.a = o.radius_km * 1e3;
    q.b = math::deg2rad(colat);
    q.c = lon;
  } else {
    if (!*o.lat || !*o.alt) throw UsageError("igrf: geodetic input needs --lat-deg and --alt-km");
    const double lat = require_finite(o.lat_deg, "--lat-deg");
    if (lat < -90.0 || lat > 90.0) throw UsageError("--lat-deg: must be in [-90, 90]");
    q.geodetic = true;
    q.a = math::deg2rad(lat);
    q.b = lon;
    q.c = require_finite(o.alt_km, "--alt-km") * 1e3;
  }
  const auto b = igrf_field_nT(q, o.max_degree, o.precision == "float");
  return nlohmann::ordered_json{{"x_nT", b[0]},
                        {"y_nT", b[1]},
                        {"z_nT", b[2]},
                        {"frame", q.geodetic ? "geodetic_ned" : "geocentric_ned"},
                        {"max_degree", o.max_degree}};
}

}  // namespace adcs::cli
