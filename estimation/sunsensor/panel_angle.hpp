// Sun angle of a body-mounted solar panel from its voltage, current and temperature
// (seed 002 §2–3, UNISAT): the I–V curve at the measured temperature gives I_{σ=0} at the
// measured voltage and σ = acos(I_σ / I_{σ=0}) (Eq. 3). The I–V model is the single-diode
// form of seed 000 §2.2 with the sun-angle effects of seed 002 Eq. 1–2:
//   I_sc(σ,T) = I_sc0 cos σ + dI_sc/dT (T − T_ref)                     (Eq. 1 + temperature)
//   V_oc(σ,T) = V_oc0 + V_T ln(cos σ) + dV_oc/dT (T − T_ref)           (Eq. 2 + temperature)
//   I(V) = I_sc [1 − c1 (exp(V / (c2 V_oc)) − 1)], c1, c2 from the maximum-power point.
// Eq. 3 ignores that V_oc (and hence the knee) moves with σ; we take it as the first guess
// and then solve I(V; cos σ, T) = I_meas for cos σ with a bounded Newton iteration.
// A panel whose V_oc is below the bus voltage is blocked by its diode (seed 002 Fig. 7):
// I = 0 and the measured voltage is V_oc, so cos σ = exp((V − V_oc0 − dV_oc/dT ΔT)/V_T)
// from Eq. 2.
#pragma once
#include <cstdint>

namespace adcs::est::sun {

struct PanelModel {
  float isc0_A = 0.4411f;         //!< [A] short-circuit current, σ = 0, T_ref, E_cal
  float voc0_V = 5.2f;            //!< [V]
  float vmpp_V = 4.6f;            //!< [V] maximum-power point
  float impp_A = 0.42f;           //!< [A]
  float v_t_V = 0.156f;           //!< [V] Eq. 2 thermal-voltage term of the string
  float disc_dT_A_K = 0.28e-3f;   //!< [A/K]
  float dvoc_dT_V_K = -12.4e-3f;  //!< [V/K]
  float t_ref_C = 28.0f;          //!< [°C]
  float min_current_A = 5e-3f;    //!< [A] below: treat as open circuit / dark
  int newton_iters = 4;           //!< bounded refinement of Eq. 3
};

struct PanelAngle {
  float cos_sigma = 0.0f;      //!< [-] cos of the sun angle (0 if dark)
  float cos_sigma_eq3 = 0.0f;  //!< [-] seed 002 Eq. 3 value alone (for comparison)
  bool open_circuit = false;   //!< derived from V_oc (Eq. 2) instead of the current
  bool valid = false;
};

/// Model current at voltage v_V for cos σ = cs and temperature t_C.
float panel_current_model(const PanelModel& p, float cs, float v_V, float t_C);

/// cos σ from one panel's telemetry.
PanelAngle panel_cos_sigma(const PanelModel& p, float v_V, float i_A, float t_C);

}  // namespace adcs::est::sun
