#include "estimation/sunsensor/current_cal.hpp"

namespace adcs::est::sun {

NormalisedCurrent normalise_current(const ChannelCal& cal, float i_A, float t_C, TempModel model) {
  NormalisedCurrent r;
  r.saturated = i_A >= cal.i_sat_A;
  const float dT = t_C - cal.t_ref_C;
  float i = i_A - cal.i_dark_A;  // seed 001 §3.1.3
  if (model == TempModel::Additive) {
    i -= cal.di_dT_A_K * dT;  // inverse of seed 000 §3.8 I_T = I + dI/dT (T − T_ref)
  } else {
    const float g = 1.0f + cal.di_dT_A_K / cal.i_max_A * dT;
    i = g > 0.1f ? i / g : i;
  }
  r.c = i / cal.i_max_A;
  return r;
}

}  // namespace adcs::est::sun
