// One magnetorquer coil behind one H-bridge driver: resistance vs temperature (seed 001
// Eq. 4.7 plus a series resistor, Tables 3.8/3.10), first-order L/R current response, and the
// exact integrals of i and i² over a constant-voltage interval (for period-averaged dipole and
// I²R power).
#pragma once
#include "common/math/types.hpp"

namespace adcs::sim {

enum class CoilKind { kAirCore, kIronCore };

struct CoilParams {
  CoilKind kind = CoilKind::kAirCore;
  double dipole_per_amp = 0.0;  //!< [A m^2 / A] n_w A (air) or μ_r n_w A (iron, seed §3.4.3 sizing)
  double r293_ohm = 0.0;        //!< [Ω] wire resistance at 293 K (Eq. 4.7)
  double alpha_per_K = 3.93e-3; //!< [1/K] copper resistivity temperature coefficient
  double r_ext_ohm = 0.0;       //!< [Ω] temperature-independent series resistor (Table 3.10)
  double inductance_H = 0.0;    //!< [H] coil inductance (L/R response)
  double turns = 0.0;           //!< [-] n_w
  double side_m = 0.0;          //!< [m] square side (air core, Biot–Savart); 0: point dipole
  math::Vec3d axis_B = math::Vec3d::UnitX();  //!< [-] unit normal (dipole direction for +current)
  math::Vec3d centre_B = math::Vec3d::Zero(); //!< [m] coil centre relative to the CoM
};

/// [Ω] total resistance at t_C [°C]: R_293 (1 + α (T − 293 K)) + R_ext (Eq. 4.7).
double coil_resistance(const CoilParams& p, double t_C);

/// Current state of one coil; the drive voltage is piecewise constant between events.
class CoilState {
 public:
  void configure(const CoilParams& p, double t_C);
  void set_temperature_C(double t_C);
  void set_voltage(double v) { v_ = open_ ? 0.0 : v; }
  void set_open(bool open);  //!< open-circuit fault: no current
  /// Short circuit across the winding at the coil terminals: the driver current bypasses the
  /// turns (no field, no dipole) through kShortOhm (+ the series resistor).
  void set_shorted(bool shorted);
  bool shorted() const { return shorted_; }
  /// [A] current through the turns (0 when shorted): what makes the field.
  double winding_current() const { return shorted_ ? 0.0 : i_; }
  static constexpr double kShortOhm = 2.0;  //!< [Ω] leads and bridge on-resistance (project value)
  double voltage() const { return v_; }
  double current() const { return i_; }
  double resistance() const { return r_; }
  double tau() const { return tau_; }
  /// Advance by dt [s] at the present voltage; adds ∫i dt and ∫i² dt over the step.
  void advance(double dt, double& int_i, double& int_i2);
  /// Current after dt [s] without changing the state.
  double current_after(double dt) const;

 private:
  CoilParams p_{};
  double r_ = 1.0;
  double tau_ = 0.0;
  double v_ = 0.0;
  double i_ = 0.0;
  bool open_ = false;
  bool shorted_ = false;
  double t_C_ = 20.0;
};

}  // namespace adcs::sim
