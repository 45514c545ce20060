#include "host_sim/devices/sim_board.hpp"

#include <stdexcept>

#include "host_sim/devices/coil_field.hpp"

namespace adcs::sim {

using math::Vec3d;

namespace {
// Seed streams of one board: independent engines per model.
enum Stream : std::uint64_t { kMag0 = 0, kMag1 = 1, kGyro = 2, kSun = 3, kAdc = 4 };
}  // namespace

SimBoardConfig default_board_config(int board, std::uint64_t seed) {
  SimBoardConfig c;
  c.board = board;
  c.seed = seed;
  c.has_attitude_sensors = board == 2;
  // ADCS PCB in the stack below the centre; ADCS1 and ADCS2 magnetometers at different spots.
  if (board == 1) {
    c.mag[0].position_B = Vec3d(0.02, 0.03, -0.03);
    c.mag[1].position_B = Vec3d(0.03, 0.02, -0.03);
  } else {
    c.mag[0].position_B = Vec3d(0.03, -0.02, -0.03);
    c.mag[1].position_B = Vec3d(0.02, -0.03, -0.03);
  }
  return c;
}

SimBoard::SimBoard(const SimBoardConfig& config, SimActuators& actuators)
    : cfg_(config),
      act_(actuators),
      adc_(16, config.afe.adc_vref_V, config.afe.adc_noise_counts, Rng(derive_seed(config.seed, kAdc))),
      gyro_(config.gyro, Rng(derive_seed(config.seed, kGyro))),
      sun_(config.sun, Rng(derive_seed(config.seed, kSun))),
      arbitration_([this](bool high) {
                     if (cfg_.board == 2) act_.command_arbitration(high, clock_.time_s());
                   },
                   [this]() { return act_.arbitration_line(); }),
      eeprom_(config.eeprom_page_size, config.eeprom_pages),
      flash_(config.flash_sector_size, config.flash_sectors),
      watchdog_(&clock_) {
  if (cfg_.board != 1 && cfg_.board != 2) throw std::invalid_argument("SimBoard: board must be 1 or 2");
  for (int i = 0; i < 2; ++i) {
    const auto u = static_cast<std::size_t>(i);
    field_point_[u] = act_.register_field_point(cfg_.mag[u].position_B);
    magnet_field_B_[u] = dipole_field(cfg_.magnet_dipole_B, cfg_.mag[u].position_B - cfg_.magnet_position_B);
    mag_[u] = std::make_unique<Hmc6343Device>(
        MagnetometerModel(cfg_.mag[u], Rng(derive_seed(cfg_.seed, i == 0 ? kMag0 : kMag1))),
        [this, i](double t_s) { return field_at_magnetometer_B(i, t_s); }, &clock_);
    i2c_.attach(kMagAddr7[u], mag_[u].get());
  }
  for (int k = 0; k < kNumCoils; ++k) {
    pwm_[static_cast<std::size_t>(k)] = SimPwmChannel(
        [this, k](std::uint16_t d) { act_.command_duty(cfg_.board, k, d, clock_.time_s()); });
    enable_[static_cast<std::size_t>(k)] = SimGpioPin(
        [this, k](bool on) { act_.command_enable(cfg_.board, k + 1, on, clock_.time_s()); }, nullptr);
  }
  if (cfg_.has_attitude_sensors) connect_adc();
}

void SimBoard::connect_adc() {
  const AnalogFrontEnd& a = cfg_.afe;
  for (int i = 0; i < 3; ++i) {
    adc_.connect(static_cast<std::uint8_t>(kAdcGyro + i), [this, i]() { return gyro_.sample_voltage(i, clock_.time_s()); });
  }
  for (int f = 0; f < kFaces; ++f) {
    adc_.connect(static_cast<std::uint8_t>(kAdcPhotodiode + f),
                 [this, f, a]() { return sun_.photodiode_current_A(f) * a.photodiode_ohm; });
    adc_.connect(static_cast<std::uint8_t>(kAdcFaceTemp + f),
                 [this, f, a]() { return a.temp_offset_V + a.temp_V_per_C * sun_.measured_temperature_C(f); });
    adc_.connect(static_cast<std::uint8_t>(kAdcPanelVoltage + f),
                 [this, f, a]() { return sun_.panel(f).voltage_V * a.panel_divider; });
    adc_.connect(static_cast<std::uint8_t>(kAdcPanelCurrent + f),
                 [this, f, a]() { return sun_.panel(f).current_A * a.panel_V_per_A; });
  }
  for (int k = 0; k < kTiltedCells; ++k) {
    adc_.connect(static_cast<std::uint8_t>(kAdcCell + k), [this, k, a]() { return sun_.cell_current_A(k) * a.cell_V_per_A; });
  }
  adc_.connect(kAdcCoilTemp, [this, a]() { return a.temp_offset_V + a.temp_V_per_C * act_.coil_temperature_C(0); });
}

hal::PwmChannel& SimBoard::coil_pwm(int axis, int coil) {
  if (axis < 0 || axis > 2 || coil < 0 || coil > 2) throw std::out_of_range("SimBoard::coil_pwm: axis 0..2, coil 0..2");
  return pwm_[static_cast<std::size_t>(coil_index(axis, coil))];
}

hal::GpioPin& SimBoard::driver_enable(int driver) {
  if (driver < 1 || driver > kNumCoils) throw std::out_of_range("SimBoard::driver_enable: driver 1..9");
  return enable_[static_cast<std::size_t>(driver - 1)];
}

hal::GpioPin& SimBoard::arbitration() { return arbitration_; }

void SimBoard::update_truth(const DeviceTruth& truth) {
  truth_ = truth;
  gyro_.set_truth(truth.omega_BN_B);
  if (cfg_.has_attitude_sensors) sun_.update_truth(truth);
}

Vec3d SimBoard::field_at_magnetometer_B(int i, double t_s) {
  const auto u = static_cast<std::size_t>(i);
  return truth_.b_B + magnet_field_B_[u] + act_.coil_field_at_magnetometer_B(t_s, field_point_[u]);
}

}  // namespace adcs::sim
