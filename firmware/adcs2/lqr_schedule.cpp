#include "firmware/adcs2/lqr_schedule.hpp"

namespace adcs::fw {
namespace cp = control::pointing;

namespace {
constexpr std::int64_t kUs = 1000000;
/// The next table starts when half of the active one is left (16 of 32 slots).
constexpr int kRefreshSlots = cp::kLqrGainSlots / 2;
}  // namespace

Status LqrSchedule::configure(const cp::LqrConfig& lc, const math::Vec3f& inertia_B) {
  if (lc.horizon_steps > kLqrPredictionSteps || lc.horizon_steps < kRefreshSlots) return Status::InvalidArgument;
  // lqr_sweep's own checks, on a one-step dry run with a unit field.
  cp::LqrConfig probe = lc;
  probe.horizon_steps = 1;
  cp::LqrGainTable t;
  if (!ok(cp::lqr_sweep(probe, inertia_B, 0, [](int) { return math::Vec3f(0.0F, 0.0F, 3.0e-5F); }, t))) {
    return Status::InvalidArgument;
  }
  lc_ = lc;
  inertia_B_ = inertia_B;
  configured_ = true;
  tables_[0].valid = tables_[1].valid = false;
  active_ = -1;
  preparing_ = pending_ready_ = false;
  return Status::Ok;
}

std::int64_t LqrSchedule::lead_us() const {
  const int steps = (lc_.horizon_steps + kLqrSamplesPerStep - 1) / kLqrSamplesPerStep;
  return std::int64_t(steps + 2) * kUs;  // the samples, the sweep and a step of margin
}

void LqrSchedule::start(TimeUs t0_us) {
  preparing_ = true;
  pending_ready_ = false;
  filled_ = 0;
  pending_t0_us_ = t0_us;
}

void LqrSchedule::step(TimeUs now_us, const EstimationTask& est, const math::Quatf& q_BO_est) {
  if (!configured_) return;
  if (preparing_ && pending_ready_ && now_us >= pending_t0_us_) {
    active_ = spare();
    preparing_ = false;
  }
  if (!preparing_) {
    const std::int64_t refresh_us = std::int64_t(float(kRefreshSlots) * lc_.step_s * 1e6F);
    const TimeUs earliest = now_us + TimeUs(lead_us());
    TimeUs t0 = earliest;
    if (active_ >= 0 && tables_[active_].valid && tables_[active_].t0_us + TimeUs(refresh_us) >= earliest) {
      t0 = tables_[active_].t0_us + TimeUs(refresh_us);
    }
    start(t0);
  }
  const std::int64_t step_us = std::int64_t(lc_.step_s * 1e6F);
  for (int i = 0; i < kLqrSamplesPerStep && filled_ < lc_.horizon_steps; ++i, ++filled_) {
    const TimeUs t = pending_t0_us_ + TimeUs(std::int64_t(filled_) * step_us);
    if (!ok(est.predict_field_O_T(t, b_O_T_[filled_]))) {
      preparing_ = false;  // started again at the next step
      ++tm_.failures;
      return;
    }
  }
  if (filled_ < lc_.horizon_steps || pending_ready_) return;
  const math::Quatf q_WO = cp::lqr_waypoint(q_BO_est, lc_.waypoint_step_rad);
  if (ok(cp::lqr_sweep(lc_, inertia_B_, pending_t0_us_, [this](int k) { return b_O_T_[k]; }, tables_[spare()],
                       q_WO))) {
    pending_ready_ = true;
    ++tm_.tables;
  } else {
    preparing_ = false;
    ++tm_.failures;
  }
}

const cp::LqrGainTable* LqrSchedule::table(TimeUs now_us) const {
  if (active_ < 0 || cp::lqr_gain_at(tables_[active_], now_us) == nullptr) return nullptr;
  return &tables_[active_];
}

}  // namespace adcs::fw
