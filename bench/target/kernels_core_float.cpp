// Quaternion kernels (ADCS2, float on the FPU).
#include "bench/target/kernels.hpp"
#include "common/math/quaternion.hpp"

namespace adcs::bench {
namespace {

using namespace adcs::math;

struct QuatCtx {
  Quatf a = normalized(Quatf(0.9F, 0.1F, -0.3F, 0.2F));
  Quatf b = normalized(Quatf(0.5F, -0.5F, 0.4F, 0.1F));
  Vec3f v = Vec3f(0.3F, -1.2F, 2.5F);
  Mat3f m = Mat3f::Identity();
};
QuatCtx g_ctx;

void quat_compose(void* c) {
  auto& x = *static_cast<QuatCtx*>(c);
  x.a = compose(x.b, x.a);
  do_not_optimize(x.a);
}
void quat_rotate(void* c) {
  auto& x = *static_cast<QuatCtx*>(c);
  const Vec3f r = rotate(x.a, x.v);
  do_not_optimize(r);
}
void quat_to_dcm(void* c) {
  auto& x = *static_cast<QuatCtx*>(c);
  x.m = to_dcm(x.a);
  do_not_optimize(x.m);
}
void quat_from_dcm(void* c) {
  auto& x = *static_cast<QuatCtx*>(c);
  const Quatf q = from_dcm(x.m);
  do_not_optimize(q);
}
void quat_euler123(void* c) {
  auto& x = *static_cast<QuatCtx*>(c);
  const Vec3f e = to_euler123(x.a);
  do_not_optimize(e);
}

}  // namespace

void run_quaternion_kernels(TargetBench& b) {
  b.run({"quat_compose_f32", &quat_compose, &g_ctx, 1000});
  b.run({"quat_rotate_f32", &quat_rotate, &g_ctx, 1000});
  b.run({"quat_to_dcm_f32", &quat_to_dcm, &g_ctx, 1000});
  b.run({"quat_from_dcm_f32", &quat_from_dcm, &g_ctx, 1000});
  b.run({"quat_to_euler123_f32", &quat_euler123, &g_ctx, 200});
}

}  // namespace adcs::bench
