// Sun-sensing devices of the outer faces:
//  * six photodiodes (SLCD-61N8, one per face, seed 001 Table 3.4, §3.1.3),
//  * twelve tilted coarse-sun-sensor solar cells (seed 000 §5.4: normals n1..n12, i = 11°,
//    Table 7: I_sc 121.4 mA at 0°),
//  * one solar panel per face (seed 002 §2 Eq. 1–2 sun-angle effect, seed 000 §2.2 I–V).
// Current model (seed 000 §3.8, seed 001 Eq. 4.6):
//   I = I_max [E_sun cos α·1(α ≤ 85°) + Σ_c E_c cos⁺α_c] / E_cal · (1 + k (T − T_ref))
//       + I_dark + N(0, σ)
// the albedo sum over the truth's Earth cells (albedo_on(): "grid" truth), or one term
// |E_alb| cos⁺α_alb ("face" truth, DeviceTruth::albedo_B)
// where E_sun = DeviceTruth::sun_irradiance (already 0 in umbra) and k = (dI/dT)/I_max.
#pragma once
#include <array>

#include "common/math/types.hpp"
#include "host_sim/devices/device_truth.hpp"
#include "host_sim/devices/face_thermal.hpp"
#include "host_sim/devices/rng.hpp"

namespace adcs::sim {

constexpr int kTiltedCells = 12;

struct CurrentSensorParams {
  double i_max_A = 0.0;         //!< [A] current at normal incidence and E_cal
  double e_cal_W_m2 = 1367.0;   //!< [W/m^2] calibration irradiance
  double di_dT_A_K = 0.0;       //!< [A/K] short-circuit current temperature gradient
  double t_ref_C = 28.0;        //!< [°C] reference temperature
  double i_dark_A = 0.0;        //!< [A] dark current
  double sigma_A = 0.0;         //!< [A] white current noise
  double cutoff_rad = math::deg2rad(85.0);  //!< [rad] no direct-sun current beyond (seed 000 §3.8)
};

struct PanelParams {
  double isc0_A = 0.4411;       //!< [A] seed 000 Table 3 (one cell string at 1367 W/m^2, 28 °C)
  double voc0_V = 5.2;          //!< [V] two triple-junction cells in series
  double vmpp_V = 4.6;          //!< [V]
  double impp_A = 0.42;         //!< [A]
  double v_t_V = 0.156;         //!< [V] Eq. 2 thermal-voltage term (2 cells × 3 junctions × kT/q)
  double disc_dT_A_K = 0.28e-3; //!< [A/K] seed 000 Table 3
  double dvoc_dT_V_K = -12.4e-3;//!< [V/K] 2 × −6.2 mV/K
  double t_ref_C = 28.0;        //!< [°C] seed 000 Table 3
  double e_cal_W_m2 = 1367.0;   //!< [W/m^2] seed 000 Table 3
  double v_bus_V = 4.6;         //!< [V] bus voltage the panel diode feeds
  double sigma_V = 5e-3;        //!< [V] telemetry noise
  double sigma_A = 1e-3;        //!< [A] telemetry noise
};

struct SunSensorParams {
  CurrentSensorParams photodiode{170e-6, 1361.0, 170e-6 * 0.28 / 441.1, 28.0, 1.7e-6, 0.5e-6,
                                 math::deg2rad(85.0)};
  CurrentSensorParams cell{121.4e-3, 1367.0, 0.28e-3 * 7.24 / 26.31, 28.0, 0.0, 0.104e-3 / 3.0,
                           math::deg2rad(85.0)};
  double tilt_rad = math::deg2rad(11.0);  //!< [rad] seed 000 Table 7
  PanelParams panel{};
  double temp_sigma_C = 2.0 / 3.0;        //!< [°C] temperature sensor noise (3σ = 2 °C, seed 000 §3.8)
};

/// Seed 000 §5.4 normals n1..n12 for inclination i (index 0..11 = n1..n12).
std::array<math::Vec3d, kTiltedCells> tilted_cell_normals(double tilt_rad);
/// Face (0..5, +x −x +y −y +z −z) carrying tilted cell k (0..11).
int tilted_cell_face(int k);

/// Noise-free current of one sensor with normal n at face temperature t_C.
double sensor_current(const CurrentSensorParams& p, const math::Vec3d& n, const DeviceTruth& truth, double t_C);

struct PanelReading {
  double voltage_V = 0.0;
  double current_A = 0.0;
};
/// Noise-free panel operating point (Eq. 1–2 and I = I_sc [1 − c1 (e^{V/(c2 Voc)} − 1)]).
PanelReading panel_operating_point(const PanelParams& p, double cos_sigma_eff, double t_C);

class SunSensors {
 public:
  SunSensors(const SunSensorParams& p, Rng rng);
  void update_truth(const DeviceTruth& truth) {
    truth_ = truth;
    thermal_.update(truth);
  }
  double photodiode_current_A(int face);   //!< [A] with noise
  double cell_current_A(int k);            //!< [A] with noise
  PanelReading panel(int face);            //!< with telemetry noise
  double measured_temperature_C(int face); //!< [°C] face temperature sensor
  FaceThermal& thermal() { return thermal_; }
  const SunSensorParams& params() const { return p_; }
  const std::array<math::Vec3d, kTiltedCells>& cell_normals() const { return normals_; }

 private:
  SunSensorParams p_;
  Rng rng_;
  DeviceTruth truth_{};
  FaceThermal thermal_{};
  std::array<math::Vec3d, kTiltedCells> normals_{};
};

}  // namespace adcs::sim
