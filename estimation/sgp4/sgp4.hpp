// SGP4 near-Earth propagator (no SDP4), double precision, WGS-72.
//
// Reference: D. A. Vallado, P. Crawford, R. Hujsak, T. S. Kelso, "Revisiting Spacetrack
// Report #3", AIAA 2006-6753 (2006), and F. R. Hoots, R. L. Roehrich, "Spacetrack Report
// No. 3: Models for Propagation of NORAD Element Sets" (1980). Implemented from those
// equations, including the 2006 fixes: s4/qzms24 for perigee < 156 km (20 km floor below
// 98 km), simplified drag for perigee < 220 km, cc3/xmcof dropped for e <= 1e-4, the
// 1.5e-12 guard on (1 + cos i), bounded Kepler solve (10 iterations, step limited to 0.95),
// and the decay test (error 6) on the osculating radius.
//
// init() precomputes every time-independent coefficient; propagate() is const, allocation-
// free and loop-bounded. Output frame: TEME (true equator, mean equinox of the epoch).
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "common/math/types.hpp"
#include "estimation/sgp4/tle.hpp"

namespace adcs::est {

/// SGP4 outcome. Values 1..6 are Vallado's satrec.error codes with his meanings.
enum class [[nodiscard]] Sgp4Error : std::uint8_t {
  None = 0,
  MeanEccentricity = 1,       //!< mean eccentricity >= 1 or < -0.001
  MeanMotion = 2,             //!< mean motion <= 0
  PerturbedEccentricity = 3,  //!< perturbed eccentricity outside [0,1]
  SemiLatusRectum = 4,        //!< semi-latus rectum < 0
  SubOrbitalEpoch = 5,        //!< legacy: epoch elements sub-orbital (never returned, as in 2006)
  Decayed = 6,                //!< osculating radius below one earth radius
  DeepSpace = 10,             //!< period >= 225 min: needs SDP4, not implemented
  InvalidElements = 11,       //!< elements outside SGP4's domain (e.g. e >= 1, n <= 0)
  NotInitialised = 12,        //!< propagate() before a successful init()
};

/// Short stable description for logs and telemetry.
const char* to_string(Sgp4Error e);

/// Coarse project status for an SGP4 outcome (Ok, Unsupported, InvalidArgument, Numerical,
/// NotReady, OutOfRange for decay).
Status to_status(Sgp4Error e);

class Sgp4 {
 public:
  /// Precomputes the propagator for a parsed TLE. Rejects deep-space elements (period of the
  /// un-Kozai'd mean motion >= 225 min) with DeepSpace. Like Vallado's sgp4init it then
  /// propagates to t = 0 and returns that error code; on any error the object stays
  /// uninitialised.
  [[nodiscard]] Sgp4Error init(const Tle& tle);

  /// Position [km] and velocity [km/s] in TEME at tsince_min minutes from the TLE epoch.
  /// On errors 1..4 r/v are not written; on Decayed they hold the (sub-surface) solution.
  [[nodiscard]] Sgp4Error propagate(double tsince_min, math::Vec3d& r_km,
                                    math::Vec3d& v_km_s) const;

  /// Same, at a UTC split Julian date.
  [[nodiscard]] Sgp4Error propagate_jd(double jd_day, double jd_fraction, math::Vec3d& r_km,
                                       math::Vec3d& v_km_s) const;

  bool initialised() const { return initialised_; }
  double epoch_jd_day() const { return epoch_jd_day_; }            //!< [day]
  double epoch_jd_fraction() const { return epoch_jd_fraction_; }  //!< [day]
  double mean_motion_rad_min() const { return no_; }  //!< [rad/min] un-Kozai'd (Brouwer)
  double semi_major_axis_er() const { return ao_; }   //!< [earth radii] mean, at epoch

 private:
  struct Elements {  // TLE mean elements in SGP4 units (rad, rad/min)
    double ecco, inclo, nodeo, argpo, mo, no_kozai, bstar;
  };
  struct MeanState {  // mean elements at t after secular gravity and drag
    double am, nm, em, mm, argpm, nodem;
  };
  Sgp4Error init_geometry(const Elements& el);
  void init_drag(const Elements& el);
  void init_secular_rates();
  void init_higher_order_drag();
  Sgp4Error secular(double t, MeanState& m) const;
  Sgp4Error periodics(const MeanState& m, math::Vec3d& r_km, math::Vec3d& v_km_s) const;

  bool initialised_ = false;
  bool isimp_ = false;  //!< perigee < 220 km: simplified drag (no d2..d4, t3..t5 terms)
  double epoch_jd_day_ = 0.0, epoch_jd_fraction_ = 0.0;
  // Elements and derived geometry.
  double ecco_ = 0.0, inclo_ = 0.0, nodeo_ = 0.0, argpo_ = 0.0, mo_ = 0.0, bstar_ = 0.0;
  double no_ = 0.0;  //!< [rad/min] un-Kozai'd mean motion
  double ao_ = 0.0;  //!< [er] semi-major axis
  double cosio_ = 0.0, sinio_ = 0.0, con41_ = 0.0, x1mth2_ = 0.0, x7thm1_ = 0.0;
  double omeosq_ = 0.0, rteosq_ = 0.0, posq_ = 0.0, rp_ = 0.0;
  // Drag.
  double sfour_ = 0.0, qzms24_ = 0.0, tsi_ = 0.0, eta_ = 0.0, coef_ = 0.0, coef1_ = 0.0;
  double cc1_ = 0.0, cc3_ = 0.0, cc4_ = 0.0, cc5_ = 0.0;
  double d2_ = 0.0, d3_ = 0.0, d4_ = 0.0;
  double t2cof_ = 0.0, t3cof_ = 0.0, t4cof_ = 0.0, t5cof_ = 0.0;
  // Secular rates [rad/min] and periodic coefficients.
  double mdot_ = 0.0, argpdot_ = 0.0, nodedot_ = 0.0;
  double omgcof_ = 0.0, xmcof_ = 0.0, nodecf_ = 0.0, xlcof_ = 0.0, aycof_ = 0.0;
  double delmo_ = 0.0, sinmao_ = 0.0;
  double xke_ = 0.0;        //!< [er^1.5/min] sqrt(mu) in SGP4 units
  double vkmpersec_ = 0.0;  //!< [km/s per er/min]
};

}  // namespace adcs::est
