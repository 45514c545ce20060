// The ADCS2 estimate and pointing reference carried to a simulation time t [s], where the
// metrics (attitude_metrics, pointing_metrics) and the log (csv_log) compare them with the truth.
#pragma once
#include "common/math/quaternion.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "firmware/adcs2/pointing_task.hpp"

namespace adcs::sim {

/// The estimate's q_BN propagated with its own rate from its stamp to t (the caller checks
/// output().valid).
inline math::Quatd estimate_at(const fw::EstimationTask& est, double t) {
  const auto& o = est.output();
  const double lag = t - static_cast<double>(o.t_us) * 1e-6;
  return math::propagate(o.value.q_BN.cast<double>(), o.value.omega_BN_B.cast<double>(), lag);
}

/// True, with q_RN propagated with the reference's rate to t, when the task has a reference
/// (valid and its state is not NoReference).
inline bool reference_at(const fw::PointingTask& task, double t, math::Quatd& q_RN) {
  const auto& ref = task.reference();
  if (!ref.valid || task.telemetry().state == fw::PointState::NoReference) return false;
  const double lag = t - static_cast<double>(ref.t_us) * 1e-6;
  q_RN = math::propagate(ref.value.q_RN.cast<double>(), ref.value.omega_RN_R.cast<double>(), lag);
  return true;
}

}  // namespace adcs::sim
