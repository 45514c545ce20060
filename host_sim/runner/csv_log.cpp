#include "host_sim/runner/csv_log.hpp"

#include <cmath>
#include <stdexcept>

namespace adcs::sim {

const char* CsvLog::header() {
  return "t_s,q_BN_w,q_BN_x,q_BN_y,q_BN_z,omega_BN_B_x_deg_s,omega_BN_B_y_deg_s,omega_BN_B_z_deg_s,"
         "rate_deg_s,r_N_x_km,r_N_y_km,r_N_z_km,altitude_km,b_B_x_nT,b_B_y_nT,b_B_z_nT,"
         "sun_B_x,sun_B_y,sun_B_z,illumination,albedo_B_x_W_m2,albedo_B_y_W_m2,albedo_B_z_W_m2,"
         "density_kg_m3,tau_dist_B_x_nNm,tau_dist_B_y_nNm,tau_dist_B_z_nNm,m_B_x_Am2,m_B_y_Am2,"
         "m_B_z_Am2,coil_power_mW,board_power_mW,mode,fw_b_B_x_nT,fw_b_B_y_nT,fw_b_B_z_nT,fw_m_B_x_Am2,"
         "fw_m_B_y_Am2,fw_m_B_z_Am2,fw_detumbled,q_est_w,q_est_x,q_est_y,q_est_z,est_error_deg,"
         "point_error_deg\n";
}

CsvLog::CsvLog(const std::string& path) : f_(std::fopen(path.c_str(), "w")) {
  if (f_ == nullptr) throw std::runtime_error("cannot write " + path);
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
  std::fputs(header(), f_);
}

CsvLog::~CsvLog() {
  if (f_ != nullptr) std::fclose(f_);
}

void CsvLog::write(const LogRow& r) {
  constexpr double kDeg = 180.0 / M_PI;
  const math::Vec3d w = r.omega_BN_B * kDeg;
  std::fprintf(f_,
               "%.1f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
               "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s,"
               "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
               r.t_s, r.q_BN.w, r.q_BN.x, r.q_BN.y, r.q_BN.z, w.x(), w.y(), w.z(), w.norm(),
               r.r_N.x() * 1e-3, r.r_N.y() * 1e-3, r.r_N.z() * 1e-3, r.altitude * 1e-3,
               r.b_B.x() * 1e9, r.b_B.y() * 1e9, r.b_B.z() * 1e9, r.sun_B.x(), r.sun_B.y(),
               r.sun_B.z(), r.illumination, r.albedo_B.x(), r.albedo_B.y(), r.albedo_B.z(),
               r.density, r.tau_dist_B.x() * 1e9, r.tau_dist_B.y() * 1e9, r.tau_dist_B.z() * 1e9,
               r.m_B.x(), r.m_B.y(), r.m_B.z(), r.coil_power_mW, r.board_power_mW, r.mode,
               r.fw_b_B_nT.x(), r.fw_b_B_nT.y(), r.fw_b_B_nT.z(), r.fw_m_B_Am2.x(), r.fw_m_B_Am2.y(),
               r.fw_m_B_Am2.z(), r.fw_detumbled, r.est_q_BN.w, r.est_q_BN.x, r.est_q_BN.y, r.est_q_BN.z,
               r.est_error_deg, r.point_error_deg);
}

}  // namespace adcs::sim
