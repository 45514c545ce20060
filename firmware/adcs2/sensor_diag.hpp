// ADCS2 DIAGNOSTICS sensor checks (issue F deliverable 4, seed 001 §3.6.1 DIAGNOSTICS "sensor
// tests"; docs/MODES.md "DIAGNOSTICS sensor checks"). Fed once per control period of the 3 s
// sensor window (ModeCore::kDiagSamples) with the gyro sample (drivers/gyro/analog_gyro.hpp) and
// one sun-panel read (drivers/sunsensor/sun_panels.hpp); the verdict goes to
// ModeCore::sensor_diag (bits DiagGyroBits / DiagSunBits, firmware/common/mode_core.hpp).
//
// Gyro (per body axis, seed 001 Table 3.5 IDG-1215/ISZ-1215, 0.2 °/s noise §4.6.3):
//  * unreadable: the axis not read (ADC error, output at a rail) in more than half the samples;
//  * null offset: |mean ω| > kRateGuard + kOffsetTol. ω is (V − V0)/S with the calibrated null
//    V0, so the mean is rate + offset error; the satellite may rotate, so the bound adds the
//    rate guard (30 °/s: tumbling up to that rate per axis after deployment passes) to the
//    offset tolerance (5 °/s = 75 mV of null shift). Choice documented in docs/MODES.md: the
//    alternative (rate implied by successive magnetometer vectors) has ~2 °/s 1σ over 3 s with
//    the seed's 3° magnetometer noise and does not see the rate along B;
//  * noise: σ̂² = mean(d2²)/6 over the window (second differences: a smooth rate, also a
//    tumble, adds ≈ 0) above (3 σ_datasheet)² = (0.6 °/s)²;
//  * stuck: raw counts within ±kStuckTolCounts over the whole window (a frozen output read
//    through the ADC's 1-count noise; a healthy axis has 60 counts σ).
// Sun panels (per face, seed 001 §3.1.3 SLCD-61N8, i_max 170 µA, dark 1.7 µA):
//  * unreadable: the face's reads fail (bus) in more than half the samples;
//  * range: saturated at the ADC rail or above 1.5 i_max in more than half the samples;
//  * temperature: unreadable or outside [−80, 120] °C in more than half the samples;
//  * too many lit: more than 3 faces above dark + kLitX in more than half the samples (any
//    direct-sun direction lights at most 3 faces; kLitX = 0.5 i_max leaves room for albedo
//    on the Earth-facing faces); in eclipse every face is near dark, which passes;
//  * sum: Σ I_f above √3 i_max (three faces lit by the Sun at most) + kAlbedoAllowance·i_max
//    + 6 dark, in more than half the samples.
// Float: ADCS2 only.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "drivers/gyro/analog_gyro.hpp"
#include "drivers/sunsensor/sun_panels.hpp"
#include "firmware/common/mode_core.hpp"

namespace adcs::fw {

struct SensorDiagConfig {
  float rate_guard_rad_s = 0.5236f;      //!< [rad/s] 30 °/s
  float offset_tol_rad_s = 0.08727f;     //!< [rad/s] 5 °/s
  float noise_sigma_max_rad_s = 0.01047f;//!< [rad/s] 3 × 0.2 °/s
  std::int32_t stuck_tol_counts = 4;     //!< [counts]
  float i_max_A = 170e-6f;               //!< [A] photodiode at normal incidence (EstimationConfig::photodiode_cal)
  float i_dark_A = 1.7e-6f;              //!< [A]
  float lit_x_frac = 0.5f;               //!< [-] of i_max above dark: "lit"
  float albedo_allowance_frac = 0.7f;    //!< [-] of i_max added to the sum bound
  float t_min_C = -80.0f, t_max_C = 120.0f;  //!< [°C] plausible face temperatures
};

class SensorDiag {
 public:
  explicit SensorDiag(const SensorDiagConfig& c = {}) : cfg_(c) {}
  void start();
  void gyro(const Stamped<drivers::GyroSample>& g);
  void sun(const Stamped<drivers::SunPanelsSample>& s);
  /// The verdict over the samples so far (bit kDiagGyroRan / kDiagSunRan only with samples).
  SensorDiagResult result() const;
  int gyro_samples() const { return g_n_; }
  int sun_samples() const { return s_n_; }

 private:
  SensorDiagConfig cfg_;
  int g_n_ = 0;
  int g_read_[3] = {0, 0, 0};
  int g_used_[3] = {0, 0, 0};
  float g_sum_[3] = {0, 0, 0};
  float g_d2sq_[3] = {0, 0, 0};
  int g_d2n_[3] = {0, 0, 0};
  float g_prev_[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  int g_have_[3] = {0, 0, 0};
  std::int32_t g_cmin_[3] = {0, 0, 0}, g_cmax_[3] = {0, 0, 0};
  int s_n_ = 0;
  int s_bad_read_[drivers::kSunFaces] = {};
  int s_bad_range_[drivers::kSunFaces] = {};
  int s_bad_temp_[drivers::kSunFaces] = {};
  int s_many_lit_ = 0;
  int s_sum_high_ = 0;
};

}  // namespace adcs::fw
