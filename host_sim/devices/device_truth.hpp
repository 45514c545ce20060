// Contract between the simulator runner and the device models: the truth at one instant, as
// the sensor and actuator models need it. The runner fills one per board update and passes it
// to SimBoard::update_truth(); the models never see the orbit or attitude directly.
#pragma once
#include "common/math/types.hpp"

namespace adcs::sim {

struct DeviceTruth {  // the truth at one instant, as the devices need it
  double t_s = 0.0;                                //!< [s] simulation time
  math::Vec3d b_B = math::Vec3d::Zero();           //!< [T] geomagnetic field at the spacecraft, body axes (no coil/magnet field)
  math::Vec3d omega_BN_B = math::Vec3d::Zero();    //!< [rad/s] body rate relative to N, body axes
  math::Vec3d sHat_B = math::Vec3d::UnitX();       //!< [-] unit vector to the Sun, body axes
  double illumination = 1.0;                       //!< [-] 0 umbra .. 1 sunlit (conical model)
  math::Vec3d albedo_B = math::Vec3d::Zero();      //!< [W/m^2] Earth-albedo irradiance vector (direction from the Earth's lit disc centroid, magnitude = irradiance on a surface facing it); zero if not modelled
  double sun_irradiance = 1361.0;                  //!< [W/m^2] solar irradiance at the spacecraft (≈1361 × illumination / d_AU²)
};

}  // namespace adcs::sim
