// Floating-point self-tests (ADCS2 only): the quaternion convention of
// common/math/quaternion.hpp, computed by the target's FPU and soft double.
#include <cmath>

#include "common/math/quaternion.hpp"
#include "firmware/common/selftest.hpp"

namespace adcs::fw {
namespace {

template <class T>
bool near(T a, T b, T tol) { return std::fabs(a - b) <= tol; }

template <class T>
void convention_checks(SelfTest& t, T tol) {
  using namespace adcs::math;
  using V = Vec3<T>;
  const Quat<T> q_BN = from_axis_angle<T>(V::UnitZ(), deg2rad(T(90)));
  t.check(near(q_BN.w, std::cos(deg2rad(T(45))), tol) && near(q_BN.z, std::sin(deg2rad(T(45))), tol),
          "q_BN(+90 z) = (cos45,0,0,sin45)");
  const V x_in_B = rotate(q_BN, V(T(1), T(0), T(0)));
  t.check(near(x_in_B.x(), T(0), tol) && near(x_in_B.y(), T(-1), tol) && near(x_in_B.z(), T(0), tol),
          "x_N in B = (0,-1,0)");
  const Quat<T> q_CB = from_euler123(V(T(0.1), T(-0.2), T(0.3)));
  const Mat3<T> diff = to_dcm(compose(q_CB, q_BN)) - to_dcm(q_CB) * to_dcm(q_BN);
  t.check(diff.cwiseAbs().maxCoeff() <= tol, "compose mirrors dcm product");
  const V e = to_euler123(q_CB);
  t.check(near(e.x(), T(0.1), tol) && near(e.y(), T(-0.2), tol) && near(e.z(), T(0.3), tol),
          "euler123 round trip");
  const Quat<T> back = from_dcm(to_dcm(q_CB));
  t.check(angle_between(back, q_CB) <= T(10) * tol, "dcm round trip");
}

}  // namespace

void selftest_quaternion(SelfTest& t) {
  convention_checks<float>(t, 2e-6F);
  convention_checks<double>(t, 1e-12);
}

}  // namespace adcs::fw
