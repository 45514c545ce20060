// ./adcs model sgp4: TLE -> TEME position/velocity at minutes since epoch
// (estimation/sgp4, Vallado et al. AIAA 2006-6753).
#include <cmath>
#include <limits>

#include "estimation/sgp4/sgp4.hpp"
#include "host_sim/cli/cli_common.hpp"
#include "host_sim/cli/commands.hpp"

namespace adcs::cli {

CLI::App* add_sgp4_command(CLI::App& app, Sgp4Options& o) {
  CLI::App* c = app.add_subcommand("sgp4", "SGP4 (near-Earth) TEME position/velocity from a TLE");
  c->add_option("--line1", o.line1, "TLE line 1 (69 columns, quoted)")->required();
  c->add_option("--line2", o.line2, "TLE line 2 (69 columns, quoted)")->required();
  c->add_option("--tsince", o.tsince_min, "minutes since the TLE epoch, comma-separated list")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  c->footer(
      "Output: {\"results\":[{\"tsince_min\":t,\"r_km\":[x,y,z],\"v_km_s\":[x,y,z],\"error\":0},...]}\n"
      "  r/v in TEME (frame N), km and km/s. error: Vallado's satrec.error code\n"
      "  (1 mean eccentricity, 2 mean motion, 3 perturbed eccentricity, 4 semi-latus rectum,\n"
      "  6 decayed). For codes 1..4 r_km and v_km_s are null (Vallado's sgp4 returns without\n"
      "  writing them); for 6 they hold the sub-surface solution, as Vallado's code leaves them.\n"
      "  A result with error != 0 also carries \"error_text\".\n"
      "  Deep-space TLEs (period >= 225 min, SDP4) are refused: exit status 3.");
  return c;
}

namespace {

nlohmann::ordered_json vec_json(const math::Vec3d& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace

nlohmann::ordered_json run_sgp4(const Sgp4Options& o) {
  est::Tle tle;
  const est::TleParseResult p = est::parse_tle(o.line1.c_str(), o.line2.c_str(), tle);
  if (!p.ok()) {
    throw UsageError(std::string("malformed TLE: field ") + p.field_name() + ": " + p.reason +
                     " (" + to_string(p.status) + ")");
  }
  est::Sgp4 sgp4;
  const est::Sgp4Error ie = sgp4.init(tle);
  if (ie != est::Sgp4Error::None) {
    throw ModelError(std::string("SGP4 cannot propagate this TLE: ") + est::to_string(ie) +
                     " (code " + std::to_string(static_cast<int>(ie)) + ")");
  }
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  for (double t : o.tsince_min) {
    require_finite(t, "--tsince");
    math::Vec3d r_km = math::Vec3d::Constant(std::numeric_limits<double>::quiet_NaN());
    math::Vec3d v_km_s = r_km;
    const est::Sgp4Error e = sgp4.propagate(t, r_km, v_km_s);
    nlohmann::ordered_json row;
    row["tsince_min"] = t;
    const bool written = e == est::Sgp4Error::None || e == est::Sgp4Error::Decayed;
    row["r_km"] = written ? vec_json(r_km) : nlohmann::ordered_json(nullptr);
    row["v_km_s"] = written ? vec_json(v_km_s) : nlohmann::ordered_json(nullptr);
    row["error"] = static_cast<int>(e);
    if (e != est::Sgp4Error::None) {
      row["error_text"] = est::to_string(e);
    }
    results.push_back(row);
  }
  return nlohmann::ordered_json{{"results", results}};
}

}  // namespace adcs::cli
