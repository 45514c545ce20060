// Telecommand dispatcher; see tc_dispatch.hpp and docs/MODES.md.
#include "modes/tc_dispatch.hpp"

#include "modes/tc_config.hpp"
#include "modes/tc_text.hpp"

namespace adcs::modes {

// The dictionary's state list is the mode machine's Mode enum, in order.
static_assert(dict::kNumStates == static_cast<std::size_t>(kModeCount), "dictionary states = modes::Mode");
static_assert(dict::state::kOff == static_cast<std::uint8_t>(Mode::Off), "state order");
static_assert(dict::state::kIdle == static_cast<std::uint8_t>(Mode::Idle), "state order");
static_assert(dict::state::kDiagnostics == static_cast<std::uint8_t>(Mode::Diagnostics), "state order");
static_assert(dict::state::kStandby == static_cast<std::uint8_t>(Mode::Standby), "state order");
static_assert(dict::state::kTest == static_cast<std::uint8_t>(Mode::Test), "state order");
static_assert(dict::state::kDetumble == static_cast<std::uint8_t>(Mode::Detumble), "state order");
static_assert(dict::state::kPointing == static_cast<std::uint8_t>(Mode::Pointing), "state order");

namespace {

using dict::Reason;

void head(TcReply& r, std::uint8_t a, Reason reason, std::uint8_t detail) {
  r.reason = reason;
  r.detail = detail;
  r.data[0] = a;
  r.data[1] = static_cast<std::uint8_t>(reason);
  r.data[2] = detail;
  r.len = 3;
}

void put(TcReply& r, dict::ValueType t, const dict::Value& v) {
  if (r.len + dict::wire_size(t) <= kTcReplyMax) {
    r.len += dict::store_value(t, v, r.data + r.len);
  }
}

void put_int(TcReply& r, dict::ValueType t, std::int64_t i) {
  dict::Value v;
  v.i = i;
  put(r, t, v);
}

/// Refusal after the header: reason code + detail, text follows.
void refuse(TcReply& r, Reason reason, std::uint8_t detail) {
  r.reason = reason;
  r.detail = detail;
  r.data[1] = static_cast<std::uint8_t>(reason);
  r.data[2] = detail;
  r.len = 3;
}

void wrong_state(TcReply& r, std::uint8_t state, std::uint8_t accepted) {
  refuse(r, Reason::WrongState, state);
  text(r, "state ");
  text(r, state < dict::kNumStates ? dict::kStateNames[state] : "?");
  text(r, "; accepted in: ");
  text_states(r, accepted);
}

void out_of_range(TcReply& r, std::uint8_t arg, const char* name, std::int64_t v, std::int64_t lo,
                  std::int64_t hi, const char* unit) {
  refuse(r, Reason::OutOfRange, arg);
  text(r, name);
  text(r, " = ");
  text_int(r, v);
  text(r, " outside ");
  text_range(r, lo, hi, unit);
}

std::uint8_t mask_of(Board b) {
  return b == Board::Adcs1 ? dict::node::kAdcs1Mask : dict::node::kAdcs2Mask;
}

/// The command that writes parameter `id` (its states apply to a parameter set), or nullptr.
const dict::CommandSpec* setter_of(std::uint8_t id) {
  for (const dict::CommandSpec& c : dict::kCommands) {
    if (c.sets_param == id) {
      return &c;
    }
  }
  return nullptr;
}

constexpr std::uint8_t kPoweredStates =
    static_cast<std::uint8_t>(((1U << dict::kNumStates) - 1U) & ~(1U << dict::state::kOff));

}  // namespace

TcDispatcher::TcDispatcher(ModeMachine& mm, TcAuthenticator& auth, TcTarget& target, Board board)
    : mm_(mm), own_(&mm), req_(own_), auth_(auth), target_(target), board_mask_(mask_of(board)) {}

TcDispatcher::TcDispatcher(const ModeMachine& mm, ModeRequests& requests, TcAuthenticator& auth, TcTarget& target,
                           Board board)
    : mm_(mm), own_(nullptr), req_(requests), auth_(auth), target_(target), board_mask_(mask_of(board)) {}

void TcDispatcher::finish(TcReply& out) {
  if (out.reason == Reason::Ok) {
    ++n_.accepted;
  } else {
    ++n_.rejected;
  }
}

bool TcDispatcher::authenticated(const TcFrame& f, std::size_t& body_len, TcReply& out) {
  const AuthResult a = auth_.verify(f, body_len);
  n_.last_auth = a;
  if (a == AuthResult::Accepted) {
    return true;
  }
  ++n_.auth_refused;
  refuse(out, Reason::NotAuthenticated, static_cast<std::uint8_t>(a));
  text(out, "authentication: ");
  text(out, to_string(a));
  return false;
}

void TcDispatcher::refuse_decode(const dict::Verdict& v, const dict::CommandSpec* c, std::size_t len,
                                 TcReply& out) {
  refuse(out, v.reason, v.arg);
  switch (v.reason) {
    case Reason::WrongState: wrong_state(out, state(), c->states); return;
    case Reason::WrongNode: text(out, c->name); text(out, " is not a command of this board"); return;
    case Reason::BadLength: {
      std::size_t need = 1;
      for (std::size_t a = 0; a < c->n_args; ++a) {
        need += dict::wire_size(dict::kArgs[c->first_arg + a].range.type);
      }
      text(out, "length ");
      text_int(out, static_cast<std::int64_t>(len));
      text(out, ", expected ");
      text_int(out, static_cast<std::int64_t>(need));
      return;
    }
    case Reason::OutOfRange:
    case Reason::BadFormat: {
      const dict::ArgSpec& a = dict::kArgs[c->first_arg + v.arg];
      text(out, a.name);
      if (a.range.type == dict::ValueType::Tle) {
        text(out, ": TLE line number, characters or mod-10 checksum wrong");
      } else if (a.range.type == dict::ValueType::F32) {
        text(out, " outside its f32 range (dictionary) or NaN");
      } else {
        text(out, " outside ");
        text_range(out, a.range.imin, a.range.imax, a.unit);
      }
      return;
    }
    default: return;
  }
}

void TcDispatcher::command(const TcFrame& f, std::uint64_t t_ms, TcReply& out) {
  const dict::CommandSpec* c = f.payload_len > 0U ? dict::find_command(f.payload[0]) : nullptr;
  head(out, f.payload_len > 0U ? f.payload[0] : 0U, Reason::Ok, 0);
  if (c == nullptr) {
    refuse(out, f.payload_len > 0U ? Reason::UnknownCommand : Reason::BadLength, 0);
    text(out, f.payload_len > 0U ? "unknown command id" : "empty request");
    finish(out);
    return;
  }
  if (c->auth == dict::Auth::Root) {
    rekey(f, *c, out);
    return;
  }
  std::size_t body = f.payload_len;
  if (c->auth == dict::Auth::Session && !authenticated(f, body, out)) {
    return;  // counted in auth_refused, not in rejected
  }
  dict::DecodedCommand d;
  const dict::Verdict v = dict::decode_command(f.payload, body, board_mask_, state(), d);
  if (v.reason != Reason::Ok) {
    refuse_decode(v, c, body, out);
  } else {
    execute(d, t_ms, out);
  }
  finish(out);
}

void TcDispatcher::rekey(const TcFrame& f, const dict::CommandSpec& c, TcReply& out) {
  const std::size_t body = f.payload_len >= kTrailerSize ? f.payload_len - kTrailerSize : 0U;
  dict::DecodedCommand d;
  const dict::Verdict v = dict::decode_command(f.payload, body, board_mask_, state(), d);
  if (f.payload_len < kTrailerSize || v.reason != Reason::Ok) {
    // Unauthenticated garbage: count it with the authentication refusals.
    ++n_.auth_refused;
    n_.last_auth = f.payload_len < kTrailerSize ? AuthResult::TooShort : AuthResult::BadRekey;
    if (f.payload_len < kTrailerSize) {
      refuse(out, Reason::NotAuthenticated, static_cast<std::uint8_t>(n_.last_auth));
      text(out, "authentication: too short");
    } else {
      refuse_decode(v, &c, body, out);
    }
    return;
  }
  const AuthResult a = auth_.rekey(f, 1);
  n_.last_auth = a;
  if (a != AuthResult::Accepted) {
    ++n_.auth_refused;
    refuse(out, Reason::NotAuthenticated, static_cast<std::uint8_t>(a));
    text(out, "re-key: ");
    text(out, to_string(a));
    return;
  }
  ++n_.accepted;
}

void TcDispatcher::execute(const dict::DecodedCommand& d, std::uint64_t t_ms, TcReply& out) {
  const dict::CommandSpec& c = *d.spec;
  if (c.goto_state >= 0 || c.id == dict::cmd::kClearProhibition) {
    mode_request(c, t_ms, out);
    return;
  }
  if (c.sets_param >= 0) {
    set_config(static_cast<std::uint8_t>(c.sets_param), d.args[0].i, out);
    return;
  }
  switch (c.id) {
    case dict::cmd::kEnDriver:
    case dict::cmd::kDisDriver:
      drivers(static_cast<std::uint8_t>(d.args[0].i), c.id == dict::cmd::kEnDriver, out);
      break;
    case dict::cmd::kSample: target_.start_sample(static_cast<std::uint16_t>(d.args[0].i)); break;
    case dict::cmd::kTestSeq: test_step(d.args, out); break;
    case dict::cmd::kSetAttitudeRef5: attitude_ref(0, d.args, out); break;
    case dict::cmd::kSetAttitudeRef6: attitude_ref(1, d.args, out); break;
    case dict::cmd::kTimeSync: {
      const std::uint64_t prev = target_.time_sync(static_cast<std::uint64_t>(d.args[0].i) * 1000U +
                                                   static_cast<std::uint64_t>(d.args[1].i));
      put_int(out, dict::ValueType::U32, static_cast<std::int64_t>(prev / 1000U));
      put_int(out, dict::ValueType::U16, static_cast<std::int64_t>(prev % 1000U));
      break;
    }
    case dict::cmd::kTleUpload: tle(d.args[0].bytes, out); break;
    case dict::cmd::kTestEcho:
      put(out, dict::ValueType::I16, d.args[0]);
      put(out, dict::ValueType::F32, d.args[1]);
      break;
    default:
      refuse(out, Reason::Failed, 0);
      text(out, "no handler on this board");
      break;
  }
}

void TcDispatcher::mode_request(const dict::CommandSpec& c, std::uint64_t t_ms, TcReply& out) {
  CommandResult r;
  if (c.id == dict::cmd::kClearProhibition) {
    r = req_.request_clear_prohibition(t_ms);
  } else if (c.goto_state == static_cast<std::int8_t>(Mode::Diagnostics)) {
    r = req_.request_diagnostics(t_ms);
  } else {
    r = req_.request(t_ms, static_cast<Mode>(c.goto_state));
  }
  if (r.accepted) {
    return;
  }
  if (r.reason == Reject::WrongState) {
    wrong_state(out, state(), c.states);
    return;
  }
  refuse(out, Reason::Refused, static_cast<std::uint8_t>(r.reason));
  text(out, to_string(r.reason));
  if (r.reason == Reject::RateAboveThreshold) {
    const RateInput w = target_.rate();
    text(out, ": rate ");
    text_int(out, w.omega_mdps);
    text(out, " mdeg/s >= omega_hys1 ");
    text_int(out, mm_.config().omega_hys1_mdps);
    text(out, " mdeg/s");
  } else if (r.reason == Reject::RateUnknown) {
    text(out, " (no rate estimate, not detumbled)");
  }
}

void TcDispatcher::set_config(std::uint8_t param_id, std::int64_t v, TcReply& out) {
  const dict::ParamSpec* spec = dict::find_param(param_id);
  ConfigParams cfg = target_.config();
  std::int64_t lo = 0, hi = 0;
  if (spec == nullptr || !config_set(cfg, param_id, v)) {
    refuse(out, Reason::Failed, 0);
    text(out, "parameter not stored on this board");
    return;
  }
  config_range(target_.config(), *spec, lo, hi);
  if (v < lo || v > hi) {
    out_of_range(out, 0, spec->name, v, lo, hi, spec->unit);
    if (config_range_is_dynamic(param_id)) {
      text(out, " (omega_hys1 < omega_hys2, omega_hys3)");
    }
    return;
  }
  if (validate(cfg) != Status::Ok || target_.write_config(cfg) != Status::Ok) {
    refuse(out, Reason::Failed, 0);
    text(out, "parameter store write failed");
  }
}

void TcDispatcher::drivers(std::uint8_t driver, bool on, TcReply& out) {
  ConfigParams cfg = target_.config();
  const std::uint16_t bit = static_cast<std::uint16_t>(1U << (driver - 1U));
  cfg.drivers_enabled = static_cast<std::uint16_t>(on ? (cfg.drivers_enabled | bit) : (cfg.drivers_enabled & ~bit));
  if (target_.write_config(cfg) != Status::Ok) {
    refuse(out, Reason::Failed, 0);
    text(out, "parameter store write failed");
    return;
  }
  target_.driver_override(driver, on);
}

// |q|^2 in Q30 within 2 % of 1 (|q| within about 1 %): the reference must be a rotation.
void TcDispatcher::attitude_ref(std::size_t slot, const dict::Value* q, TcReply& out) {
  constexpr std::int64_t kOne = 32767LL * 32767LL;
  constexpr std::int64_t kLo = kOne - kOne / 50, kHi = kOne + kOne / 50;
  std::int64_t n2 = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    n2 += q[k].i * q[k].i;
  }
  if (n2 < kLo || n2 > kHi) {
    out_of_range(out, 0, "|q|^2 (Q30)", n2, kLo, kHi, "-");
    text(out, " (unit quaternion)");
    return;
  }
  ConfigParams cfg = target_.config();
  for (std::size_t k = 0; k < 4; ++k) {
    cfg.ref_q15[slot][k] = static_cast<std::int16_t>(q[k].i);
  }
  if (target_.write_config(cfg) != Status::Ok) {
    refuse(out, Reason::Failed, 0);
    text(out, "parameter store write failed");
  }
}

void TcDispatcher::test_step(const dict::Value* a, TcReply& out) {
  TestSequence s = target_.test_sequence();
  TestStep& st = s.steps[static_cast<std::size_t>(a[0].i) & 7U];
  for (std::size_t k = 0; k < 3; ++k) {
    st.m_B[k] = static_cast<std::int8_t>(a[1 + k].i);
  }
  st.duration_s = static_cast<std::uint8_t>(a[4].i);
  if (target_.write_test_sequence(s) != Status::Ok) {
    refuse(out, Reason::Failed, 0);
    text(out, "parameter store write failed");
  }
}

void TcDispatcher::tle(const std::uint8_t* lines, TcReply& out) {
  const TleUpload r = target_.upload_tle(lines);
  if (r.status != Status::Ok) {
    refuse(out, Reason::Failed, 0);
    text(out, "TLE: ");
    if (r.field != nullptr && r.field[0] != '\0') {
      text(out, r.field);
      text(out, ": ");
    }
    text(out, r.reason);
    return;
  }
  put_int(out, dict::ValueType::U8, r.epoch_year);
  put_int(out, dict::ValueType::U32, r.epoch_day_x1e3);
}

void TcDispatcher::parameter(const TcFrame& f, std::uint64_t /*t_ms*/, TcReply& out) {
  const std::uint8_t op = f.payload_len > 0U ? f.payload[0] : 0U;
  const std::uint8_t id = f.payload_len > 1U ? f.payload[1] : 0U;
  head(out, op, Reason::Ok, 0);
  out.data[1] = id;  // parameter reply: [op][id][reason]
  out.data[2] = 0;
  const auto fail = [&](Reason r, const char* why) {
    out.reason = r;
    out.data[2] = static_cast<std::uint8_t>(r);
    out.len = 3;
    text(out, why);
  };
  const dict::ParamSpec* spec = f.payload_len > 1U ? dict::find_param(id) : nullptr;
  if (op != dict::kParamGet && op != dict::kParamSet) {
    fail(Reason::BadRequest, "op must be 1 (get) or 2 (set)");
    finish(out);
    return;
  }
  std::size_t body = f.payload_len;
  if (op == dict::kParamSet) {
    if (!authenticated(f, body, out)) {
      out.data[1] = id;
      out.data[2] = static_cast<std::uint8_t>(Reason::NotAuthenticated);
      return;
    }
  }
  if (spec == nullptr || (spec->nodes & board_mask_) == 0U) {
    fail(Reason::UnknownParam, "unknown parameter on this board");
    finish(out);
    return;
  }
  if (op == dict::kParamGet && f.payload_len != 2U) {
    fail(Reason::BadLength, "get takes exactly [1][id]");
    finish(out);
    return;
  }
  std::int64_t cur = 0;
  dict::Value value;
  const bool in_config = config_get(target_.config(), id, cur);
  if (!in_config && !target_.extra_param(id, value)) {
    fail(Reason::UnknownParam, "parameter not stored on this board");
    finish(out);
    return;
  }
  if (op == dict::kParamSet) {
    dict::Value nv;
    const dict::Verdict v = dict::decode_param_value(*spec, f.payload + 2, body >= 2U ? body - 2U : 0U, nv);
    const dict::CommandSpec* setter = setter_of(id);
    const std::uint8_t states = setter != nullptr ? setter->states : kPoweredStates;
    if (v.reason != Reason::Ok) {
      fail(v.reason, v.reason == Reason::OutOfRange ? "value outside " : dict::to_string(v.reason));
      if (v.reason == Reason::OutOfRange && spec->range.type != dict::ValueType::F32) {
        text_range(out, spec->range.imin, spec->range.imax, spec->unit);
      } else if (v.reason == Reason::OutOfRange) {
        text(out, "its f32 range (dictionary) or NaN");
      }
    } else if ((states & (1U << state())) == 0U) {
      wrong_state(out, state(), states);
      out.data[1] = id;
      out.data[2] = static_cast<std::uint8_t>(Reason::WrongState);
    } else if (in_config) {
      set_config(id, nv.i, out);
      out.data[1] = id;
      out.data[2] = static_cast<std::uint8_t>(out.reason);
    } else if (target_.set_extra_param(id, nv) != Status::Ok) {
      fail(Reason::Failed, "write failed");
    }
    if (out.reason != Reason::Ok) {
      finish(out);
      return;
    }
    cur = nv.i;
    value = nv;
  }
  out.len = 3;
  if (in_config) {
    value.i = cur;
  }
  put(out, spec->range.type, value);
  finish(out);
}

SystemRequest TcDispatcher::reboot(const TcFrame& f) {
  std::size_t body = 0;
  TcReply unused;
  if (!authenticated(f, body, unused)) {
    return SystemRequest::None;
  }
  const std::uint32_t magic = body == 4U ? dict::load_be(f.payload, 4) : 0U;
  if (magic == 0x80078007U) {  // libcsp CSP_REBOOT_MAGIC (docs/CSP.md)
    ++n_.accepted;
    return SystemRequest::Reboot;
  }
  if (magic == 0xD1E5529AU) {  // libcsp CSP_REBOOT_SHUTDOWN_MAGIC
    ++n_.accepted;
    return SystemRequest::Shutdown;
  }
  ++n_.rejected;
  return SystemRequest::None;
}

}  // namespace adcs::modes
