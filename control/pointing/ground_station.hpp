// Ground-station tracking reference (issue H, Table H.2 presets Aalborg and Nuuk).
// R: z_R along the line of sight satellite -> site ρ = r_site − r (so +z_B, the nadir axis of
// the orbit frame, points at the site), y_R = (z_R × v)/|z_R × v|, x_R = y_R × z_R — the orbit
// frame construction of seed 001 §2.2.3 with the nadir replaced by the line of sight, so R
// equals the orbit frame when the site is at the sub-satellite point.
// Site: WGS-84 geodetic -> ECEF (estimation/frames/geodetic.hpp), ECEF -> N by GMST
// (estimation/frames/ecef.hpp, r_N = dcm_ENᵀ r_E), site velocity in N = ω⊕ ẑ × r_site_N.
// Elevation: sin el = û_N · (r − r_site)/|r − r_site|, û = geodetic up (Vallado 4th ed. §4.4,
// SEZ frame). Valid only when el ≥ the mask.
// ω_RN from the axis rates (triad.hpp, two-body acceleration); ω̇_RN by a central difference of
// ω over ±kOmegaDotStep_s with r, v and GMST propagated by a second-order Taylor step.
#pragma once
#include "common/core/status.hpp"
#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

struct GroundSite {
  float lat_rad = 0.0F;   //!< [rad] geodetic latitude, north positive
  float lon_rad = 0.0F;   //!< [rad] east longitude
  float alt_m = 0.0F;     //!< [m] height above the WGS-84 ellipsoid
  float mask_rad = 0.0F;  //!< [rad] elevation mask: invalid below

  static GroundSite aalborg(float mask_deg = 10.0F);  //!< 57.05°N 9.92°E (Table H.2)
  static GroundSite nuuk(float mask_deg = 10.0F);     //!< 64.18°N 51.72°W (Table H.2)
};

inline constexpr float kOmegaDotStep_s = 1.0F;  //!< [s] half step of the ω̇ difference

class GroundStationReference {
 public:
  /// Stores the site and precomputes its ECEF position and up vector.
  [[nodiscard]] Status configure(const GroundSite& site);
  /// Reference at nav's time; valid only if nav is valid and the elevation ≥ mask.
  /// value.elevation_rad is filled whenever nav is valid (also below the mask).
  [[nodiscard]] StampedReference evaluate(const NavInput& nav) const { return evaluate(nav, site_.mask_rad); }
  /// Same with another elevation limit (PointingTask's pre-pass: the line of sight to a site
  /// still below the mask, so the body is turned before AOS).
  [[nodiscard]] StampedReference evaluate(const NavInput& nav, float min_elevation_rad) const;
  /// Elevation [rad] of the satellite seen from the site (no validity check).
  [[nodiscard]] float elevation_rad(const Vec3f& r_N_km, float gmst_rad) const;

 private:
  bool frame(const Vec3f& r, const Vec3f& v, float gmst, Reference& ref) const;
  GroundSite site_{};
  Vec3f r_site_E_km_ = Vec3f::Zero();  //!< [km]
  Vec3f up_E_ = Vec3f::Zero();         //!< [-] geodetic up in ECEF
  bool configured_ = false;
};

}  // namespace adcs::control::pointing
