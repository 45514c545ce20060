// One ADCS board's peripherals as the firmware sees them (seed 001 §3.5.2, Fig. 3.4): the HAL
// objects backed by device models. ADCS1 (AVR8) has two magnetometers, the actuator outputs
// and its memories; ADCS2 (ARM7) additionally the gyros and sun sensors on its ADC. Both
// boards share one SimActuators (the coils) and its arbitration line.
//
// Runner loop (per step): board.set_time_us(t); board.update_truth(truth); run firmware;
// once per control period: actuators.evaluate(T) -> dipole for the truth model.
//
// I2C (7-bit): magnetometer 0 at 0x19 (HMC6343 factory 0x32/0x33), magnetometer 1 at 0x1A
// (its EEPROM address register reprogrammed to 0x34; seed 001: two per board).
// ADC channels (16 bit, 3.3 V; ADCS2 only, ADCS1 returns InvalidArgument):
//   kAdcGyro + 0..2           gyro x, y, z   V = 1.35 V + 15 mV/(°/s) · ω
//   kAdcPhotodiode + f        photodiode of face f (+x −x +y −y +z −z), V = I · 15 kΩ
//   kAdcCell + k              tilted cell n(k+1), V = I · 20 Ω
//   kAdcFaceTemp + f          face temperature, V = 0.5 V + 10 mV/°C · T
//   kAdcPanelVoltage + f      panel voltage / 2
//   kAdcPanelCurrent + f      panel current · 5 Ω
//   kAdcCoilTemp              coil temperature (air-core set, coil 0), V = 0.5 V + 10 mV/°C · T
#pragma once
#include <array>
#include <cstdint>
#include <memory>

#include "hal/adc.hpp"
#include "hal/clock.hpp"
#include "hal/gpio.hpp"
#include "hal/i2c.hpp"
#include "hal/nvm.hpp"
#include "hal/pwm.hpp"
#include "hal/watchdog.hpp"
#include "host_sim/devices/device_truth.hpp"
#include "host_sim/devices/gyro_model.hpp"
#include "host_sim/devices/hmc6343.hpp"
#include "host_sim/devices/sim_actuators.hpp"
#include "host_sim/devices/sim_adc.hpp"
#include "host_sim/devices/sim_clock.hpp"
#include "host_sim/devices/sim_eeprom.hpp"
#include "host_sim/devices/sim_flash.hpp"
#include "host_sim/devices/sim_gpio.hpp"
#include "host_sim/devices/sim_i2c.hpp"
#include "host_sim/devices/sim_watchdog.hpp"
#include "host_sim/devices/sun_sensors.hpp"

namespace adcs::sim {

constexpr std::uint8_t kAdcGyro = 0;
constexpr std::uint8_t kAdcPhotodiode = 3;
constexpr std::uint8_t kAdcCell = 9;
constexpr std::uint8_t kAdcFaceTemp = 21;
constexpr std::uint8_t kAdcPanelVoltage = 27;
constexpr std::uint8_t kAdcPanelCurrent = 33;
constexpr std::uint8_t kAdcCoilTemp = 39;
constexpr std::uint8_t kMagAddr7[2] = {0x19, 0x1A};

struct AnalogFrontEnd {
  double photodiode_ohm = 15e3;     //!< [Ω] transimpedance
  double cell_V_per_A = 20.0;       //!< [V/A] cell current amplifier
  double panel_divider = 0.5;       //!< [-] panel voltage divider
  double panel_V_per_A = 5.0;       //!< [V/A] panel current amplifier
  double temp_offset_V = 0.5;       //!< [V] temperature sensor at 0 °C
  double temp_V_per_C = 0.01;       //!< [V/°C]
  double adc_noise_counts = 1.0;    //!< [counts] ADC white noise σ
  double adc_vref_V = 3.3;          //!< [V]
};

struct SimBoardConfig {
  int board = 2;                      //!< 1 = ADCS1, 2 = ADCS2
  std::uint64_t seed = 1;             //!< all model noise derives from it
  std::array<MagnetometerParams, 2> mag{};
  GyroParams gyro{};
  SunSensorParams sun{};
  AnalogFrontEnd afe{};
  bool has_attitude_sensors = true;   //!< gyros + sun sensors (seed: ADCS2 only)
  math::Vec3d magnet_dipole_B = math::Vec3d(0.0, 0.0, -0.003);  //!< [A m^2] Table 3.6, −z (SpacecraftConfig)
  math::Vec3d magnet_position_B = math::Vec3d(-0.04, -0.04, 0.045); //!< [m] "in a corner", ≥ 5 cm from the magnetometers
  std::size_t eeprom_page_size = 64, eeprom_pages = 64;   //!< 4 KiB
  std::size_t flash_sector_size = 4096, flash_sectors = 512;  //!< 2 MiB NOR
};

/// Seed defaults for board 1 or 2 (magnetometers on the ADCS PCB near the stack centre).
SimBoardConfig default_board_config(int board, std::uint64_t seed);

class SimBoard {
 public:
  SimBoard(const SimBoardConfig& config, SimActuators& actuators);
  SimBoard(const SimBoard&) = delete;
  SimBoard& operator=(const SimBoard&) = delete;

  // --- HAL objects handed to the firmware ---
  hal::Clock& clock() { return clock_; }
  hal::I2cMaster& i2c() { return i2c_; }
  hal::Adc& adc() { return adc_; }
  SimAdc& sim_adc() { return adc_; }  //!< channel sources (fault injection)
  /// PWM of coil `coil` (0 = air A, 1 = air B, 2 = iron) on `axis` (0..2). With the seed's
  /// shared per-axis PWM (ActuatorConfig::shared_axis_pwm) any coil of an axis sets all three.
  hal::PwmChannel& coil_pwm(int axis, int coil);
  hal::GpioPin& driver_enable(int driver);  //!< driver 1..9 (sim_actuators.hpp table)
  hal::GpioPin& arbitration();              //!< ADCS2 drives it; ADCS1 writes are ignored
  hal::Nvm& eeprom() { return eeprom_; }
  hal::ExternalFlash& flash() { return flash_; }
  hal::Watchdog& watchdog() { return watchdog_; }

  // --- runner ---
  void set_time_us(TimeUs t_us) { clock_.set_time_us(t_us); }
  void update_truth(const DeviceTruth& truth);

  // --- models (inspection, fault injection) ---
  int board() const { return cfg_.board; }
  SimClock& sim_clock() { return clock_; }
  SimI2cBus& sim_i2c() { return i2c_; }
  Hmc6343Device& magnetometer(int i) { return *mag_.at(static_cast<std::size_t>(i)); }
  GyroModel& gyro() { return gyro_; }
  SunSensors& sun_sensors() { return sun_; }
  SimEeprom& sim_eeprom() { return eeprom_; }
  SimExternalFlash& sim_flash() { return flash_; }
  SimWatchdog& sim_watchdog() { return watchdog_; }
  SimActuators& actuators() { return act_; }
  /// [T] total field at magnetometer i (Earth + coils + magnet), body axes, at time t_s.
  math::Vec3d field_at_magnetometer_B(int i, double t_s);

 private:
  void connect_adc();

  SimBoardConfig cfg_;
  SimActuators& act_;
  SimClock clock_;
  SimI2cBus i2c_;
  SimAdc adc_;
  DeviceTruth truth_{};
  std::array<int, 2> field_point_{};
  std::array<math::Vec3d, 2> magnet_field_B_{};
  std::array<std::unique_ptr<Hmc6343Device>, 2> mag_;
  GyroModel gyro_;
  SunSensors sun_;
  std::array<SimPwmChannel, kNumCoils> pwm_;
  std::array<SimGpioPin, kNumCoils> enable_;
  SimGpioPin arbitration_;
  SimEeprom eeprom_;
  SimExternalFlash flash_;
  SimWatchdog watchdog_;
};

}  // namespace adcs::sim
