// Time-series log of a run (CSV, one row per outputs.log_period_s). Columns are fixed and
// documented in docs/SCENARIOS.md; numbers use printf %.9g so the text is a pure function of
// the values (bit-identical runs give byte-identical logs).
#pragma once
#include <cstdio>
#include <limits>
#include <string>

#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::sim {

inline constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

struct LogRow {
  double t_s = 0.0;
  math::Quatd q_BN;
  math::Vec3d omega_BN_B = math::Vec3d::Zero();  //!< [rad/s] (logged in deg/s)
  math::Vec3d r_N = math::Vec3d::Zero();         //!< [m] (logged in km)
  double altitude = 0.0;                          //!< [m] (logged in km)
  math::Vec3d b_B = math::Vec3d::Zero();         //!< [T] (logged in nT)
  math::Vec3d sun_B = math::Vec3d::UnitX();      //!< [-]
  double illumination = 1.0;
  math::Vec3d albedo_B = math::Vec3d::Zero();    //!< [W/m^2]
  double density = 0.0;                           //!< [kg/m^3]
  math::Vec3d tau_dist_B = math::Vec3d::Zero();  //!< [N m] (logged in nN m)
  math::Vec3d m_B = math::Vec3d::Zero();         //!< [A m^2] coil dipole, period average
  double coil_power_mW = 0.0;                     //!< coils + drivers, period average
  double board_power_mW = 0.0;
  const char* mode = "none";
  // firmware (first board in sim.boards; zeros without boards)
  math::Vec3d fw_b_B_nT = math::Vec3d::Zero();   //!< [nT] voted magnetometer field
  math::Vec3d fw_m_B_Am2 = math::Vec3d::Zero();  //!< [A m^2] commanded dipole (B-dot output)
  int fw_detumbled = 0;                          //!< detumble-done flag
  // ADCS2 estimate and pointing (the first board that has an estimator; NaN where there is none)
  math::Quatd est_q_BN{kNan, kNan, kNan, kNan};  //!< valid estimate, propagated to t_s
  double est_error_deg = kNan;                   //!< [deg] angle(estimate, truth)
  double point_error_deg = kNan;                 //!< [deg] angle(truth, reference) in POINTING
};

class CsvLog {
 public:
  /// Opens path for writing (throws std::runtime_error).
  explicit CsvLog(const std::string& path);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  void write(const LogRow& row);
  static const char* header();

 private:
  std::FILE* f_ = nullptr;
};

}  // namespace adcs::sim
