// Detumble-done detection without a gyro (ADCS1). For a field that is fixed in inertial space
// Ḃ_B = B_B × ω_BN_B, so |Ḃ|/|B| = |ω⊥| (rate component perpendicular to B); the orbital
// motion adds the field's own rotation, about 2n = 0.12 deg/s in a polar orbit (seed §7.2).
// The rate component along B is invisible at one instant but becomes visible as the field
// direction turns in the body, hence a long low-pass.
//
// Magnetometer noise: with the seed's 3° (1σ) per sample the SVF output alone has
// |Ḃ|/|B| ≈ 2 deg/s RMS, far above the 0.15–0.3 deg/s thresholds, so the mean square LP(|Ḃ|²)
// cannot see the end of detumbling. The rate test therefore uses the low-passed VECTOR
// LP(Ḃ) (EMA, 2^-vec_shift samples: the noise averages out, a rotation slower than the EMA
// passes): |LP(Ḃ)|² < ω_thr² · LP(|B|²). A fast rotation is attenuated by the vector EMA
// (reads about 1/τ), so "done" also needs the mean square below ω_raw_max² — at high rates
// that reads the true |ω⊥|, never below the noise.
// Division-free comparisons a < t²·b. Hysteresis: "done" is entered below ω_enter and left
// above ω_leave > ω_enter, after min_samples of history.
#pragma once
#include <cstdint>

#include "control/bdot/num.hpp"
#include "control/bdot/vec3.hpp"

namespace adcs::control::bdot {

template <class S>
struct DetectorConfig {
  using Sq = typename Num<S>::Sq;
  Sq enter_rate2{};                //!< [rad²/s²] ω_enter², done when below
  Sq leave_rate2{};                //!< [rad²/s²] ω_leave², not done when above (> enter)
  Sq raw_max_rate2{};              //!< [rad²/s²] mean-square limit (presets: (20 deg/s)², <= 1)
  std::uint8_t shift = 10;         //!< EMA coefficient 2^-shift of |B|², |Ḃ|² (10: τ = 102 s)
  std::uint8_t vec_shift = 6;      //!< EMA coefficient of the Ḃ vector (6: τ = 6.4 s at 10 Hz)
  std::uint32_t min_samples = 1024;  //!< samples of history before "done" may be declared
};

template <class S>
class DetumbleDetector {
 public:
  using N = Num<S>;
  using Sq = typename N::Sq;
  using Field = typename N::Field;
  using Rate = typename N::Rate;

  void configure(const DetectorConfig<S>& c) {
    cfg_ = c;
    reset();
  }
  void reset() {
    n_ = 0;
    done_ = false;
    lp_bdot2_ = Sq{};
    lp_b2_ = Sq{};
    lp_bdot_ = Vec3T<Rate>{};
  }

  /// One accepted sample: filtered field derivative [uT/s] and |B|² [uT²]. Returns done().
  bool update(const Vec3T<Rate>& b_dot_B, Sq b2) {
    const Sq d2 = N::norm2(b_dot_B);
    if (n_ == 0) {
      lp_bdot2_ = d2;
      lp_b2_ = b2;
      lp_bdot_ = b_dot_B;
    } else {
      N::ema(lp_bdot2_, d2, cfg_.shift);
      N::ema(lp_b2_, b2, cfg_.shift);
      for (int i = 0; i < 3; ++i) {
        N::ema(lp_bdot_[i], b_dot_B[i], cfg_.vec_shift);
      }
    }
    if (n_ < cfg_.min_samples) {
      ++n_;
      return done_;
    }
    const Sq v2 = N::norm2(lp_bdot_);
    const bool quiet = N::sq_less(lp_bdot2_, cfg_.raw_max_rate2, lp_b2_);
    if (!done_) {
      done_ = quiet && N::sq_less(v2, cfg_.enter_rate2, lp_b2_);
    } else {
      done_ = quiet && N::sq_less(v2, cfg_.leave_rate2, lp_b2_);
    }
    return done_;
  }

  bool done() const { return done_; }
  Sq mean_bdot2() const { return lp_bdot2_; }  //!< [(uT/s)²] low-passed |Ḃ|²
  Sq mean_b2() const { return lp_b2_; }        //!< [uT²] low-passed |B|²
  const Vec3T<Rate>& mean_bdot() const { return lp_bdot_; }  //!< [uT/s] low-passed Ḃ

 private:
  DetectorConfig<S> cfg_{};
  Sq lp_bdot2_{};
  Sq lp_b2_{};
  Vec3T<Rate> lp_bdot_{};
  std::uint32_t n_ = 0;
  bool done_ = false;
};

}  // namespace adcs::control::bdot
