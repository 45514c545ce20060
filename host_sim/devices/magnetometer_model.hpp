// Magnetometer error model (seed 001 §4.6.1, seed 000 §3.3): the field at the sensor (Earth +
// coils + permanent magnet, body axes) is rotated into the sensor frame (mounting
// displacement), multiplied by I + G (scale factor on the diagonal, misalignment off it),
// offset by a bias, perturbed by white Gaussian noise, saturated and quantised.
//
// Noise: seed 001 adds N(0, 3°) to the two spherical angles of the measured vector. Here that
// is an isotropic per-axis noise of σ = |b| sin(σ_angle): each component perpendicular to b
// then has σ/|b| = sin 3° (the seed's own §6.2.1 conversion: σ² = sin²(3°) = 0.0027 in
// unit-vector coordinates), and it has no pole singularity. noise_sigma_T > 0 replaces it by
// a fixed per-axis σ [T].
#pragma once
#include <cstdint>

#include "common/math/types.hpp"
#include "host_sim/devices/rng.hpp"

namespace adcs::sim {

struct MagnetometerParams {
  math::Mat3d dcm_SB = math::Mat3d::Identity();  //!< [-] sensor axes relative to body (mounting + displacement)
  math::Mat3d gain_G = math::Mat3d::Zero();      //!< [-] scale factor (diag) / misalignment (off-diag), seed 000 §3.3
  math::Vec3d bias_S = math::Vec3d::Zero();      //!< [T] constant bias, sensor axes
  double noise_angle_rad = math::deg2rad(3.0);   //!< [rad] angular noise σ (seed 001 §4.6.1 / Table 3.3)
  double noise_sigma_T = 0.0;                    //!< [T] fixed per-axis σ; > 0 overrides the angular noise
  double range_T = 2e-4;                         //!< [T] ±2 G full scale (Table 3.3)
  double lsb_T = 1e-7;                           //!< [T] one count (1 mG, see docs/DEVICES.md)
  math::Vec3d position_B = math::Vec3d::Zero();  //!< [m] sensor location relative to the CoM
};

/// Mounting displacement of seed 001 §4.6.1: heading (rotation about the sensor z axis) then
/// tilt (about the sensor x axis), small angles [rad]; returns dcm_SB.
math::Mat3d displacement_dcm(double heading_rad, double tilt_rad);

class MagnetometerModel {
 public:
  MagnetometerModel(const MagnetometerParams& p, Rng rng);
  /// [T] measured field in sensor axes (saturated, not quantised) for the total field b_B [T].
  math::Vec3d measure(const math::Vec3d& b_B);
  /// Sensor counts (quantised to lsb_T, saturated to ±range_T and int16).
  void measure_counts(const math::Vec3d& b_B, std::int16_t counts[3]);
  const MagnetometerParams& params() const { return p_; }
  void set_params(const MagnetometerParams& p);  //!< e.g. bias or displacement fault injection

 private:
  MagnetometerParams p_;
  math::Mat3d m_SB_;  // (I + G) dcm_SB
  Rng rng_;
};

}  // namespace adcs::sim
