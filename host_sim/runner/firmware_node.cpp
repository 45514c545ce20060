#include "host_sim/runner/firmware_node.hpp"

#include <stdexcept>
#include <type_traits>

#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "host_sim/scenario/random.hpp"

namespace adcs::sim {
namespace {

/// The firmware's view of a SimBoard: both magnetometers on the board's I2C bus at their
/// addresses, the shared per-axis PWM and the nine driver enables, the arbitration line.
fw::BoardHardware hardware(SimBoard& b) {
  fw::BoardHardware hw{b.clock(), b.arbitration()};
  for (int u = 0; u < fw::kMagUnits; ++u) {
    hw.mag_bus[u] = &b.i2c();
    hw.mag_addr7[u] = kMagAddr7[u];
  }
  for (int axis = 0; axis < 3; ++axis) hw.coils.pwm[axis] = &b.coil_pwm(axis, 0);
  for (int d = 0; d < kNumCoils; ++d) hw.coils.enable[d] = &b.driver_enable(d + 1);
  return hw;
}

template <class App>
class Node final : public FirmwareNode {
 public:
  Node(const char* name, double power_mW, const SimBoardConfig& cfg, SimActuators& act, bool detumble)
      : name_(name), power_mW_(power_mW), board_(cfg, act), hw_(hardware(board_)), app_(hw_) {
    app_.set_detumble_enabled(detumble);
    if (!ok(app_.init())) throw std::runtime_error(std::string(name) + ": init failed");
  }
  const char* name() const override { return name_; }
  SimBoard& board() override { return board_; }
  void poll_at(TimeUs t_us) override {
    board_.set_time_us(t_us);
    app_.poll_at(t_us);
  }
  const char* mode() const override { return app_.detumble_enabled() ? "detumble" : "none"; }
  drivers::ActuationWindow window() const override { return app_.detumble().hbridge().window(); }
  const fw::DetumbleTelemetry& telemetry() const override { return app_.telemetry(); }
  double board_power_mW() const override { return power_mW_; }
  std::uint32_t control_cycles() const override { return app_.counters().control_cycles; }
  fw::EstimationTask* estimation() override {  // issue G (ADCS2 only)
    if constexpr (std::is_same_v<App, fw::Adcs2App>) return &app_.estimation();
    return nullptr;
  }

 private:
  const char* name_;
  double power_mW_;
  SimBoard board_;
  fw::BoardHardware hw_;
  App app_;
};

}  // namespace

SimBoardConfig board_config(int board, const Scenario& s) {
  SimBoardConfig c = default_board_config(board, splitmix64(s.seed ^ (0x100u * static_cast<unsigned>(board))));
  const SensorErrors& e = s.sensors;
  const math::Mat3d mis =
      math::to_dcm(math::from_rotation_vector<double>(e.mag_misalignment_deg * (M_PI / 180.0)));
  for (MagnetometerParams& m : c.mag) {
    m.dcm_SB = mis * m.dcm_SB;
    m.bias_S = e.mag_bias_nT * 1e-9;
    m.noise_angle_rad = e.mag_noise_deg * (M_PI / 180.0);
    m.noise_sigma_T = e.mag_noise_nT * 1e-9;
  }
  c.gyro.bias_rad_s = e.gyro_bias_deg_s * (M_PI / 180.0);
  c.gyro.white_sigma_rad_s = e.gyro_noise_deg_s * (M_PI / 180.0);
  c.magnet_dipole_B = s.spacecraft.permanent_magnet_B;
  return c;
}

std::unique_ptr<FirmwareNode> make_firmware_node(const std::string& board, const Scenario& s,
                                                 SimActuators& act) {
  if (board == "adcs1") return std::make_unique<Node<fw::Adcs1App>>("adcs1", s.adcs1_board_mW, board_config(1, s), act, s.detumble_enabled);
  if (board == "adcs2") return std::make_unique<Node<fw::Adcs2App>>("adcs2", s.adcs2_board_mW, board_config(2, s), act, s.detumble_enabled);
  throw std::invalid_argument("unknown board '" + board + "'");
}

}  // namespace adcs::sim
