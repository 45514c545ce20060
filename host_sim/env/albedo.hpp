// Earth albedo seen by the spacecraft, uniform reflectivity, geometry of seed 001 §4.4.2
// Eq. (4.5) (after Bhanderi's model): the Earth's surface is split into latitude/longitude
// cells; a cell that is both sunlit and visible from the spacecraft reflects
//   E_c = ρ E_AM0 A_c (r̂_sun·n̂_c)(r̂_sat·n̂_c) / (π |r_sat|²)     [W/m^2]
// towards the spacecraft (Lambertian), r_sat the vector cell → spacecraft. Here ρ is one
// number for the whole Earth (the seed uses TOMS reflectivity maps) and the Sun is at
// infinity (r̂_sun the same for every cell). The default grid is 5° × 5° (the seed: 1° ×
// 1.25°); the total agrees with an independent quadrature of Eq. (4.5) to 0.2 % (5°) and 2e-5 (1° × 1.25°) above the sub-solar point at 630 km (tests/sim/sim_env_test).
#pragma once
#include <vector>

#include "common/math/types.hpp"

namespace adcs::sim {

struct AlbedoResult {
  /// [W/m^2] Σ E_c ĝ_c, ĝ_c the unit vector spacecraft → cell: points from the spacecraft
  /// towards the irradiance-weighted lit, visible cap; its norm is the irradiance on a plate
  /// facing that direction if the cap were a point source (≤ Σ E_c).
  math::Vec3d irradiance_E = math::Vec3d::Zero();
  double total = 0.0;  //!< [W/m^2] Σ E_c (scalar sum)
  int cells = 0;       //!< number of contributing cells
};

class AlbedoModel {
 public:
  /// lat_cells × lon_cells grid on a sphere of radius earth_radius [m].
  AlbedoModel(int lat_cells = 36, int lon_cells = 72, double reflectivity = 0.3,
              double solar_irradiance = 1367.0, double earth_radius = 6378137.0);
  /// r_sat_E [m] spacecraft position, sun_hat_E unit Earth → Sun, both in one Earth-centred
  /// frame (ECEF for a reflectivity map; with uniform ρ any frame works).
  AlbedoResult evaluate(const math::Vec3d& r_sat_E, const math::Vec3d& sun_hat_E) const;

 private:
  std::vector<math::Vec3d> normal_;  //!< [-] cell centre unit normals
  std::vector<double> area_;         //!< [m^2] cell areas
  double rho_, e_am0_, radius_;
};

}  // namespace adcs::sim
