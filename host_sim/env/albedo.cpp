#include "host_sim/env/albedo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host_sim/devices/rng.hpp"

namespace adcs::sim {

AlbedoModel::AlbedoModel(int lat_cells, int lon_cells, double reflectivity, double solar_irradiance,
                         double earth_radius)
    : rho_(reflectivity), e_am0_(solar_irradiance), radius_(earth_radius) {
  if (lat_cells < 2 || lon_cells < 3 || !(reflectivity >= 0.0 && reflectivity <= 1.0)) {
    throw std::invalid_argument("albedo: grid needs >= 2 x 3 cells and 0 <= reflectivity <= 1");
  }
  const double dlat = M_PI / lat_cells, dlon = 2.0 * M_PI / lon_cells;
  normal_.reserve(static_cast<std::size_t>(lat_cells * lon_cells));
  area_.reserve(normal_.capacity());
  for (int i = 0; i < lat_cells; ++i) {
    const double lat0 = -M_PI / 2 + i * dlat, lat1 = lat0 + dlat, lat = lat0 + dlat / 2;
    // exact area of a latitude band segment: R² Δλ (sin φ1 − sin φ0)
    const double area = radius_ * radius_ * dlon * (std::sin(lat1) - std::sin(lat0));
    for (int j = 0; j < lon_cells; ++j) {
      const double lon = (j + 0.5) * dlon;
      normal_.emplace_back(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
      area_.push_back(area);
    }
  }
}

AlbedoResult AlbedoModel::evaluate(const math::Vec3d& r_sat_E, const math::Vec3d& sun_hat_E) const {
  AlbedoResult out;
  const double r = r_sat_E.norm();
  if (!(r > radius_)) {
    return out;
  }
  const double cap = radius_ / r;  // visible iff n̂·r̂_sat > R/r (horizon of the sphere)
  const math::Vec3d r_hat = r_sat_E / r;
  for (std::size_t k = 0; k < normal_.size(); ++k) {
    const math::Vec3d& n = normal_[k];
    const double cos_sun = n.dot(sun_hat_E);
    if (cos_sun <= 0.0 || n.dot(r_hat) <= cap) {
      continue;
    }
    const math::Vec3d d = r_sat_E - radius_ * n;  // cell → spacecraft
    const double d2 = d.squaredNorm();
    const double dn = std::sqrt(d2);
    const double cos_sat = n.dot(d) / dn;
    const double e = rho_ * e_am0_ * area_[k] * cos_sun * cos_sat / (M_PI * d2);
    out.irradiance_E -= e * d / dn;
    out.total += e;
    ++out.cells;
  }
  return out;
}

namespace {
constexpr int kRasterLat = 181, kRasterLon = 361;  // 1° nodes, lon −180..180 (wraps)
constexpr double kDeg = M_PI / 180.0;
}  // namespace

ReflectivityMap::ReflectivityMap(const ReflectivityConfig& cfg) : cfg_(cfg) {
  if (cfg_.uniform >= 0.0) {
    if (cfg_.uniform > 1.0) throw std::invalid_argument("albedo: uniform reflectivity must be in [0, 1]");
    return;
  }
  if (cfg_.patches < 0 || !(cfg_.patch_radius_deg > 0.0) || !(cfg_.variation >= 0.0)) {
    throw std::invalid_argument("albedo: patches >= 0, patch radius > 0, variation >= 0");
  }
  Rng rng(cfg_.seed);
  std::vector<math::Vec3d> c(static_cast<std::size_t>(cfg_.patches));
  std::vector<double> amp(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k] = math::Vec3d(rng.gauss(), rng.gauss(), rng.gauss()).normalized();  // uniform on the sphere
    amp[k] = cfg_.variation * (2.0 * rng.uniform() - 1.0);
  }
  const double w = 1.0 / std::pow(cfg_.patch_radius_deg * kDeg, 2);  // exp(−(1 − cos a)/σ²) ≈ exp(−a²/2σ²)
  raster_.resize(static_cast<std::size_t>(kRasterLat * kRasterLon));
  for (int i = 0; i < kRasterLat; ++i) {
    const double lat = (i - 90) * kDeg, sl = std::sin(lat);
    const double zonal = cfg_.a0 + cfg_.a2 * 0.5 * (3.0 * sl * sl - 1.0);  // a0 + a2 P2(sin φ)
    for (int j = 0; j < kRasterLon; ++j) {
      const double lon = (j - 180) * kDeg;
      const math::Vec3d n(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), sl);
      double v = zonal;
      for (std::size_t k = 0; k < c.size(); ++k) v += amp[k] * std::exp(-(1.0 - n.dot(c[k])) * w);
      raster_[static_cast<std::size_t>(i * kRasterLon + j)] = static_cast<float>(v);
    }
  }
}

double ReflectivityMap::season_cos(double jd_utc) {
  return std::cos(2.0 * M_PI / 365.25 * (jd_utc - 2444960.5));  // t0 = 1981-12-22 0h
}

double ReflectivityMap::at(const math::Vec3d& n_E, double season) const {
  if (cfg_.uniform >= 0.0) return cfg_.uniform;
  const double sl = std::clamp(n_E.z(), -1.0, 1.0);
  const double y = std::asin(sl) / kDeg + 90.0;                 // 0..180
  const double x = std::atan2(n_E.y(), n_E.x()) / kDeg + 180.0; // 0..360
  const int i = std::min(static_cast<int>(y), kRasterLat - 2), j = std::min(static_cast<int>(x), kRasterLon - 2);
  const double fy = y - i, fx = x - j;
  auto r = [&](int a, int b) { return static_cast<double>(raster_[static_cast<std::size_t>(a * kRasterLon + b)]); };
  const double v = (1 - fy) * ((1 - fx) * r(i, j) + fx * r(i, j + 1)) + fy * ((1 - fx) * r(i + 1, j) + fx * r(i + 1, j + 1));
  return std::clamp(v + cfg_.c1 * season * sl, 0.02, 0.95);  // + c1 cos(ω(JD − t0)) P1(sin φ)
}

GridAlbedoModel::GridAlbedoModel(int rings, int sectors, const ReflectivityConfig& rho, double earth_radius)
    : rings_(rings), sectors_(sectors), map_(rho), radius_(earth_radius) {
  if (rings < 1 || sectors < 3) throw std::invalid_argument("albedo: cap grid needs >= 1 ring x 3 sectors");
  for (int b = 0; b < sectors; ++b) {
    const double phi = 2.0 * M_PI * (b + 0.5) / sectors;
    cos_phi_.push_back(std::cos(phi));
    sin_phi_.push_back(std::sin(phi));
  }
}

std::shared_ptr<AlbedoCells> GridAlbedoModel::evaluate(const math::Vec3d& r_E, const math::Vec3d& sun_hat_E,
                                                       const math::Mat3d& dcm_NE, double e_sun, double season,
                                                       AlbedoResult* sum) const {
  auto cells = std::make_shared<AlbedoCells>();
  AlbedoResult res;
  const double r = r_E.norm();
  if (r > radius_) {
    const math::Vec3d z = r_E / r;  // sub-satellite point; cap frame (x, y, z)
    const math::Vec3d x = (std::fabs(z.x()) < 0.9 ? math::Vec3d::UnitX() : math::Vec3d::UnitY()).cross(z).normalized();
    const math::Vec3d y = z.cross(x);
    const double g_h = std::acos(radius_ / r), dg = g_h / rings_, dphi = 2.0 * M_PI / sectors_;
    const double k0 = e_sun / M_PI;
    cells->g_N.reserve(static_cast<std::size_t>(rings_ * sectors_));
    cells->e_W_m2.reserve(cells->g_N.capacity());
    for (int a = 0; a < rings_; ++a) {
      const double g0 = a * dg, gm = g0 + 0.5 * dg;
      const double area = radius_ * radius_ * dphi * (std::cos(g0) - std::cos(g0 + dg));  // [m^2]
      const double cg = std::cos(gm), sg = std::sin(gm);
      for (int b = 0; b < sectors_; ++b) {
        const auto ub = static_cast<std::size_t>(b);
        const math::Vec3d n = cg * z + sg * (cos_phi_[ub] * x + sin_phi_[ub] * y);  // cell normal, E
        const double cos_sun = n.dot(sun_hat_E);
        if (cos_sun <= 0.0) continue;  // night side
        const math::Vec3d d = r_E - radius_ * n;  // cell → spacecraft
        const double d2 = d.squaredNorm(), dn = std::sqrt(d2);
        const double cos_sat = n.dot(d) / dn;
        if (cos_sat <= 0.0) continue;
        // seed 001 Eq. (4.5): E_c = ρ E_sun A_c cos θ_sun cos θ_sat / (π d²)
        const double e = map_.at(n, season) * k0 * area * cos_sun * cos_sat / d2;
        const math::Vec3d g_N = dcm_NE * (-d / dn);
        cells->g_N.push_back(g_N);
        cells->e_W_m2.push_back(e);
        res.irradiance_E += e * g_N;
        res.total += e;
        ++res.cells;
      }
    }
  }
  if (sum) *sum = res;
  return cells;
}

}  // namespace adcs::sim
