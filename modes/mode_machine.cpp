// Mode machine, seed 001 §3.6.1 / Figure 3.5 / Table H.1; see mode_machine.hpp.
#include "modes/mode_machine.hpp"

namespace adcs::modes {

namespace {

constexpr std::uint32_t kStartDelayMin_s = 30U * 60U;  // §6.8
constexpr std::uint32_t kStartDelayMax_s = 45U * 60U;  // §6.8

bool is_source_allowed(Mode target, Mode from) {
  // Table H.1: which state each ADCS2_<STATE> command is accepted in.
  switch (target) {
    case Mode::Idle: return from == Mode::Standby;
    case Mode::Detumble: return from == Mode::Idle || from == Mode::Standby || from == Mode::Pointing;
    case Mode::Standby:
      return from == Mode::Idle || from == Mode::Detumble || from == Mode::Test || from == Mode::Pointing;
    case Mode::Test: return from == Mode::Standby;
    case Mode::Pointing: return from == Mode::Detumble;
    case Mode::Off:
    case Mode::Diagnostics: return false;  // power_off() / request_diagnostics()
  }
  return false;
}

}  // namespace

Status validate(const ModeConfig& c) {
  if (c.omega_hys1_mdps <= 0 || c.omega_hys1_mdps >= c.omega_hys2_mdps ||
      c.omega_hys1_mdps >= c.omega_hys3_mdps) {
    return Status::InvalidArgument;
  }
  if (c.start_delay_s < kStartDelayMin_s || c.start_delay_s > kStartDelayMax_s) {
    return Status::OutOfRange;
  }
  if (c.persist_period_s == 0 || c.diag_timeout_ms == 0 || c.storm_resets == 0 ||
      c.idle_low_power_s == 0) {
    return Status::InvalidArgument;
  }
  return Status::Ok;
}

std::uint32_t ModeMachine::uptime_s(std::uint64_t t_ms) const {
  const std::uint64_t up = t_ms >= boot_t_ms_ ? (t_ms - boot_t_ms_) / 1000U : 0U;
  return up > 0xFFFFFFFFULL ? 0xFFFFFFFFU : static_cast<std::uint32_t>(up);
}

void ModeMachine::enter(std::uint64_t t_ms, Mode to, Cause c) {
  Event e;
  e.t_ms = t_ms;
  e.from = mode_;
  e.to = to;
  e.cause = c;
  e.command = c == Cause::Telecommand;
  events_.push(e);
  mode_ = to;
  mode_t_ms_ = t_ms;
  above_ = false;
  below_ = false;
  if (to != Mode::Idle) low_power_ = false;
  if (to == Mode::Idle) last_cmd_t_ms_ = t_ms;  // low-power timeout counts from IDLE entry
  if (to == Mode::Detumble && p_.detumble_started == 0) {
    p_.detumble_started = 1;
    persist_due_ = true;
  }
}

void ModeMachine::reject_event(std::uint64_t t_ms, Mode target, Reject r) {
  Event e;
  e.t_ms = t_ms;
  e.from = mode_;
  e.to = target;
  e.cause = Cause::Telecommand;
  e.reject = r;
  e.command = true;
  events_.push(e);
}

void ModeMachine::power_on(std::uint64_t t_ms, ResetCause cause, const ModePersist& stored) {
  p_ = stored;
  // A recorded commanded reset is believed unless the hardware saw a watchdog or brown-out
  // reset (the MCU hung or lost power on the way): those stay uncommanded (docs/MODES.md).
  const bool commanded = stored.commanded_reset != 0 && cause != ResetCause::Watchdog &&
                         cause != ResetCause::Brownout;
  const bool short_boot =
      !commanded && stored.boot_count > 0 && stored.last_uptime_s < cfg_.storm_min_uptime_s;
  if (!short_boot) {
    p_.short_boot_streak = 0;
  } else if (p_.short_boot_streak < 0xFFU) {
    ++p_.short_boot_streak;
  }
  if (p_.boot_count < 0xFFFFU) ++p_.boot_count;
  p_.last_reset_cause = static_cast<std::uint8_t>(commanded ? ResetCause::Commanded : cause);
  p_.commanded_reset = 0;
  p_.last_uptime_s = 0;
  if (p_.boot_elapsed_s > cfg_.start_delay_s) p_.boot_elapsed_s = cfg_.start_delay_s;
  persist_due_ = true;

  boot_t_ms_ = t_ms;
  elapsed_at_boot_s_ = p_.boot_elapsed_s;
  last_cmd_t_ms_ = t_ms;
  prohibited_ = false;
  low_power_ = false;
  blocked_reported_ = false;
  storm_hold_ = p_.short_boot_streak >= cfg_.storm_resets;
  mode_ = Mode::Off;
  if (cfg_.diagnostics_enabled) {
    enter(t_ms, Mode::Diagnostics, Cause::Boot);
  } else {
    after_diagnostics(t_ms, Cause::DiagnosticsSkipped);
  }
}

void ModeMachine::power_off(std::uint64_t t_ms) {
  if (mode_ == Mode::Off) return;
  if (p_.detumble_started == 0) {
    const std::uint64_t e = static_cast<std::uint64_t>(elapsed_at_boot_s_) + uptime_s(t_ms);
    p_.boot_elapsed_s = e > cfg_.start_delay_s ? cfg_.start_delay_s : static_cast<std::uint32_t>(e);
  }
  p_.last_uptime_s = cfg_.storm_min_uptime_s;  // a commanded off is not a short boot
  persist_due_ = true;
  enter(t_ms, Mode::Off, Cause::PowerOff);
}

void ModeMachine::prepare_commanded_reset(std::uint64_t t_ms) {
  if (p_.detumble_started == 0) {
    const std::uint64_t e = static_cast<std::uint64_t>(elapsed_at_boot_s_) + uptime_s(t_ms);
    p_.boot_elapsed_s = e > cfg_.start_delay_s ? cfg_.start_delay_s : static_cast<std::uint32_t>(e);
  }
  p_.commanded_reset = 1;
  persist_due_ = true;
}

void ModeMachine::after_diagnostics(std::uint64_t t_ms, Cause c) {
  prohibited_ = c == Cause::DiagnosticsFailed;
  const bool timer_done = p_.detumble_started != 0 || p_.boot_elapsed_s >= cfg_.start_delay_s ||
                          static_cast<std::uint64_t>(elapsed_at_boot_s_) + uptime_s(t_ms) >=
                              cfg_.start_delay_s;
  if (storm_hold_) {
    if (mode_ == Mode::Diagnostics) {
      Event e;
      e.t_ms = t_ms;
      e.from = e.to = mode_;
      e.cause = c;
      events_.push(e);
    }
    enter(t_ms, Mode::Idle, Cause::ResetStorm);
  } else if (timer_done && !prohibited_) {
    enter(t_ms, Mode::Detumble,
          p_.detumble_started != 0 ? Cause::ResumeDetumble : Cause::AutonomousStart);
  } else {
    enter(t_ms, Mode::Idle, c);
  }
}

void ModeMachine::step_diagnostics(const StepInput& in) {
  switch (in.diag) {
    case DiagResult::Pass: after_diagnostics(in.t_ms, Cause::DiagnosticsPassed); return;
    case DiagResult::Recovered: after_diagnostics(in.t_ms, Cause::DiagnosticsRecovered); return;
    case DiagResult::FailNoWorkingSet: after_diagnostics(in.t_ms, Cause::DiagnosticsFailed); return;
    case DiagResult::Pending: break;
  }
  if (in.t_ms - mode_t_ms_ >= cfg_.diag_timeout_ms) {
    after_diagnostics(in.t_ms, Cause::DiagnosticsTimeout);
  }
}

bool ModeMachine::fault_checks(const StepInput& in) {
  if ((in.faults & (kFaultNoMagnetometer | kFaultNoActuators)) != 0) {
    prohibited_ = true;
    if (mode_ == Mode::Standby || mode_ == Mode::Detumble || mode_ == Mode::Pointing) {
      enter(in.t_ms, Mode::Idle, Cause::FaultNoWorkingSet);
      return true;
    }
  }
  if ((in.faults & kFaultNoPointingSensors) != 0 && mode_ == Mode::Pointing) {
    enter(in.t_ms, Mode::Detumble, Cause::PointingSensorsLost);
    return true;
  }
  return false;
}

void ModeMachine::step_timer(std::uint64_t t_ms) {
  if (p_.detumble_started != 0) return;
  const std::uint64_t e = static_cast<std::uint64_t>(elapsed_at_boot_s_) + uptime_s(t_ms);
  if (e < cfg_.start_delay_s) return;
  if (mode_ != Mode::Idle && mode_ != Mode::Standby) return;
  if (prohibited_ || storm_hold_) {
    if (!blocked_reported_) {
      Event ev;
      ev.t_ms = t_ms;
      ev.from = ev.to = mode_;
      ev.cause = Cause::AutonomousStartBlocked;
      events_.push(ev);
      blocked_reported_ = true;
    }
    return;
  }
  enter(t_ms, Mode::Detumble, Cause::AutonomousStart);
}

void ModeMachine::step_rates(const StepInput& in) {
  const std::uint64_t t = in.t_ms;
  if (mode_ == Mode::Test || mode_ == Mode::Pointing) {
    const std::int32_t thr = mode_ == Mode::Test ? cfg_.omega_hys3_mdps : cfg_.omega_hys2_mdps;
    if (!in.rate.valid || in.rate.omega_mdps <= thr) {
      above_ = false;
      return;
    }
    if (!above_) {
      above_ = true;
      above_since_ms_ = t;
    }
    if (t - above_since_ms_ >= cfg_.tumble_confirm_ms && !prohibited_) {
      enter(t, Mode::Detumble, mode_ == Mode::Test ? Cause::TumblingInTest : Cause::TumblingInPointing);
    }
    return;
  }
  if (mode_ == Mode::Detumble && cfg_.auto_pointing && cfg_.board == Board::Adcs2) {
    if (!in.rate.valid || in.rate.omega_mdps >= cfg_.omega_hys1_mdps) {
      below_ = false;
      return;
    }
    if (!below_) {
      below_ = true;
      below_since_ms_ = t;
    }
    if (t - below_since_ms_ >= cfg_.pointing_dwell_ms) enter(t, Mode::Pointing, Cause::Detumbled);
  }
}

void ModeMachine::step_idle(std::uint64_t t_ms) {
  if (mode_ != Mode::Idle || low_power_) return;
  if (t_ms - last_cmd_t_ms_ >= static_cast<std::uint64_t>(cfg_.idle_low_power_s) * 1000U) {
    low_power_ = true;
    Event e;
    e.t_ms = t_ms;
    e.from = e.to = mode_;
    e.cause = Cause::LowPower;
    events_.push(e);
  }
}

void ModeMachine::step(const StepInput& in) {
  if (mode_ == Mode::Off) return;
  rate_ = in.rate;
  detumble_done_ = in.detumble_done;
  const std::uint32_t up = uptime_s(in.t_ms);

  // Persistence of the boot timer and of the uptime (reset-storm detection), bounded writes.
  if (p_.detumble_started == 0) {
    const std::uint64_t e64 = static_cast<std::uint64_t>(elapsed_at_boot_s_) + up;
    const std::uint32_t e = e64 > cfg_.start_delay_s ? cfg_.start_delay_s : static_cast<std::uint32_t>(e64);
    if (e - p_.boot_elapsed_s >= cfg_.persist_period_s || (e == cfg_.start_delay_s && e != p_.boot_elapsed_s)) {
      p_.boot_elapsed_s = e;
      persist_due_ = true;
    }
  }
  if (p_.last_uptime_s < cfg_.storm_min_uptime_s) {
    const std::uint32_t u = up > cfg_.storm_min_uptime_s ? cfg_.storm_min_uptime_s : up;
    if (u - p_.last_uptime_s >= cfg_.persist_period_s || u == cfg_.storm_min_uptime_s) {
      p_.last_uptime_s = u;
      persist_due_ = true;
    }
  }
  if (storm_hold_ && up >= cfg_.storm_hold_s) {
    storm_hold_ = false;
    p_.short_boot_streak = 0;
    persist_due_ = true;
    if (mode_ == Mode::Idle && p_.detumble_started != 0 && !prohibited_) {
      enter(in.t_ms, Mode::Detumble, Cause::StormHoldExpired);
    } else {
      Event ev;
      ev.t_ms = in.t_ms;
      ev.from = ev.to = mode_;
      ev.cause = Cause::StormHoldExpired;
      events_.push(ev);
    }
  }

  if (mode_ == Mode::Diagnostics) {
    step_diagnostics(in);
    return;
  }
  if (fault_checks(in)) return;
  step_timer(in.t_ms);
  step_rates(in);
  step_idle(in.t_ms);
}

CommandResult ModeMachine::request(std::uint64_t t_ms, Mode target) {
  Reject r = Reject::None;
  if (mode_ == Mode::Off) {
    r = Reject::WrongState;
  } else {
    last_cmd_t_ms_ = t_ms;
    if (low_power_) {
      low_power_ = false;
      Event e;
      e.t_ms = t_ms;
      e.from = e.to = mode_;
      e.cause = Cause::Wake;
      events_.push(e);
    }
    if (target == Mode::Pointing && cfg_.board != Board::Adcs2) {
      r = Reject::NotOnThisBoard;
    } else if (mode_ == Mode::Diagnostics) {
      r = Reject::Busy;
    } else if (target == mode_) {
      r = Reject::SameState;
    } else if (!is_source_allowed(target, mode_)) {
      r = Reject::WrongState;
    } else if ((target == Mode::Detumble || target == Mode::Pointing) && prohibited_) {
      r = Reject::ActuatorsProhibited;
    } else if (target == Mode::Pointing) {
      // Table H.1 ADCS2_POINTING: only below the DETUMBLE -> POINTING threshold omega_hys1.
      if (rate_.valid) {
        if (rate_.omega_mdps >= cfg_.omega_hys1_mdps) r = Reject::RateAboveThreshold;
      } else if (!detumble_done_) {
        r = Reject::RateUnknown;
      }
    }
  }
  if (r != Reject::None) {
    reject_event(t_ms, target, r);
    return {false, r};
  }
  if (storm_hold_) {  // ground has taken control: the storm hold is over
    storm_hold_ = false;
    p_.short_boot_streak = 0;
    persist_due_ = true;
  }
  enter(t_ms, target, Cause::Telecommand);
  return {true, Reject::None};
}

CommandResult ModeMachine::request_diagnostics(std::uint64_t t_ms) {
  Reject r = Reject::None;
  if (mode_ == Mode::Off) r = Reject::WrongState;
  if (mode_ == Mode::Diagnostics) r = Reject::Busy;
  if (r != Reject::None) {
    reject_event(t_ms, Mode::Diagnostics, r);
    return {false, r};
  }
  last_cmd_t_ms_ = t_ms;
  enter(t_ms, Mode::Diagnostics, Cause::Telecommand);
  return {true, Reject::None};
}

bool ModeMachine::detumble_due(std::uint64_t t_ms) const {
  return p_.detumble_started != 0 ||
         static_cast<std::uint64_t>(elapsed_at_boot_s_) + uptime_s(t_ms) >= cfg_.start_delay_s;
}

bool ModeMachine::retry_diagnostics(std::uint64_t t_ms) {
  if (mode_ != Mode::Idle || !prohibited_ || storm_hold_) return false;
  enter(t_ms, Mode::Diagnostics, Cause::DiagnosticsRetry);
  return true;
}

CommandResult ModeMachine::request_clear_prohibition(std::uint64_t t_ms) {
  Reject r = Reject::None;
  if (mode_ == Mode::Off) r = Reject::WrongState;
  else if (!prohibited_) r = Reject::SameState;
  if (r != Reject::None) {
    reject_event(t_ms, mode_, r);
    return {false, r};
  }
  last_cmd_t_ms_ = t_ms;
  prohibited_ = false;
  blocked_reported_ = false;
  Event e;
  e.t_ms = t_ms;
  e.from = e.to = mode_;
  e.cause = Cause::ProhibitionCleared;
  e.command = true;
  events_.push(e);
  return {true, Reject::None};
}

bool ModeMachine::actuators_allowed() const {
  if (storm_hold_) return false;
  switch (mode_) {
    case Mode::Diagnostics:
    case Mode::Test: return true;
    case Mode::Detumble:
    case Mode::Pointing: return !prohibited_;
    case Mode::Off:
    case Mode::Idle:
    case Mode::Standby: return false;
  }
  return false;
}

}  // namespace adcs::modes
