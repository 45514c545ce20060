// HMC6343-like magnetometer on the simulated I2C bus (seed 001 Table 3.3; command set of the
// Honeywell HMC6343 datasheet: factory address 0x32 write / 0x33 read = 0x19 7-bit).
//
// Protocol (each command is one I2C write; data-returning commands are followed by a read):
//   0x40 post accel    -> 6 bytes Ax, Ay, Az (int16 MSB first; 0: free fall in orbit)
//   0x45 post mag      -> 6 bytes Mx, My, Mz (int16 MSB first, MagnetometerParams::lsb_T per count)
//   0x50 post heading  -> 6 bytes heading (0..3600), pitch, roll (int16 tenths of a degree)
//   0x55 post tilt     -> 6 bytes pitch, roll, temperature (tenths of a degree / °C)
//   0x65 post OM1      -> 1 byte operational mode register 1
//   0x75 run mode, 0x76 standby, 0x83 sleep, 0x84 exit sleep (-> standby), 0x82 reset
//   0xE1 rr            -> read EEPROM register rr (1 byte); 0xF1 rr vv: write EEPROM register
// The data are sampled when the command is written (the measurement window of seed 001
// §3.4.3 therefore matters) and may be read `response_delay_us` later (seed: 1 ms); an earlier
// read, any command in sleep except 0x84, or a failed device is NACKed (Status::Io).
#pragma once
#include <array>
#include <cstdint>
#include <functional>

#include "common/math/types.hpp"
#include "host_sim/devices/magnetometer_model.hpp"
#include "host_sim/devices/sim_clock.hpp"
#include "host_sim/devices/sim_i2c.hpp"

namespace adcs::sim {

namespace hmc6343 {
constexpr std::uint8_t kAddr7 = 0x19;  //!< 0x32 >> 1
constexpr std::uint8_t kPostAccel = 0x40;
constexpr std::uint8_t kPostMag = 0x45;
constexpr std::uint8_t kPostHeading = 0x50;
constexpr std::uint8_t kPostTilt = 0x55;
constexpr std::uint8_t kPostOpMode1 = 0x65;
constexpr std::uint8_t kRunMode = 0x75;
constexpr std::uint8_t kStandbyMode = 0x76;
constexpr std::uint8_t kReset = 0x82;
constexpr std::uint8_t kSleep = 0x83;
constexpr std::uint8_t kExitSleep = 0x84;
constexpr std::uint8_t kEepromRead = 0xE1;
constexpr std::uint8_t kEepromWrite = 0xF1;
/// Decode one big-endian int16 of a response.
constexpr std::int16_t be16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((p[0] << 8) | p[1]));
}
}  // namespace hmc6343

class Hmc6343Device final : public I2cDevice {
 public:
  enum class Mode : std::uint8_t { kRun, kStandby, kSleep };
  /// Total field at the sensor, body axes [T], at time t [s] (Earth + coils + magnet).
  using FieldSource = std::function<math::Vec3d(double t_s)>;

  Hmc6343Device(MagnetometerModel model, FieldSource field, const SimClock* clock);

  bool on_write(const std::uint8_t* data, std::size_t len) override;
  bool on_read(std::uint8_t* data, std::size_t len) override;

  void set_failed(bool failed) { failed_ = failed; }  //!< dead device: NACKs everything
  void set_response_delay_us(std::uint32_t us) { delay_us_ = us; }
  void set_temperature_C(double t_C) { temp_C_ = t_C; }
  Mode mode() const { return mode_; }
  MagnetometerModel& model() { return model_; }
  std::uint64_t samples() const { return samples_; }

 private:
  void post_mag(double t_s);
  void respond(const std::int16_t v[3]);

  MagnetometerModel model_;
  FieldSource field_;
  const SimClock* clock_;
  std::array<std::uint8_t, 256> eeprom_{};
  std::array<std::uint8_t, 6> resp_{};
  std::size_t resp_len_ = 0;
  TimeUs ready_us_ = 0;
  std::uint32_t delay_us_ = 1000;
  std::int16_t last_mag_[3] = {0, 0, 0};
  Mode mode_ = Mode::kRun;
  double temp_C_ = 20.0;
  bool failed_ = false;
  std::uint64_t samples_ = 0;
};

}  // namespace adcs::sim
