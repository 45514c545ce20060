// Analog rate gyros through the board ADC (ADCS2: IDG-1215 x/y + ISZ-1215 z, seed 001
// Table 3.5; device model host_sim/devices/gyro_model.hpp, channels sim_board.hpp kAdcGyro).
//   V = counts · V_ref / (2^bits − 1)                         (hal::Adc, sim_adc.hpp)
//   ω_S = (V − V0(T)) / S(T),  V0(T) = V0 + dV0/dT (T − T_ref),  S(T) = S (1 + k_S (T − T_ref))
//   ω_B[i] = sign[i] · ω_S[axis[i]]                           (mounting, signed permutation)
// Temperature compensation (null drift and sensitivity coefficient) per axis; a non-finite
// temperature skips it (flag in the sample). A channel read error, a voltage within
// rail_margin of 0 V or V_ref, or |ω| beyond the range invalidates that axis (and the sample).
// Float: ADCS2 only (library adcs_drivers_float).
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "common/math/types.hpp"
#include "hal/adc.hpp"

namespace adcs::drivers {

struct AnalogGyroConfig {
  std::uint8_t channel[3] = {0, 1, 2};           //!< ADC channel of sensor axis 0..2
  float zero_rate_V[3] = {1.35f, 1.35f, 1.35f};  //!< [V] null offset at t_ref_C (docs/DEVICES.md)
  float sensitivity_V_per_rad_s[3] = {0.85944f, 0.85944f, 0.85944f};  //!< [V/(rad/s)] 15 mV/(°/s)
  float null_drift_V_per_K[3] = {0.0f, 0.0f, 0.0f};   //!< [V/K] dV0/dT (calibration)
  float sensitivity_tc_per_K[3] = {0.0f, 0.0f, 0.0f}; //!< [1/K] relative dS/dT (calibration)
  float t_ref_C = 25.0f;                         //!< [°C] calibration temperature
  float range_rad_s = 1.1670f;  //!< [rad/s] 67 °/s full scale (Table 3.5) less 0.13 °/s: at the clamp = saturated
  float rail_margin_V = 0.01f;                   //!< [V] readings this close to a rail: invalid
  std::uint8_t axis[3] = {0, 1, 2};              //!< body axis i reads sensor axis axis[i]
  std::int8_t sign[3] = {1, 1, 1};
};

struct GyroFaults {
  std::uint32_t read_errors = 0;  //!< hal::Adc::read failures
  std::uint32_t rail = 0;         //!< voltage at a rail (open/shorted output)
  std::uint32_t range = 0;        //!< |ω| beyond the range (saturated)
  std::uint32_t samples = 0;      //!< valid samples
};

struct GyroSample {
  math::Vec3f omega_B = math::Vec3f::Zero();  //!< [rad/s] body axes, bias NOT removed
  std::uint8_t axis_valid = 0;                //!< bit i: body axis i valid
  std::uint8_t axis_read = 0;                 //!< bit i: body axis i read (ADC ok, not at a rail)
  std::uint8_t axis_saturated = 0;            //!< bit i: body axis i |ω| at or beyond the range
  std::uint16_t counts[3] = {0, 0, 0};        //!< [counts] raw ADC of body axis i (FDI stuck check)
  bool temp_compensated = false;
};

class AnalogGyro {
 public:
  /// adc nullptr: gyros not fitted (every read invalid).
  AnalogGyro(hal::Adc* adc, const AnalogGyroConfig& cfg) : adc_(adc), cfg_(cfg) {}
  /// Reads the three channels now; temp_C [°C] of the gyro (NaN: no compensation).
  Stamped<GyroSample> read(TimeUs t_us, float temp_C);
  /// Voltage → rate of sensor axis a (0..2) at temperature temp_C (pure; tests, calibration).
  float rate_from_voltage(int a, float v, float temp_C) const;
  const GyroFaults& faults() const { return faults_; }
  const AnalogGyroConfig& config() const { return cfg_; }

 private:
  hal::Adc* adc_;
  AnalogGyroConfig cfg_;
  GyroFaults faults_{};
};

}  // namespace adcs::drivers
