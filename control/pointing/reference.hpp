// Pointing references: the common output type and the navigation input (issue H).
// A reference frame R is given by q_RN (attitude of R relative to N = TEME, convention of
// common/math/quaternion.hpp), its rate omega_RN_R and rate derivative, in R components.
// The controller drives the body frame B onto R (q_BR -> identity).
#pragma once
#include "common/core/stamped.hpp"
#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::control::pointing {

using math::Mat3f;
using math::Quatf;
using math::Vec3f;

struct Reference {
  Quatf q_RN{};                                 //!< attitude of R relative to N (TEME)
  Vec3f omega_RN_R = Vec3f::Zero();             //!< [rad/s] rate of R rel. N, R components
  Vec3f omega_dot_RN_R = Vec3f::Zero();         //!< [rad/s²] d/dt of omega_RN_R
  float elevation_rad = 0.0F;                   //!< [rad] ground-station references only
};

/// Stamped reference: valid = false when the reference is not defined (bad input, target
/// below the elevation mask, Sun unknown); the controller then must not use it.
using StampedReference = Stamped<Reference>;

/// Navigation input, all in N = TEME of date (from the onboard SGP4, docs/FRAMES.md).
struct NavInput {
  Vec3f r_N_km = Vec3f::Zero();    //!< [km] position
  Vec3f v_N_km_s = Vec3f::Zero();  //!< [km/s] velocity (inertial)
  float gmst_rad = 0.0F;           //!< [rad] GMST of the same instant (estimation/time/gmst.hpp)
  Vec3f sun_N = Vec3f::Zero();     //!< [-] unit vector Earth -> Sun (estimation/sun)
  bool sun_valid = false;          //!< sun_N is usable
  TimeUs t_us = 0;                 //!< [us] time the orbit state refers to
  bool valid = false;              //!< r_N_km, v_N_km_s and gmst_rad are usable
};

inline constexpr float kMuEarthKm3 = 398600.4418F;  //!< [km³/s²] (WGS-84 / EGM-96 GM)

}  // namespace adcs::control::pointing
