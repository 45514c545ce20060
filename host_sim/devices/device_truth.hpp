// Contract between the simulator runner and the device models: the truth at one instant, as
// the sensor and actuator models need it. The runner fills one per board update and passes it
// to SimBoard::update_truth(); the models never see the orbit or attitude directly.
#pragma once
#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "common/math/types.hpp"

namespace adcs::sim {

/// Earth albedo as separate directional sources (Bhanderi & Bak, AIAA 2005-6465; seed 001
/// Eq. 4.5): cell c, lit and visible, gives irradiance e_W_m2[c] on a plate facing it from the
/// unit direction g_N[c] (spacecraft → cell, frame N). A sensor with outward normal n_N sees
/// Σ_c e_c max(0, n_N·g_c) (seed 001 Eq. 4.6: each cell with its own cosine, the sensor's
/// horizon cutting the Earth disc). Built by host_sim/env/albedo.hpp (GridAlbedoModel).
struct AlbedoCells {
  std::vector<math::Vec3d> g_N;  //!< [-] unit spacecraft → cell, frame N
  std::vector<double> e_W_m2;    //!< [W/m^2] irradiance of each cell on a plate facing it
};

struct DeviceTruth {  // the truth at one instant, as the devices need it
  double t_s = 0.0;                                //!< [s] simulation time
  math::Vec3d b_B = math::Vec3d::Zero();           //!< [T] geomagnetic field at the spacecraft, body axes (no coil/magnet field)
  math::Vec3d omega_BN_B = math::Vec3d::Zero();    //!< [rad/s] body rate relative to N, body axes
  math::Vec3d sHat_B = math::Vec3d::UnitX();       //!< [-] unit vector to the Sun, body axes
  double illumination = 1.0;                       //!< [-] 0 umbra .. 1 sunlit (conical model)
  math::Vec3d albedo_B = math::Vec3d::Zero();      //!< [W/m^2] Earth-albedo irradiance vector (direction from the Earth's lit disc centroid, magnitude = irradiance on a surface facing it); zero if not modelled
  double sun_irradiance = 1361.0;                  //!< [W/m^2] solar irradiance at the spacecraft (≈1361 × illumination / d_AU²)
  //! Per-cell albedo (frame N) and the attitude to take sensor normals there; null: the
  //! single-direction albedo_B ("face" model, or albedo not modelled).
  std::shared_ptr<const AlbedoCells> albedo_cells;
  math::Mat3d dcm_BN = math::Mat3d::Identity();    //!< [-] truth attitude, v_B = dcm_BN v_N
};

/// [W/m^2] Albedo irradiance on a sensor with outward unit normal n_B (body axes): the
/// per-cell sum when the truth has cells, else max(0, n_B·albedo_B).
inline double albedo_on(const DeviceTruth& t, const math::Vec3d& n_B) {
  if (!t.albedo_cells) return std::max(0.0, n_B.dot(t.albedo_B));
  const math::Vec3d n_N = t.dcm_BN.transpose() * n_B;
  const AlbedoCells& c = *t.albedo_cells;
  double sum = 0.0;
  for (std::size_t k = 0; k < c.g_N.size(); ++k) sum += c.e_W_m2[k] * std::max(0.0, n_N.dot(c.g_N[k]));
  return sum;
}

}  // namespace adcs::sim
