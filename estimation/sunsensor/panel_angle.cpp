#include "estimation/sunsensor/panel_angle.hpp"

#include <cmath>

namespace adcs::est::sun {
namespace {

struct DiodeCoeffs {
  float c1, c2;
};

DiodeCoeffs coeffs(const PanelModel& p) {  // seed 000 §2.2 from the maximum-power point
  const float c2 = (p.vmpp_V / p.voc0_V - 1.0f) / std::log(1.0f - p.impp_A / p.isc0_A);
  const float c1 = (1.0f - p.impp_A / p.isc0_A) * std::exp(-p.vmpp_V / (c2 * p.voc0_V));
  return {c1, c2};
}

float clamp01(float x) { return x < 1e-4f ? 1e-4f : (x > 1.2f ? 1.2f : x); }

}  // namespace

float panel_current_model(const PanelModel& p, float cs, float v_V, float t_C) {
  const DiodeCoeffs k = coeffs(p);
  const float dT = t_C - p.t_ref_C;
  const float isc = p.isc0_A * cs + p.disc_dT_A_K * dT;
  const float voc = p.voc0_V + p.v_t_V * std::log(cs) + p.dvoc_dT_V_K * dT;
  if (voc <= 0.0f || isc <= 0.0f) return 0.0f;
  return isc * (1.0f - k.c1 * (std::exp(v_V / (k.c2 * voc)) - 1.0f));
}

PanelAngle panel_cos_sigma(const PanelModel& p, float v_V, float i_A, float t_C) {
  PanelAngle r;
  const float dT = t_C - p.t_ref_C;
  if (!(v_V > 0.0f)) return r;  // dark
  if (i_A < p.min_current_A) {  // diode blocked: V is V_oc (Eq. 2)
    r.cos_sigma = std::exp((v_V - p.voc0_V - p.dvoc_dT_V_K * dT) / p.v_t_V);
    r.cos_sigma = r.cos_sigma > 1.0f ? 1.0f : r.cos_sigma;
    r.cos_sigma_eq3 = r.cos_sigma;
    r.open_circuit = true;
    r.valid = true;
    return r;
  }
  const float i0 = panel_current_model(p, 1.0f, v_V, t_C);  // I_{σ=0} at V, T
  if (!(i0 > 0.0f)) return r;
  float cs = clamp01(i_A / i0);  // seed 002 Eq. 3
  r.cos_sigma_eq3 = cs;
  const DiodeCoeffs k = coeffs(p);
  for (int it = 0; it < p.newton_iters; ++it) {
    const float voc = p.voc0_V + p.v_t_V * std::log(cs) + p.dvoc_dT_V_K * dT;
    const float isc = p.isc0_A * cs + p.disc_dT_A_K * dT;
    const float e = std::exp(v_V / (k.c2 * voc));
    const float f = isc * (1.0f - k.c1 * (e - 1.0f)) - i_A;
    const float df = p.isc0_A * (1.0f - k.c1 * (e - 1.0f)) + isc * k.c1 * e * v_V * p.v_t_V / (k.c2 * voc * voc * cs);
    if (!(df > 1e-6f)) break;
    cs = clamp01(cs - f / df);
  }
  r.cos_sigma = cs > 1.0f ? 1.0f : cs;
  r.valid = true;
  return r;
}

}  // namespace adcs::est::sun
