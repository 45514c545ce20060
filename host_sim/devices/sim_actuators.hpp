// The magnetorquers shared by both ADCS boards (seed 001 §3.4, §3.5, Table H.2): nine H-bridge
// drivers, each driving one coil.
//
//   driver 1, 2, 3 = air-core set A, x, y, z     (coil index 0, 1, 2)
//   driver 4, 5, 6 = air-core set B, x, y, z     (coil index 3, 4, 5)
//   driver 7, 8, 9 = iron-core,      x, y, z     (coil index 6, 7, 8)
// (the assignment of control/bdot/scaling.hpp and docs/BDOT.md). coil index = driver − 1.
//
// Each driver is a full H-bridge on a 5 V supply driven by a PWM duty d (1/10000) far above
// the coil's L/R corner, so the coil sees its average voltage V = V_s (2 d/10000 − 1):
// 37.5 %..62.5 % = ±1.25 V, exactly the mapping of control/bdot scale(). With its enable low
// the bridge applies no drive and the current decays with τ = L/R (Table 3.8: 99 % in
// 0.33481 ms). Both boards own PWM/enable outputs; the arbitration line (driven by ADCS2)
// selects whose commands reach the coils: high -> ADCS2, low -> ADCS1 (§3.5.2).
//
// Time: every command carries the writer's board time [s]. Commands are queued and applied in
// time order when the model advances (evaluate(), field/current queries); a command older than
// the model's present time is applied at the present time.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "common/math/types.hpp"
#include "host_sim/devices/coil_model.hpp"

namespace adcs::sim {

constexpr int kNumCoils = 9;
constexpr int kNumBoards = 2;  // board 1 = ADCS1 (AVR8), board 2 = ADCS2 (ARM7)

/// Coil index (0..8) of axis (0..2) and set (0 = air A, 1 = air B, 2 = iron).
constexpr int coil_index(int axis, int set) { return 3 * set + axis; }

struct ActuatorConfig {
  std::array<CoilParams, kNumCoils> coils{};
  std::array<double, kNumCoils> coil_temp_C{};  //!< [°C] initial coil temperatures
  double supply_V = 5.0;         //!< [V] H-bridge supply (§3.4.3)
  double driver_power_W = 5e-3;  //!< [W] driver consumption while enabled (§3.4.3 worst case)
  /// Both drivers of an axis share one PWM signal (§3.4.3): a duty written to any coil of an
  /// axis applies to all three coils of that axis.
  bool shared_axis_pwm = true;
};

/// Seed configuration: Table 3.8 air coils (250 turns, 75 × 75 mm, R_293 from 15.78 mA at
/// 1.25 V and 85 °C, L from the 0.33481 ms 99 % discharge), Table 3.10 iron coils (μ_r 1000,
/// 200 turns, Ø 10 mm, 62.5 Ω series resistor, L = μ μ0 n² A / l), all at 30 °C. Geometry is
/// this project's (docs/DEVICES.md).
ActuatorConfig seed_actuator_config();

struct ActuatorOutput {
  double t_start_s = 0.0;  //!< [s] averaging window start
  double t_end_s = 0.0;    //!< [s] averaging window end
  math::Vec3d dipole_B = math::Vec3d::Zero();     //!< [A m^2] window-average dipole of all coils
  std::array<double, kNumCoils> current_avg_A{};  //!< [A] window-average current per coil
  std::array<double, kNumCoils> current_end_A{};  //!< [A] current at t_end
  std::array<double, kNumCoils> coil_power_W{};   //!< [W] window-average I²R per coil
  std::array<double, kNumCoils> driver_power_W{}; //!< [W] window-average driver consumption
  std::array<double, kNumCoils> on_fraction{};    //!< [-] fraction of the window enabled
  double coil_power_total_W = 0.0;    //!< [W]
  double driver_power_total_W = 0.0;  //!< [W]
  double total_power_W = 0.0;         //!< [W] coils + drivers (seed Table 7.1 scope)
  int controlling_board = 1;          //!< board whose commands reached the coils at t_end
};

class SimActuators {
 public:
  explicit SimActuators(const ActuatorConfig& config = seed_actuator_config(), double t0_s = 0.0);

  // --- board outputs (called by SimBoard's PWM channels / GPIO pins) ---
  void command_duty(int board, int coil, std::uint16_t duty_per_10k, double t_s);
  void command_enable(int board, int driver, bool on, double t_s);  //!< driver 1..9
  void command_arbitration(bool high, double t_s);                  //!< driven by ADCS2
  bool arbitration_line() const { return arb_requested_; }

  // --- runner ---
  /// Averages over [t_prev_end, t_prev_end + period_s] (first window starts at t0_s) and
  /// starts the next window. Call once per control period after both boards ran it.
  ActuatorOutput evaluate(double period_s);

  // --- magnetometer model ---
  /// Registers a sensor location [m, B axes]; returns its id for the fast query below.
  int register_field_point(const math::Vec3d& position_B);
  /// [T] field of all coils at registered point `point` at time t_s (advances the model).
  math::Vec3d coil_field_at_magnetometer_B(double t_s, int point);
  /// Same for an arbitrary point (slow: Biot–Savart each call).
  math::Vec3d coil_field_at_point_B(double t_s, const math::Vec3d& position_B);

  // --- state, faults ---
  double coil_current_A(int coil, double t_s);  //!< [A] at t_s (advances the model)
  void set_coil_temperature_C(int coil, double t_C);
  void set_all_coil_temperatures_C(double t_C);
  void set_coil_open(int coil, bool open);  //!< open-circuit fault injection
  void set_coil_shorted(int coil, bool shorted);  //!< short across the winding (CoilState::set_shorted)
  double coil_temperature_C(int coil) const { return temp_C_.at(static_cast<std::size_t>(coil)); }
  const ActuatorConfig& config() const { return cfg_; }
  double time_s() const { return t_state_; }

 private:
  enum class EvKind : std::uint8_t { kDuty, kEnable, kArb };
  struct Event {
    double t_s;
    std::uint64_t seq;
    EvKind kind;
    std::int8_t board;
    std::int8_t index;
    std::uint16_t value;
  };
  struct BoardOut {
    std::array<std::uint16_t, kNumCoils> duty{};
    std::array<bool, kNumCoils> enable{};
  };

  void push(const Event& e);
  void advance_to(double t_s);
  void integrate(double dt);
  void apply(const Event& e);
  void refresh_voltages();
  int controlling_board() const { return arb_line_ ? 2 : 1; }
  math::Vec3d coil_field_per_amp(int coil, const math::Vec3d& p) const;

  ActuatorConfig cfg_;
  std::array<CoilState, kNumCoils> coil_{};
  std::array<double, kNumCoils> temp_C_{};
  std::array<BoardOut, kNumBoards> out_{};
  bool arb_line_ = false;       // applied state
  bool arb_requested_ = false;  // last commanded level (what a GpioPin read returns)
  std::vector<Event> pending_;
  std::uint64_t seq_ = 0;
  double t_state_ = 0.0;
  double t_window_ = 0.0;
  std::array<double, kNumCoils> int_i_{}, int_i2_{}, int_on_{}, int_iw_{};  // int_iw_: ∫ winding current
  std::vector<std::array<math::Vec3d, kNumCoils>> points_;
};

}  // namespace adcs::sim
