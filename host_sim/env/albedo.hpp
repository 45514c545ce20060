// Earth albedo seen by the spacecraft, uniform reflectivity, geometry of seed 001 §4.4.2
// Eq. (4.5) (after Bhanderi's model): the Earth's surface is split into latitude/longitude
// cells; a cell that is both sunlit and visible from the spacecraft reflects
//   E_c = ρ E_AM0 A_c (r̂_sun·n̂_c)(r̂_sat·n̂_c) / (π |r_sat|²)     [W/m^2]
// towards the spacecraft (Lambertian), r_sat the vector cell → spacecraft. Here ρ is one
// number for the whole Earth (the seed uses TOMS reflectivity maps) and the Sun is at
// infinity (r̂_sun the same for every cell). The default grid is 5° × 5° (the seed: 1° ×
// 1.25°); the total agrees with an independent quadrature of Eq. (4.5) to 0.2 % (5°) and 2e-5 (1° × 1.25°) above the sub-solar point at 630 km (tests/sim/sim_env_test).
//
// GridAlbedoModel (the default truth, `environment.albedo = "grid"`): the same Eq. (4.5) per
// cell, after Bhanderi & Bak, "Modeling Earth Albedo for Satellites in Earth Orbit", AIAA
// 2005-6465, but on a spherical-cap grid centred at the sub-satellite point (rings of equal
// Earth central angle out to the horizon × equal sectors: every cell visible), each cell kept
// as its own direction (AlbedoCells: a sensor sums e_c cos⁺ over the cells, seed 001 Eq.
// 4.6), and a reflectivity map instead of one ρ (ReflectivityMap below).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "common/math/types.hpp"
#include "host_sim/devices/device_truth.hpp"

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

/// Earth reflectivity ρ(latitude, longitude, date):
///  * zonal mean: ECSS-E-ST-10-04C Annex F Eq. (F-1) (Knocke, Ries & Tapley 1988),
///    ρ̄ = a0 + c1 cos(ω (JD − t0)) P1(sin φ) + a2 P2(sin φ), a0 = 0.34, c1 = 0.10, a2 = 0.29,
///    ω = 2π/365.25 d, t0 = 1981-12-22 (JD 2444960.5); 0.195 at the equator, 0.53..0.73 at the
///    poles (the seasonal term brightens the winter hemisphere);
///  * cloud / ocean / land variation: `patches` Gaussian patches of random sign, centre and
///    amplitude (uniform in ±variation), 1σ radius patch_radius_deg, drawn once from `seed`
///    (the scenario seed) and tabulated on a 1° × 1° latitude/longitude raster (bilinear);
///  * clamped to [0.02, 0.95]. uniform ≥ 0: ρ = uniform everywhere (tests, analytic cases).
struct ReflectivityConfig {
  double a0 = 0.34, c1 = 0.10, a2 = 0.29;  //!< [-] Eq. (F-1) coefficients
  double variation = 0.15;                 //!< [-] patch amplitude bound
  int patches = 60;                        //!< [-] number of patches
  double patch_radius_deg = 10.0;          //!< [deg] 1σ angular radius of a patch
  std::uint64_t seed = 1;                  //!< patch draw
  double uniform = -1.0;                   //!< [-] ≥ 0: uniform ρ instead of the map
};

class ReflectivityMap {
 public:
  explicit ReflectivityMap(const ReflectivityConfig& cfg = {});
  /// ρ at the unit Earth-fixed direction n_E; season = cos(ω (JD − t0)) (season_cos()).
  double at(const math::Vec3d& n_E, double season) const;
  /// cos(ω (JD − t0)) of Eq. (F-1) for a UTC Julian date (day + fraction).
  static double season_cos(double jd_utc);

 private:
  ReflectivityConfig cfg_;
  std::vector<float> raster_;  //!< 181 × 361 (lat −90..90, lon −180..180 in 1° steps): ρ − c1 term
};

/// Cap grid of the visible Earth: `rings` rings of equal central angle γ from the
/// sub-satellite point to the horizon γ_h = acos(R/r) × `sectors` sectors; cell area
/// R² Δφ (cos γ0 − cos γ1), evaluated at its centre (midpoint rule). Default 24 × 48 = 1152
/// cells (2.7° × 7.5° at 630 km), of which the lit ones are returned.
class GridAlbedoModel {
 public:
  GridAlbedoModel(int rings = 24, int sectors = 48, const ReflectivityConfig& rho = {},
                  double earth_radius = 6378137.0);
  /// r_E [m], sun_hat_E unit Earth → Sun, both Earth-fixed; dcm_NE maps E components to the
  /// output frame N; e_sun [W/m^2] solar irradiance; season from ReflectivityMap::season_cos.
  /// Returns the lit cells (directions in N) and, in sum, Σ e_c ĝ_c (N) and Σ e_c.
  std::shared_ptr<AlbedoCells> evaluate(const math::Vec3d& r_E, const math::Vec3d& sun_hat_E,
                                        const math::Mat3d& dcm_NE, double e_sun, double season,
                                        AlbedoResult* sum = nullptr) const;
  int rings() const { return rings_; }
  int sectors() const { return sectors_; }

 private:
  int rings_, sectors_;
  ReflectivityMap map_;
  double radius_;
  std::vector<double> cos_phi_, sin_phi_;
};

}  // namespace adcs::sim
