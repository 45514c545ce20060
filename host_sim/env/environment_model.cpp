#include "host_sim/env/environment_model.hpp"

#include <cmath>
#include <stdexcept>

#include "estimation/frames/ecef.hpp"
#include "estimation/sun/eclipse.hpp"
#include "estimation/sun/sun.hpp"
#include "estimation/time/gmst.hpp"
#include "estimation/time/iso8601.hpp"

namespace adcs::sim {
namespace {
constexpr double kDay = 86400.0;
constexpr double kA = 6378137.0;          // [m] WGS-84
constexpr double kF = 1.0 / 298.257223563;

est::JulianDate add_seconds(const est::JulianDate& jd, double s) {
  return est::normalized(est::JulianDate{jd.day, jd.frac + s / kDay});
}

template <class T>
T value_or_throw(const Result<T>& r, const std::string& what) {
  if (!r.ok()) {
    throw std::invalid_argument(what + ": " + to_string(r.status()));
  }
  return r.value();
}
}  // namespace

double decimal_year(const est::JulianDate& jd_utc) {
  const est::CalendarDate c = est::calendar_from_jd(jd_utc);
  const double y0 = static_cast<double>(est::days_from_civil(c.year, 1, 1));
  const double y1 = static_cast<double>(est::days_from_civil(c.year + 1, 1, 1));
  const double d = static_cast<double>(est::days_from_civil(c.year, c.month, c.day)) +
                   (c.hour * 3600.0 + c.minute * 60.0 + c.second) / kDay;
  return c.year + (d - y0) / (y1 - y0);
}

EnvironmentModel::EnvironmentModel(const EnvConfig& config)
    : cfg_(config),
      albedo_(config.albedo_lat_cells, config.albedo_lon_cells, config.albedo_reflectivity) {
  if (cfg_.albedo_model == AlbedoKind::kGrid && cfg_.albedo_period_s > 0.0) {
    grid_ = std::make_unique<GridAlbedoModel>(cfg_.albedo_rings, cfg_.albedo_sectors, cfg_.reflectivity);
  }
  const est::Tle tle = parse_tle_or_throw(cfg_.tle_line1, cfg_.tle_line2);
  const est::JulianDate epoch{tle.epoch_jd_day, tle.epoch_jd_fraction};
  if (cfg_.start_utc.empty()) {
    start_jd_utc_ = est::normalized(epoch);
  } else {
    const est::CalendarDate c =
        value_or_throw(est::parse_iso8601_utc(cfg_.start_utc.c_str()), "start time '" + cfg_.start_utc + "'");
    start_jd_utc_ = value_or_throw(est::jd_from_calendar(c), "start time '" + cfg_.start_utc + "'");
  }
  const est::CalendarDate start_cal = est::calendar_from_jd(start_jd_utc_);
  start_mt_ = value_or_throw(est::mission_time_from_utc(start_cal), "start time (leap-second table)");
  start_jd_tt_ = est::jd_tt_from_mission_time(start_mt_);
  const double start_minus_epoch_s =
      ((start_jd_utc_.day - epoch.day) + (start_jd_utc_.frac - epoch.frac)) * kDay;
  orbit_ = make_orbit(cfg_.orbit, tle, start_minus_epoch_s);
  est::Sgp4 sgp4;
  if (sgp4.init(tle) == est::Sgp4Error::None) {
    period_s_ = tle_period_s(sgp4);
  }
}

void EnvironmentModel::refresh_igrf(double t_s) {
  if (t_s < next_igrf_day_s_) {
    return;
  }
  const double year = decimal_year(add_seconds(start_jd_utc_, t_s));
  if (!ok(igrf_.set_date(year))) {
    throw std::runtime_error("IGRF-14: date " + std::to_string(year) + " outside 1900..2030");
  }
  next_igrf_day_s_ = (std::floor(t_s / kDay) + 1.0) * kDay;
}

void EnvironmentModel::refresh_sun(double t_s) {
  if (t_s < next_sun_s_) {
    return;
  }
  next_sun_s_ = t_s + cfg_.sun_period_s;
  const est::SunVector sv = est::sun_N(add_seconds(start_jd_tt_, t_s));
  sun_earth_N_m_ = sv.sHat * (sv.dist_km * 1e3);
  const math::Vec3d to_sun = sun_earth_N_m_ - s_.env.r_N;
  s_.env.sun_distance = to_sun.norm();
  s_.env.sun_N = to_sun / s_.env.sun_distance;
  const auto il = est::illumination_conical<double>(s_.env.r_N * 1e-3, sun_earth_N_m_ * 1e-3);
  s_.env.illumination = il.ok() ? il.value().fraction : 0.0;
  const double au = s_.env.sun_distance / 1.495978707e11;
  s_.sun_irradiance = 1361.0 * s_.env.illumination / (au * au);
  if (cfg_.albedo_period_s > 0.0 && t_s >= next_albedo_s_) {
    next_albedo_s_ = t_s + cfg_.albedo_period_s;
    if (grid_) {
      const est::JulianDate jd = add_seconds(start_jd_utc_, t_s);
      const math::Mat3d dcm_EN = est::dcm_EN(s_.gmst);
      AlbedoResult sum;
      s_.albedo_cells = grid_->evaluate(dcm_EN * s_.env.r_N, dcm_EN * sv.sHat, dcm_EN.transpose(),
                                        1361.0 / (au * au), ReflectivityMap::season_cos(jd.day + jd.frac), &sum);
      s_.albedo_N = sum.irradiance_E;  // already in N
    } else {
      s_.albedo_N = albedo_.evaluate(s_.env.r_N, sv.sHat).irradiance_E;  // uniform ρ: frame-free
    }
  }
}

const EnvSample& EnvironmentModel::evaluate(double t_s) {
  const OrbitState o = orbit_->at(t_s);
  s_.env.r_N = o.r_N;
  s_.env.v_N = o.v_N;
  s_.gmst = est::gmst82_rad(add_seconds(start_jd_utc_, t_s));
  refresh_igrf(t_s);
  const math::Mat3d dcm_EN = est::dcm_EN(s_.gmst);
  const math::Vec3d r_E = dcm_EN * o.r_N;
  const auto b = igrf_.field_ecef_nT(r_E);
  if (!b.ok()) {
    throw std::runtime_error("IGRF at t = " + std::to_string(t_s) + " s: " + to_string(b.status()));
  }
  s_.env.b_N = dcm_EN.transpose() * b.value() * (1e-9 * cfg_.field_scale);
  refresh_sun(t_s);
  // altitude over the ellipsoid, first order in f: R(φ) ≈ a (1 − f sin²φ)
  const double r = o.r_N.norm();
  const double s2 = (o.r_N.z() / r) * (o.r_N.z() / r);
  s_.altitude = r - kA * (1.0 - kF * s2);
  s_.env.density =
      cfg_.density_ref * std::exp(-(s_.altitude - cfg_.density_ref_alt) / cfg_.density_scale_height);
  return s_;
}

}  // namespace adcs::sim
