// Evaluates the truth-model environment (adcs::sim::Environment) along the orbit:
//   orbit      SGP4 or two-body + J2 (orbit.hpp), TEME, every call
//   time       start UTC (estimation/time), UTC = start + t (no leap second inside a run),
//              TT exact from the mission time, GMST-82 from the UTC JD
//   field      IGRF-14 degree 13, double, set_date once per day of simulated time;
//              b_N = dcm_ENᵀ b_E, r_E = R3(gmst) r_N (estimation/frames/ecef.hpp)
//   Sun        sun_N (estimation/sun), spacecraft → Sun direction, conical eclipse with the
//              illuminated fraction; refreshed every sun_period_s
//   albedo     "grid" (default): GridAlbedoModel, cap grid at the sub-satellite point, per-cell
//              directions (EnvSample::albedo_cells), ReflectivityMap (ECSS/Knocke zonal mean +
//              seeded patches); "face": AlbedoModel (uniform ρ) as one direction (albedo_N).
//              Refreshed every albedo_period_s, held in N between
//   density    exponential atmosphere ρ = ρ0 exp(−(h − h0)/H) (Vallado 4th ed. Table 8-4
//              row 600 km: ρ0 = 1.454e-13 kg/m³, H = 71.835 km; seed 001 §2.5.2 uses the same
//              600 km value), h above a spherical-latitude ellipsoid approximation
#pragma once
#include <memory>
#include <string>

#include "estimation/igrf/igrf_model.hpp"
#include "estimation/sgp4/tle.hpp"
#include "estimation/time/calendar.hpp"
#include "estimation/time/mission_time.hpp"
#include "host_sim/env/albedo.hpp"
#include "host_sim/env/orbit.hpp"
#include "host_sim/truth/environment.hpp"

namespace adcs::sim {

enum class AlbedoKind { kGrid, kFace };

struct EnvConfig {
  OrbitKind orbit = OrbitKind::kSgp4;
  std::string tle_line1, tle_line2;
  std::string start_utc;                 //!< ISO 8601 "YYYY-MM-DDTHH:MM:SSZ"; empty: TLE epoch
  double sun_period_s = 1.0;             //!< [s] Sun + eclipse refresh period
  double albedo_period_s = 1.0;          //!< [s] albedo refresh period; <= 0 disables albedo
  AlbedoKind albedo_model = AlbedoKind::kGrid;
  int albedo_lat_cells = 36;             //!< "face": global grid
  int albedo_lon_cells = 72;
  double albedo_reflectivity = 0.3;      //!< [-] "face": uniform Earth reflectivity
  int albedo_rings = 24;                 //!< "grid": cap rings
  int albedo_sectors = 48;               //!< "grid": cap sectors
  ReflectivityConfig reflectivity{};     //!< "grid": map (seed: the scenario seed)
  double density_ref = 1.454e-13;        //!< [kg/m^3] at density_ref_alt
  double density_ref_alt = 600e3;        //!< [m]
  double density_scale_height = 71835.0; //!< [m]
  double field_scale = 1.0;              //!< [-] multiplies b (fault/dispersion hook)
};

/// Everything the runner needs at one instant (env = what the truth model takes).
struct EnvSample {
  Environment env;                                //!< r_N [m], v_N, b_N [T], sun_N, density, ...
  math::Vec3d albedo_N = math::Vec3d::Zero();     //!< [W/m^2] AlbedoResult::irradiance in N (Σ E_c ĝ_c)
  std::shared_ptr<const AlbedoCells> albedo_cells; //!< "grid": the lit cells (N); null for "face"
  double sun_irradiance = 1361.0;                 //!< [W/m^2] solar irradiance at the spacecraft
  double altitude = 0.0;                          //!< [m]
  double gmst = 0.0;                              //!< [rad]
};

class EnvironmentModel {
 public:
  /// Throws std::invalid_argument on bad configuration (TLE, time, grid).
  explicit EnvironmentModel(const EnvConfig& config);
  /// Environment at t_s [s] since the start (non-decreasing t_s for the J2 orbit).
  const EnvSample& evaluate(double t_s);
  double orbit_period_s() const { return period_s_; }
  const est::MissionTime& start_mission_time() const { return start_mt_; }
  const est::JulianDate& start_jd_utc() const { return start_jd_utc_; }

 private:
  void refresh_igrf(double t_s);
  void refresh_sun(double t_s);

  EnvConfig cfg_;
  std::unique_ptr<OrbitModel> orbit_;
  est::IgrfFull igrf_;
  AlbedoModel albedo_;
  std::unique_ptr<GridAlbedoModel> grid_;
  est::MissionTime start_mt_{};
  est::JulianDate start_jd_utc_{};
  est::JulianDate start_jd_tt_{};
  double period_s_ = 0.0;
  double next_igrf_day_s_ = -1.0;
  double next_sun_s_ = -1.0;
  double next_albedo_s_ = -1.0;
  math::Vec3d sun_earth_N_m_ = math::Vec3d::UnitX();  //!< [m] Earth → Sun
  EnvSample s_;
};

/// Decimal year of a UTC split Julian date (year + elapsed fraction of that year).
double decimal_year(const est::JulianDate& jd_utc);

}  // namespace adcs::sim
