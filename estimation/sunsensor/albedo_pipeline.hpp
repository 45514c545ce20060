// Albedo-compensated sun vectors (albedo_onboard.hpp): predict, subtract, solve, re-align
// the attitude estimate to the result and repeat `iterations` times (1 = "iterate once").
#pragma once
#include "estimation/sunsensor/albedo_onboard.hpp"
#include "estimation/sunsensor/six_face_sun.hpp"
#include "estimation/sunsensor/tilted_cell_sun.hpp"

namespace adcs::est::sun {

enum class SixFaceAlgo : std::uint8_t { ThreeLargest = 0, Standard, MaxCurrent };

struct AlbedoInputs {
  math::Vec3f r_N_km = math::Vec3f::Zero();  //!< [km] onboard orbit position (SGP4), frame N
  math::Vec3f sHat_N = math::Vec3f::UnitX(); //!< [-] onboard Sun direction, frame N
  math::Quatf q_BN;                          //!< current attitude estimate
};

SunVectorMeas sun_six(const SixFaceConfig& cfg, SixFaceAlgo algo, const float (&c)[kFaces]);

SunVectorMeas sun_six_compensated(const SixFaceConfig& cfg, SixFaceAlgo algo, const AlbedoConfig& alb,
                                  const float (&c)[kFaces], const AlbedoInputs& in, int iterations = 1);

SunVectorMeas sun_tilted_compensated(const TiltedConfig& cfg, const math::Vec3f (&n)[kTiltedCells],
                                     const AlbedoConfig& alb, const float (&c)[kTiltedCells],
                                     const AlbedoInputs& in, int iterations = 1);

}  // namespace adcs::est::sun
