#include "firmware/adcs2/pointing_task.hpp"

#include <cmath>

#include "control/pointing/boresight.hpp"
#include "control/pointing/inertial_hold.hpp"
#include "control/pointing/nadir.hpp"
#include "control/pointing/slew.hpp"

namespace adcs::fw {
namespace cp = control::pointing;

namespace {

constexpr float kE7ToRad = 1.745329252e-9F;   //!< [rad per 1e-7 deg]
constexpr float kMaskRad = 0.174532925F;      //!< [rad] 10° elevation mask (issue H acceptance)
constexpr float kQ15 = 1.0F / 32767.0F;
//! [rad] ground-station refs below the mask: follow the line of sight from this elevation on
//! (−30°: ≈ 4 min before a 10° AOS of a high pass at 630 km), nadir below it
constexpr float kPrePassRad = -0.523598776F;
//! slew reference (ref 7): 0.75°/s [rad/s], above the 0.72°/s of §6.6.2 and below ω_hys2 =
//! 1°/s, reached in 120 s [rad/s²] (≈ 40 % of the torque about one axis in a 30 µT field)
constexpr float kSlewRateRad = 0.0130899694F;
constexpr float kSlewAccelRad = kSlewRateRad / 120.0F;

/// User slot q_RN from Q15 (Table H.2 ref 5/6); a zero slot stays non-unit (invalid reference).
math::Quatf slot_quaternion(const std::int16_t (&q)[4]) {
  math::Quatf r{float(q[0]) * kQ15, float(q[1]) * kQ15, float(q[2]) * kQ15, float(q[3]) * kQ15};
  return r.norm() > 0.5F ? math::normalized(r) : r;
}

}  // namespace

PointingTask::PointingTask() : cfg_(cp::PointingConfig::designed()), cfg_track_(cp::PointingConfig::tracking()) {
  // Sun pointing: the −z face (patch-antenna side, away from the camera) at the Sun, +x_B
  // towards the orbit normal (docs/POINTING.md "Firmware").
  (void)sun_.configure(cp::Vec3f(0.0F, 0.0F, -1.0F), cp::Vec3f(1.0F, 0.0F, 0.0F));
  (void)lqr_.configure(cp::LqrConfig::designed(), cfg_.inertia_B);
}

Status PointingTask::configure(const cp::PointingConfig& cfg) {
  const Status s = cp::validate(cfg);
  if (!ok(s)) return s;
  if (!ok(lqr_.configure(lqr_.config(), cfg.inertia_B))) return Status::InvalidArgument;
  cfg_ = cfg;
  return s;
}

Status PointingTask::configure_tracking(const cp::PointingConfig& cfg) {
  const Status s = cp::validate(cfg);
  if (ok(s)) cfg_track_ = cfg;
  return s;
}

Status PointingTask::configure_lqr(const cp::LqrConfig& lc, bool enabled) {
  const Status s = lqr_.configure(lc, cfg_.inertia_B);
  if (ok(s)) lqr_enabled_ = enabled;
  return s;
}

void PointingTask::update_sites(const modes::ConfigParams& p) {
  for (int i = 0; i < 2; ++i) {
    if (site_ok_[i] && site_lat_e7_[i] == p.ref_lat_e7[i] && site_lon_e7_[i] == p.ref_lon_e7[i]) continue;
    cp::GroundSite g;
    g.lat_rad = float(p.ref_lat_e7[i]) * kE7ToRad;
    g.lon_rad = float(p.ref_lon_e7[i]) * kE7ToRad;
    g.mask_rad = kMaskRad;
    site_ok_[i] = ok(site_[i].configure(g));
    site_lat_e7_[i] = p.ref_lat_e7[i];
    site_lon_e7_[i] = p.ref_lon_e7[i];
  }
}

cp::StampedReference PointingTask::select(std::uint8_t id, const modes::ConfigParams& p, const cp::NavInput& nav) {
  switch (id) {
    case 1:
    case 2: {
      const int i = id - 1;
      if (!site_ok_[i]) return cp::StampedReference{};
      cp::StampedReference r = site_[i].evaluate(nav);
      tm_.elevation_rad = r.value.elevation_rad;
      return r;
    }
    case 3: return cp::nadir_reference(nav);
    case 4: return sun_.evaluate(nav);
    case 5:
    case 6: return cp::inertial_hold_reference(slot_quaternion(p.ref_q15[id - 5]), nav.t_us);
    case 7: return cp::slew_reference(slew_, nav.t_us);
    default: return cp::StampedReference{};
  }
}

void PointingTask::step(TimeUs now_us, bool active, const modes::ConfigParams& params, const EstimationTask& est,
                        const DetumbleTelemetry& mag) {
  ++tm_.steps;
  out_.m_B.value.setZero();  // field by field: a value-initialised Stamped<Vec3f> is uninitialised
  out_.m_B.valid = false;    // storage for gcc's -Wuninitialized on the target
  out_.m_B.t_us = now_us;
  out_.tau_des_B.setZero();
  out_.error_rad = 0.0F;
  out_.saturated_axes = 0;
  tm_.point_ref = params.point_ref;
  tm_.saturated_axes = 0;
  tm_.law = PointLaw::None;
  tm_.pass = PassPhase::None;
  nadir_law_ = false;
  const std::uint16_t held = hold_steps_;
  hold_steps_ = 0;  // kept below, by a nadir step inside kHoldExitRad
  if (!active || params.point_ref != 7) slew_.valid = false;  // ref 7 starts again at each entry
  if (!active) {
    tm_.state = PointState::Inactive;
    integ_.reset();
    return;
  }
  const Stamped<AttitudeEstimate>& e = est.output();
  if (!est.models_valid()) {
    tm_.state = PointState::NoOrbit;
    return;
  }
  if (!e.valid) {
    tm_.state = PointState::NoEstimate;
    return;
  }
  update_sites(params);
  cp::NavInput nav;
  nav.r_N_km = est.model_r_N_km();
  nav.v_N_km_s = est.model_v_N_km_s();
  nav.gmst_rad = est.model_gmst_rad();
  nav.sun_N = est.model_sun_N();
  nav.sun_valid = true;  // the ephemeris is valid whenever the models are; eclipse does not matter here
  nav.t_us = now_us;
  nav.valid = true;
  if (params.point_ref != integ_ref_) integ_.reset();  // the integral belongs to one reference
  integ_ref_ = params.point_ref;
  if (params.point_ref == 7 && !slew_.valid) slew_ = cp::slew_start(e.value.q_BN, nav, kSlewRateRad, kSlewAccelRad);
  ref_ = select(params.point_ref, params, nav);
  // What the controller follows: the reference itself, except for a ground station below the
  // mask: its line of sight from kPrePassRad on (turning before AOS), nadir otherwise.
  cp::StampedReference ctrl = ref_;
  PointLaw law = params.point_ref == 3 ? PointLaw::Nadir : params.point_ref == 7 ? PointLaw::Track : PointLaw::Pd;
  if (params.point_ref == 1 || params.point_ref == 2) {
    law = PointLaw::Track;
    tm_.pass = ref_.valid ? PassPhase::Pass : PassPhase::PrePass;
    if (!ref_.valid && site_ok_[params.point_ref - 1]) {
      ctrl = site_[params.point_ref - 1].evaluate(nav, kPrePassRad);
      if (!ctrl.valid) {
        ctrl = cp::nadir_reference(nav);
        law = PointLaw::Nadir;
        tm_.pass = PassPhase::Between;
      }
    }
    if (law == PointLaw::Track) {
      // Antenna boresight: the turn about the line of sight is left to the body (near the
      // culmination over Aalborg the field is within ~20° of it: no torque about it).
      ctrl = cp::boresight_reference(ctrl, e.value.q_BN);
      if (ref_.valid) ref_ = ctrl;
    }
  }
  if (!ctrl.valid) {
    tm_.state = PointState::NoReference;
    return;
  }
  cp::PointingInput in;
  in.q_BN = e.value.q_BN;
  in.omega_BN_B = e.value.omega_BN_B;
  // Field in B: the voted measurement corrected as the filter corrects it (bias, alignment)
  // while fresh, otherwise the onboard model rotated by the estimate.
  if (mag.b_valid) {
    const math::Vec3f b_nT(float(mag.b_B_nT[0]), float(mag.b_B_nT[1]), float(mag.b_B_nT[2]));
    in.b_B_uT = est.corrected_field_B_nT(b_nT) * 1e-3F;
  } else {
    in.b_B_uT = math::rotate(e.value.q_BN, est.model_field_N_nT()) * 1e-3F;
  }
  in.r_N_km = nav.r_N_km;
  in.r_valid = true;
  if (est.residual_dipole().valid) in.m_res_B = est.residual_dipole().value;  // compensated with the magnet
  in.t_us = now_us;
  in.valid = true;
  const bool nadir = law == PointLaw::Nadir;
  nadir_law_ = nadir;
  if (lqr_enabled_ && nadir) lqr_.step(now_us, est, math::attitude_error(in.q_BN, ctrl.value.q_RN));
  const cp::LqrGainTable* table = lqr_enabled_ && nadir ? lqr_.table(now_us) : nullptr;
  if (law == PointLaw::Track) {
    out_ = cp::pointing_step(cfg_track_, in, ctrl, nullptr);
  } else if (table != nullptr) {
    out_ = cp::lqr_pointing_step(cfg_, lqr_.config(), *table, in, ctrl, &integ_);
    if (out_.linear) law = PointLaw::Lqr;
  } else {
    out_ = cp::pointing_step(cfg_, in, ctrl, &integ_);
    law = PointLaw::Pd;
  }
  if (law == PointLaw::Nadir) law = PointLaw::Pd;  // the LQR handed over to the PD
  tm_.law = law;
  tm_.error_rad = out_.error_rad;
  tm_.saturated_axes = out_.saturated_axes;
  tm_.state = out_.m_B.valid ? PointState::Active : PointState::NoField;
  if (out_.m_B.valid) ++tm_.active_steps;
  if (nadir && out_.error_rad <= kHoldExitRad) {
    hold_steps_ = static_cast<std::uint16_t>(held + ((out_.error_rad < kHoldEnterRad && held < kHoldSteps) ? 1 : 0));
  }
}

}  // namespace adcs::fw
