// Twelve tilted coarse-sun-sensor cells, two per face on planes inclined by ±i (seed 000
// §5.4, normals n1..n12, i = 11° in Table 7), and the cone-intersection algorithm of Grubin
// (1977) as given in seed 000 §5.4:
//   x = (cos α_i − n_i·n_j cos α_j)/(1 − (n_i·n_j)²),  y = (cos α_j − n_i·n_j cos α_i)/(1 − (n_i·n_j)²)
//   z = ±sqrt((1 − x cos α_i − y cos α_j)/(1 − (n_i·n_j)²)),  S = x n_i + y n_j + z (n_i × n_j)
// Choice of the pair: i = the brightest cell (highest SNR, seed 000 §5.4); j = the lit cell
// maximising c_j |n_i × n_j| (bright and far from parallel to n_i; the seed leaves j open).
// The ± ambiguity is resolved with all twelve cells (seed: "a third cone"): the candidate
// whose predicted cosine pattern (with the 85° cut) is closer to the measurement wins.
// Optional refinement (ours): linear least squares Σ (n_k·S − c_k)² over the cells that the
// Grubin solution predicts lit above refine_cos, then normalised; it uses every lit cell,
// not two, and so averages their noise.
#pragma once
#include "common/math/types.hpp"
#include "estimation/sunsensor/sun_types.hpp"

namespace adcs::est::sun {

constexpr int kTiltedCells = 12;

struct TiltedConfig {
  float tilt_rad = 0.19199f;  //!< [rad] i = 11° (seed 000 Table 7)
  float lit_cos = 0.0871557f;//!< [-] cos 85°
  float eclipse_cos = 0.3f;   //!< [-] max c below: eclipse
  float refine_cos = 0.15f;   //!< [-] cells used by the least-squares refinement
  bool refine = true;
  float sigma_rad = 0.0175f;  //!< [rad] declared 1σ
};

/// Seed 000 §5.4 normals n1..n12 (index 0..11) for inclination tilt_rad.
void tilted_normals(float tilt_rad, math::Vec3f (&n)[kTiltedCells]);

/// Grubin's two cone intersections; false if the cones do not meet (negative radicand,
/// clamped to 0 when only rounding makes it negative) or n_i ∥ n_j.
bool grubin(const math::Vec3f& n_i, float c_i, const math::Vec3f& n_j, float c_j,
            math::Vec3f& s_plus, math::Vec3f& s_minus);

/// Sun vector from twelve normalised cell cosines (albedo already subtracted if compensated).
SunVectorMeas sun_tilted(const TiltedConfig& cfg, const math::Vec3f (&n)[kTiltedCells],
                         const float (&c)[kTiltedCells]);

}  // namespace adcs::est::sun
