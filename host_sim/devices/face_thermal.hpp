// First-order thermal model of the six outer faces (a reduced form of seed 000 §3.9): each face
// is one node, C dT/dt = α A (E_sun cos⁺θ + E_alb,f + q_IR) − ε A σ (T⁴ − T0⁴)
//                        + G (T_int − T), with the interior held at T_int.
// Integrated with explicit sub-steps of at most max_step_s. Face order +x, −x, +y, −y, +z, −z.
#pragma once
#include <array>

#include "common/math/types.hpp"
#include "host_sim/devices/device_truth.hpp"

namespace adcs::sim {

constexpr int kFaces = 6;

/// Outward unit normal of face f (0..5: +x, −x, +y, −y, +z, −z).
math::Vec3d face_normal(int f);

struct FaceThermalParams {
  double area_m2 = 0.01;          //!< [m^2] face area (10 × 10 cm)
  double heat_capacity_J_K = 30;  //!< [J/K] panel + cells
  double absorptivity = 0.7;      //!< [-] effective α (net of the power the cells convert)
  double emissivity = 0.85;       //!< [-]
  double coupling_W_K = 0.2;      //!< [W/K] conduction to the interior
  double interior_K = 293.15;     //!< [K] interior temperature
  double earth_ir_W_m2 = 0.0;     //!< [W/m^2] Earth IR flux absorbed by every face (0: off)
  double initial_K = 293.15;      //!< [K]
  double max_step_s = 5.0;        //!< [s] explicit sub-step
  double albedo_refresh_s = 1.0;  //!< [s] per-cell albedo: face sums refreshed at most this often
};

class FaceThermal {
 public:
  explicit FaceThermal(const FaceThermalParams& p = {});
  /// Integrates from the last truth time to truth.t_s (first call only sets the time).
  void update(const DeviceTruth& truth);
  double temperature_K(int face) const { return t_K_[static_cast<std::size_t>(face)]; }
  double temperature_C(int face) const { return temperature_K(face) - 273.15; }
  void set_temperature_K(int face, double t_K) { t_K_[static_cast<std::size_t>(face)] = t_K; }

 private:
  FaceThermalParams p_;
  std::array<double, kFaces> t_K_{};
  double t_s_ = 0.0;
  bool started_ = false;
  std::array<double, kFaces> alb_W_m2_{};                //!< [W/m^2] albedo on each face
  std::shared_ptr<const AlbedoCells> alb_cells_;         //!< cells alb_W_m2_ was summed from
  double alb_t_s_ = -1e300;                               //!< [s] time of that sum
};

}  // namespace adcs::sim
