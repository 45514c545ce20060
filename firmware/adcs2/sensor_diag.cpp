// ADCS2 DIAGNOSTICS sensor checks: see sensor_diag.hpp.
#include "firmware/adcs2/sensor_diag.hpp"

#include <cmath>

namespace adcs::fw {

void SensorDiag::start() { *this = SensorDiag(cfg_); }

void SensorDiag::gyro(const Stamped<drivers::GyroSample>& g) {
  if (g_n_ >= 10000) return;  // bounded (the window is 30 samples)
  ++g_n_;
  for (int a = 0; a < 3; ++a) {
    if (((g.value.axis_read >> a) & 1U) == 0) {
      g_have_[a] = 0;
      continue;
    }
    const std::int32_t c = g.value.counts[a];
    if (g_read_[a] == 0) g_cmin_[a] = g_cmax_[a] = c;
    g_cmin_[a] = c < g_cmin_[a] ? c : g_cmin_[a];
    g_cmax_[a] = c > g_cmax_[a] ? c : g_cmax_[a];
    ++g_read_[a];
    if (((g.value.axis_valid >> a) & 1U) == 0) {  // saturated: beyond the guard anyway
      g_sum_[a] += g.value.omega_B[a] >= 0.0f ? cfg_.rate_guard_rad_s * 4.0f : -cfg_.rate_guard_rad_s * 4.0f;
      ++g_used_[a];
      g_have_[a] = 0;
      continue;
    }
    const float w = g.value.omega_B[a];
    g_sum_[a] += w;
    ++g_used_[a];
    if (g_have_[a] >= 2) {
      const float d2 = w - 2.0f * g_prev_[a][1] + g_prev_[a][0];
      g_d2sq_[a] += d2 * d2;
      ++g_d2n_[a];
    }
    g_prev_[a][0] = g_prev_[a][1];
    g_prev_[a][1] = w;
    if (g_have_[a] < 2) ++g_have_[a];
  }
}

void SensorDiag::sun(const Stamped<drivers::SunPanelsSample>& s) {
  if (s_n_ >= 10000) return;
  ++s_n_;
  const drivers::SunPanelsSample& p = s.value;
  int lit = 0;
  float sum = 0.0f;
  for (int f = 0; f < drivers::kSunFaces; ++f) {
    const bool valid = ((p.valid_mask >> f) & 1U) != 0;
    const bool sat = ((p.saturated_mask >> f) & 1U) != 0;
    if (!valid && !sat) ++s_bad_read_[f];
    if (sat || (valid && p.i_A[f] > 1.5f * cfg_.i_max_A)) ++s_bad_range_[f];
    if (!(p.t_C[f] >= cfg_.t_min_C && p.t_C[f] <= cfg_.t_max_C)) ++s_bad_temp_[f];  // NaN fails
    if (valid || sat) {
      sum += p.i_A[f];
      if (p.i_A[f] > cfg_.i_dark_A + cfg_.lit_x_frac * cfg_.i_max_A) ++lit;
    }
  }
  if (lit > 3) ++s_many_lit_;
  const float sum_max = (1.7320508f + cfg_.albedo_allowance_frac) * cfg_.i_max_A + 6.0f * cfg_.i_dark_A;
  if (sum > sum_max) ++s_sum_high_;
}

SensorDiagResult SensorDiag::result() const {
  SensorDiagResult r{};
  if (g_n_ > 0) {
    std::uint16_t b = kDiagGyroRan;
    for (int a = 0; a < 3; ++a) {
      modes::SensorFault f = modes::SensorFault::None;
      if (2 * g_read_[a] <= g_n_) {
        b = static_cast<std::uint16_t>(b | (1U << a));
        f = modes::SensorFault::Bus;
      } else {
        const float mean = g_sum_[a] / float(g_used_[a]);
        if (std::fabs(mean) > cfg_.rate_guard_rad_s + cfg_.offset_tol_rad_s) b = static_cast<std::uint16_t>(b | (1U << (3 + a)));
        const float var = g_d2n_[a] > 0 ? g_d2sq_[a] / (6.0f * float(g_d2n_[a])) : 0.0f;
        if (var > cfg_.noise_sigma_max_rad_s * cfg_.noise_sigma_max_rad_s) {
          b = static_cast<std::uint16_t>(b | (1U << (6 + a)));
          f = modes::SensorFault::Noisy;
        }
        if (g_read_[a] >= 3 && g_cmax_[a] - g_cmin_[a] <= 2 * cfg_.stuck_tol_counts) {
          b = static_cast<std::uint16_t>(b | (1U << (9 + a)));
          f = modes::SensorFault::Stuck;
        }
      }
      r.gyro_fault[a] = f;
    }
    r.gyro = b;
  }
  if (s_n_ > 0) {
    std::uint32_t b = kDiagSunRan;
    for (int f = 0; f < drivers::kSunFaces; ++f) {
      if (2 * s_bad_read_[f] > s_n_) b |= 1U << f;
      if (2 * s_bad_range_[f] > s_n_) b |= 1U << (6 + f);
      if (2 * s_bad_temp_[f] > s_n_) b |= 1U << (12 + f);
    }
    if (2 * s_many_lit_ > s_n_) b |= kDiagSunTooManyLit;
    if (2 * s_sum_high_ > s_n_) b |= kDiagSunSum;
    r.sun = b;
  }
  return r;
}

}  // namespace adcs::fw
