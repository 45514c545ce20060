#include "host_sim/env/albedo.hpp"

#include <cmath>
#include <stdexcept>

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

}  // namespace adcs::sim
