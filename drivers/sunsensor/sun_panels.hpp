// The six side-panel sun-sensor channels of ADCS2 (seed 001 §3.1.3 photodiodes SLCD-61N8,
// one per face; connector Table H.6: enable lines SUN_EN1..6, SPI/I2C to the panel ADCs).
// The panel ADCs are seen through hal::Adc (host_sim: the board ADC channels kAdcPhotodiode + f
// and kAdcFaceTemp + f of sim_board.hpp; on hardware an SPI/I2C ADC adapter implementing
// hal::Adc). Per face f (0..5 = +x −x +y −y +z −z):
//   I_f = V_f / R_TIA        (transimpedance, 15 kΩ)
//   T_f = (V_T − V_T0) / k_T  (temperature sensor 0.5 V + 10 mV/°C)
// A face with a disabled panel (enable line low), a read error or a saturated photodiode
// channel is invalid; the temperature alone failing leaves the current valid (T = NaN).
// Float: ADCS2 only (library adcs_drivers_float). Conditioning (dark current, temperature,
// normalisation) is estimation/sunsensor/current_cal.hpp.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "hal/adc.hpp"
#include "hal/gpio.hpp"

namespace adcs::drivers {

inline constexpr int kSunFaces = 6;

struct SunPanelsConfig {
  std::uint8_t pd_channel[kSunFaces] = {3, 4, 5, 6, 7, 8};        //!< photodiode ADC channels
  std::uint8_t temp_channel[kSunFaces] = {21, 22, 23, 24, 25, 26}; //!< face temperature channels
  float transimpedance_ohm = 15e3f;   //!< [Ω] photodiode amplifier
  float temp_offset_V = 0.5f;         //!< [V] temperature sensor output at 0 °C
  float temp_V_per_C = 0.01f;         //!< [V/°C]
  float sat_margin_V = 0.01f;         //!< [V] photodiode reading this close to V_ref: saturated
  hal::GpioPin* enable[kSunFaces] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};  //!< SUN_EN1..6 (nullptr: always on)
};

struct SunPanelsSample {
  float i_A[kSunFaces] = {0, 0, 0, 0, 0, 0};  //!< [A] photodiode currents
  float t_C[kSunFaces] = {0, 0, 0, 0, 0, 0};  //!< [°C] face temperatures (NaN if unread)
  std::uint8_t valid_mask = 0;                //!< bit f: current of face f valid
  std::uint8_t saturated_mask = 0;            //!< bit f: photodiode at the ADC rail
};

struct SunPanelsFaults {
  std::uint32_t read_errors = 0;
  std::uint32_t saturated = 0;
  std::uint32_t disabled = 0;
  std::uint32_t samples = 0;  //!< reads with all six faces valid
};

class SunPanels {
 public:
  /// adc nullptr: sun sensors not fitted (every read invalid).
  SunPanels(hal::Adc* adc, const SunPanelsConfig& cfg) : adc_(adc), cfg_(cfg) {}
  /// Drives the enable lines (SUN_EN1..6) of the faces in mask (bit f).
  void enable(std::uint8_t mask);
  /// Reads all faces now; valid when all six currents are valid.
  Stamped<SunPanelsSample> read(TimeUs t_us);
  const SunPanelsFaults& faults() const { return faults_; }

 private:
  bool volts(std::uint8_t ch, float& v);

  hal::Adc* adc_;
  SunPanelsConfig cfg_;
  std::uint8_t enabled_ = 0x3F;
  SunPanelsFaults faults_{};
};

}  // namespace adcs::drivers
