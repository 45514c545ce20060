// Outlier detection and replacement before the state-variable filter (seed 001 §7.3:
// "save N samples back in time (moving data window) ... calculate the sample mean or median
// ... reject the measurement if it is not within a certain threshold ... replaced by the
// sample mean, the median or the previous measurement").
//
// Per axis: the incoming sample is compared with the median of the last N accepted values
// (insertion sort of at most kMaxWindow values). |x − median| > threshold replaces x by the
// median. A genuine step (e.g. a change of magnetometer) would be rejected forever, so after
// N/2 + 1 consecutive replacements on an axis the window is re-seeded with the latest value.
// The window holds accepted (possibly replaced) values, so one outlier never pollutes it.
#pragma once
#include <cstdint>

#include "control/bdot/num.hpp"
#include "control/bdot/vec3.hpp"

namespace adcs::control::bdot {

inline constexpr int kMaxWindow = 9;

template <class S>
class OutlierFilter {
 public:
  using N = Num<S>;
  using Field = typename N::Field;

  /// window in [3, kMaxWindow] (odd recommended), threshold [uT]; threshold <= 0 disables.
  void configure(int window, Field threshold) {
    n_ = window;
    thr_ = threshold;
    reset();
  }
  void reset() {
    count_ = 0;
    head_ = 0;
    run_[0] = run_[1] = run_[2] = 0;
  }

  struct Result {
    Vec3T<Field> x;          //!< [uT] sample passed to the filter
    std::uint8_t replaced;   //!< bit i set: axis i was an outlier, replaced by the median
    std::uint8_t reseeded;   //!< bit i set: axis i window re-seeded after a persistent step
  };

  Result apply(const Vec3T<Field>& in) {
    Result r{in, 0, 0};
    const bool enabled = thr_ > Field{};
    if (enabled && count_ >= n_) {
      for (int i = 0; i < 3; ++i) {
        const Field med = median(i);
        if (N::abs(in[i] - med) > thr_) {
          if (++run_[i] > n_ / 2) {
            reseed(i, in[i]);
            r.reseeded |= static_cast<std::uint8_t>(1U << i);
            run_[i] = 0;
          } else {
            r.x[i] = med;
            r.replaced |= static_cast<std::uint8_t>(1U << i);
          }
        } else {
          run_[i] = 0;
        }
      }
    }
    push(r.x);
    return r;
  }

 private:
  Field median(int axis) const {
    Field s[kMaxWindow]{};  // value-initialised: gcc -O3 cannot see that n_ >= 1
    for (int k = 0; k < n_; ++k) {
      const Field v = buf_[k][axis];
      int j = k;
      for (; j > 0 && s[j - 1] > v; --j) {
        s[j] = s[j - 1];
      }
      s[j] = v;
    }
    return s[n_ / 2];
  }
  void reseed(int axis, Field v) {
    for (int k = 0; k < n_; ++k) {
      buf_[k][axis] = v;
    }
  }
  void push(const Vec3T<Field>& x) {
    buf_[head_] = x;
    head_ = head_ + 1 >= n_ ? 0 : head_ + 1;
    if (count_ < n_) {
      ++count_;
    }
  }

  Vec3T<Field> buf_[kMaxWindow]{};
  int n_ = 5;
  int count_ = 0;
  int head_ = 0;
  int run_[3] = {0, 0, 0};
  Field thr_{};
};

}  // namespace adcs::control::bdot
