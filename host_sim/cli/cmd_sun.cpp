// ./adcs model sun / eclipse: Astronomical Almanac low-precision Sun in N = TEME and the
// Earth's shadow at a satellite position (estimation/sun).
#include "estimation/sun/eclipse.hpp"
#include "estimation/sun/sun.hpp"
#include "host_sim/cli/cli_common.hpp"
#include "host_sim/cli/commands.hpp"

namespace adcs::cli {
namespace {

const char* shadow_name(est::Shadow s) {
  switch (s) {
    case est::Shadow::Sunlit: return "sunlit";
    case est::Shadow::Penumbra: return "penumbra";
    case est::Shadow::Umbra: return "umbra";
    case est::Shadow::Antumbra: return "antumbra";
  }
  return "unknown";
}

}  // namespace

CLI::App* add_sun_command(CLI::App& app, SunOptions& o) {
  CLI::App* c = app.add_subcommand("sun", "apparent Sun direction and distance in N = TEME");
  c->add_option("--utc", o.utc, "UTC instant, ISO 8601: 2026-03-20T12:00:00Z")->required();
  c->footer(
      "Output: {\"sHat_N\":[x,y,z],\"distance_km\":d,\"frame\":\"TEME\"}\n"
      "  unit vector Earth centre -> Sun in N = TEME of date (docs/FRAMES.md), AA low-precision\n"
      "  (about 0.01 deg). UTC -> TT uses the leap-second table (1972 .. its validity date).");
  return c;
}

nlohmann::ordered_json run_sun(const SunOptions& o) {
  const est::SunVector s = est::sun_N(jd_tt_from_iso_utc(o.utc));
  return nlohmann::ordered_json{{"sHat_N", {s.sHat.x(), s.sHat.y(), s.sHat.z()}},
                        {"distance_km", s.dist_km},
                        {"frame", "TEME"}};
}

CLI::App* add_eclipse_command(CLI::App& app, EclipseOptions& o) {
  CLI::App* c = app.add_subcommand("eclipse", "Earth shadow (conical and cylindrical) at a position");
  c->add_option("--utc", o.utc, "UTC instant, ISO 8601: 2026-03-20T12:00:00Z")->required();
  c->add_option("--r-km", o.r_km, "satellite position x,y,z [km] in N = TEME")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  c->footer(
      "Output: {\"umbra\":bool,\"penumbra\":bool,\"illuminated_fraction\":f,\"state\":s,\n"
      "         \"cylindrical_shadow\":bool,\"frame\":\"TEME\"}\n"
      "  conical model (Wertz 3.5): state sunlit|penumbra|umbra|antumbra, fraction of the solar\n"
      "  disc visible (0..1); cylindrical_shadow: seed 001 Eq. 4.1-4.4 (point Sun).\n"
      "  The position must be outside the Earth (6378.137 km sphere).\n"
      "  Negative first coordinate: write --r-km=-7000,0,0.");
  return c;
}

nlohmann::ordered_json run_eclipse(const EclipseOptions& o) {
  const std::vector<double> r = require_vec3(o.r_km, "--r-km");
  const est::SunVector s = est::sun_N(jd_tt_from_iso_utc(o.utc));
  const math::Vec3d r_N_km(r[0], r[1], r[2]);
  const Result<est::Illumination<double>> il = est::illumination_conical(r_N_km, math::Vec3d(s.sHat * s.dist_km));
  if (!il.ok()) {
    throw UsageError("--r-km: the position must be outside the Earth (|r| > 6378.137 km)");
  }
  const est::Shadow st = il.value().state;
  return nlohmann::ordered_json{{"umbra", st == est::Shadow::Umbra},
                        {"penumbra", st == est::Shadow::Penumbra},
                        {"illuminated_fraction", il.value().fraction},
                        {"state", shadow_name(st)},
                        {"cylindrical_shadow", est::in_shadow_cylindrical(r_N_km, s.sHat)},
                        {"frame", "TEME"}};
}

}  // namespace adcs::cli
