// Environment inputs of the disturbance models for one instant. The runner fills this from
// the orbit (SGP4), field (IGRF), sun/eclipse and atmosphere models; the truth model itself
// does not depend on those libraries.
#pragma once
#include "common/math/types.hpp"

namespace adcs::sim {

struct Environment {
  math::Vec3d r_N = math::Vec3d(kDefaultRadius, 0.0, 0.0);  //!< [m] position of the CoM, inertial (ECI/GCRS)
  math::Vec3d v_N = math::Vec3d::Zero();  //!< [m/s] inertial velocity of the CoM
  math::Vec3d b_N = math::Vec3d::Zero();  //!< [T] geomagnetic flux density at r_N, inertial components
  math::Vec3d sun_N = math::Vec3d::UnitX();  //!< [-] unit vector from the spacecraft to the Sun
  double sun_distance = 1.495978707e11;   //!< [m] spacecraft-to-Sun distance (scales the radiation pressure)
  double density = 0.0;                   //!< [kg/m^3] atmospheric mass density at r_N
  double illumination = 1.0;              //!< [-] fraction of the solar disc visible, 0 (umbra) .. 1 (sunlit)

  static constexpr double kDefaultRadius = 7.0e6;  //!< [m] placeholder so a default Environment is valid
};

}  // namespace adcs::sim
