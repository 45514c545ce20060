// State-variable filter: derivative of the measured field (seed 001 §7.3, Eq. 7.13–7.14).
//
//   continuous  Y(s)/X(s) = w_c s / (s + w_c)
//   ZOH (c2d)   Y(z)/X(z) = (b − b z^-1) / (1 − a z^-1),  a = e^{−w_c T_s},  b = w_c
//   difference  y_k = b (x_k − x_{k−1}) + a y_{k−1}
//
// At low frequency the discrete filter's gain relative to the true derivative is
// w_c T_s / (1 − a) (1.0354 for the seed's w_c = 0.7 rad/s, T_s = 0.1 s): ZOH samples the
// response to the input staircase right after each step. BdotConfig::svf_unit_dc selects
// b = (1 − a)/T_s instead, which gives unit low-frequency gain (same pole).
#pragma once
#include "control/bdot/num.hpp"
#include "control/bdot/vec3.hpp"

namespace adcs::control::bdot {

template <class S>
class Svf {
 public:
  using N = Num<S>;
  using Field = typename N::Field;
  using Rate = typename N::Rate;
  using Coef = typename N::Coef;
  using Real = typename N::Real;

  void set_coefficients(Coef a, Real b) {
    a_ = a;
    b_ = b;
  }
  /// Forget the history: the next sample only seeds x_{k−1} (output 0).
  void reset() { primed_ = false; y_ = {}; }
  bool primed() const { return primed_; }

  /// One sample x_k [uT] -> derivative estimate y_k [uT/s].
  Vec3T<Rate> step(const Vec3T<Field>& x) {
    if (!primed_) {
      x_prev_ = x;
      y_ = {};
      primed_ = true;
      return y_;
    }
    for (int i = 0; i < 3; ++i) {
      const Field dx = x[i] - x_prev_[i];
      y_[i] = N::template mul<Rate>(b_, dx) + N::template mul<Rate>(a_, y_[i]);
    }
    x_prev_ = x;
    return y_;
  }
  const Vec3T<Rate>& output() const { return y_; }

 private:
  Coef a_{};
  Real b_{};
  Vec3T<Field> x_prev_{};
  Vec3T<Rate> y_{};
  bool primed_ = false;
};

}  // namespace adcs::control::bdot
