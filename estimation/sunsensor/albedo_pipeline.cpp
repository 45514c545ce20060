#include "estimation/sunsensor/albedo_pipeline.hpp"

namespace adcs::est::sun {

SunVectorMeas sun_six(const SixFaceConfig& cfg, SixFaceAlgo algo, const float (&c)[kFaces]) {
  switch (algo) {
    case SixFaceAlgo::Standard: return sun_standard(cfg, c);
    case SixFaceAlgo::MaxCurrent: return sun_max_current(cfg, c);
    case SixFaceAlgo::ThreeLargest: break;
  }
  return sun_three_largest(cfg, c);
}

SunVectorMeas sun_six_compensated(const SixFaceConfig& cfg, SixFaceAlgo algo, const AlbedoConfig& alb,
                                  const float (&c)[kFaces], const AlbedoInputs& in, int iterations) {
  math::Vec3f n_B[kFaces];
  for (int f = 0; f < kFaces; ++f) n_B[f] = face_normal_B(f);
  math::Quatf q = in.q_BN;
  SunVectorMeas m;
  iterations = iterations < 0 ? 0 : (iterations > 4 ? 4 : iterations);
  for (int it = 0; it <= iterations; ++it) {
    float a[kFaces];
    (void)predict_albedo(alb, in.r_N_km, in.sHat_N, q, n_B, kFaces, a);
    float cc[kFaces];
    for (int f = 0; f < kFaces; ++f) cc[f] = c[f] - a[f];
    m = sun_six(cfg, algo, cc);
    if (m.flag != SunFlag::Ok) return m;
    q = align_sun(q, in.sHat_N, m.s_B);
  }
  return m;
}

SunVectorMeas sun_tilted_compensated(const TiltedConfig& cfg, const math::Vec3f (&n)[kTiltedCells],
                                     const AlbedoConfig& alb, const float (&c)[kTiltedCells],
                                     const AlbedoInputs& in, int iterations) {
  math::Quatf q = in.q_BN;
  SunVectorMeas m;
  iterations = iterations < 0 ? 0 : (iterations > 4 ? 4 : iterations);
  for (int it = 0; it <= iterations; ++it) {
    float a[kTiltedCells];
    (void)predict_albedo(alb, in.r_N_km, in.sHat_N, q, n, kTiltedCells, a);
    float cc[kTiltedCells];
    for (int k = 0; k < kTiltedCells; ++k) cc[k] = c[k] - a[k];
    m = sun_tilted(cfg, n, cc);
    if (m.flag != SunFlag::Ok) return m;
    q = align_sun(q, in.sHat_N, m.s_B);
  }
  return m;
}

}  // namespace adcs::est::sun
