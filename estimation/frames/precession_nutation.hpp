// Precession (IAU-76) and a low-precision nutation (IAU-80, leading terms) for moving
// directions between J2000 (frame J: mean equator and equinox of J2000.0, ≈ GCRF within
// 23 mas), mean of date (M), true of date (T) and TEME (N, the project's inertial frame,
// see docs/FRAMES.md).
//
//  * Precession: Lieske et al. (1977), Vallado 4th ed. Eq. 3-88 (ζ, θ, z),
//    dcm_MJ = R3(−z) R2(θ) R3(−ζ). Checked against erfa.pmat76.
//  * Mean obliquity: IAU-76, Vallado Eq. 3-81 (erfa.obl80).
//  * Nutation: the four largest IAU-1980 terms in the form given by Meeus, "Astronomical
//    Algorithms" 2nd ed., Ch. 22 (Δψ to ~0.5", Δε to ~0.1"); checked against erfa.nut80.
//    dcm_TM = R1(−ε−Δε) R3(−Δψ) R1(ε)  (Vallado Eq. 3-86).
//  * Equation of the equinoxes: Δψ cos ε (IAU-82 form used by TEME; Vallado Eq. 3-79).
//  * TEME: dcm_NT = R3(Eq_eq) — TEME's x axis is the mean equinox projected on the true
//    equator (Vallado et al. 2006, AIAA 2006-6753 App. C; Vallado teme2eci).
// TT is used for T (Julian centuries since J2000.0).
#pragma once
#include "common/math/types.hpp"
#include "estimation/time/calendar.hpp"

namespace adcs::est {

struct Nutation {
  double dpsi;      //!< [rad] nutation in longitude Δψ
  double deps;      //!< [rad] nutation in obliquity Δε
  double eps_mean;  //!< [rad] mean obliquity of date ε
};

/// Mean obliquity of the ecliptic (IAU-76) [rad]; t_tt in Julian centuries since J2000 TT.
double mean_obliquity_rad(double t_tt);
/// Δψ, Δε (4 leading IAU-80 terms) and ε.
Nutation nutation_lowprec(double t_tt);
/// Equation of the equinoxes Δψ cos ε [rad].
double equation_of_equinoxes_rad(const Nutation& n);

/// J2000 -> mean of date: v_M = dcm_MJ * v_J (IAU-76 precession).
math::Mat3d dcm_MJ_iau76(double t_tt);
/// Mean of date -> true of date: v_T = dcm_TM * v_M.
math::Mat3d dcm_TM(const Nutation& n);
/// Mean of date -> TEME (N): dcm_NM = R3(Eq_eq) dcm_TM.
math::Mat3d dcm_NM(const JulianDate& jd_tt);
/// J2000 -> TEME (N): dcm_NJ = dcm_NM * dcm_MJ. Use its transpose for TEME -> J2000.
math::Mat3d dcm_NJ(const JulianDate& jd_tt);

}  // namespace adcs::est
