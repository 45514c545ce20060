// Magnetometer counts -> physical units. Integer path for ADCS1 (Q16.16 microtesla, the
// B-dot field format of control/bdot/num.hpp), float path for ADCS2 (SI tesla and uT).
// The float functions are templates/inline and are only instantiated where they are called,
// so including this header does not put a float routine into the ADCS1 image.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/fixed/q_format.hpp"
#include "common/math/types.hpp"
#include "drivers/magnetometer/hmc6343.hpp"

namespace adcs::drivers {

/// [uT per count, Q26] multiplier for an LSB of lsb_nT nanotesla: lsb_nT · 2^26 / 1000,
/// rounded (integer only). 100 nT -> 6710886 (exact value 6710886.4: relative error 6e-8).
constexpr std::int64_t uT_per_count_q26(std::int32_t lsb_nT) {
  return (std::int64_t{lsb_nT} * (std::int64_t{1} << 26) + 500) / 1000;
}

/// counts -> Q16.16 uT, rounded to nearest: (c · m_Q26 + 2^9) >> 10.
constexpr fixed::Q<16> counts_to_uT_q16(std::int32_t counts, std::int64_t m_q26) {
  const std::int64_t p = std::int64_t{counts} * m_q26;
  return fixed::Q<16>::from_raw(static_cast<std::int32_t>(fixed::round_shift(p, 10)));
}

/// counts -> nanotesla (exact integer), for telemetry.
constexpr std::int32_t counts_to_nT(std::int32_t counts, std::int32_t lsb_nT) { return counts * lsb_nT; }

/// counts -> tesla (float, ADCS2).
inline float counts_to_T(std::int32_t counts, std::int32_t lsb_nT) {
  return static_cast<float>(counts) * (static_cast<float>(lsb_nT) * 1.0e-9f);
}

/// counts -> microtesla (float, ADCS2's B-dot input).
inline float counts_to_uT(std::int32_t counts, std::int32_t lsb_nT) {
  return static_cast<float>(counts) * (static_cast<float>(lsb_nT) * 1.0e-3f);
}

/// Sample -> SI field b_B [T] with its time and validity (ADCS2: estimation input).
inline Stamped<math::Vec3f> field_T(const MagCounts& m, std::int32_t lsb_nT) {
  Stamped<math::Vec3f> s{};
  s.value = math::Vec3f(counts_to_T(m.b_B[0], lsb_nT), counts_to_T(m.b_B[1], lsb_nT), counts_to_T(m.b_B[2], lsb_nT));
  s.t_us = m.t_us;
  s.valid = m.valid;
  return s;
}

}  // namespace adcs::drivers
