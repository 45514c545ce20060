#include "host_sim/eps/eps_core.hpp"

#include <cstring>
#include <string>

#include "modes/adcs_params.hpp"

namespace adcs::sim {

EpsCore::EpsCore(hal::Nvm& nvm, PowerSwitch& sw)
    : store_(nvm, modes::adcs_record_specs(), modes::kRecCount), auth_(store_, nullptr), sw_(sw) {}

Status EpsCore::init() {
  const Status s = store_.init();
  auth_.load();
  std::uint8_t b[modes::kConfigSize];
  if (store_.read(modes::kRecConfig, b, sizeof b) == Status::Ok) {
    const std::uint8_t d = modes::decode_config(b).default_adcs;
    default_ = (d == 1 || d == 2) ? d : 1;
  }
  power(default_, true);
  return s;
}

Status EpsCore::provision_key(std::uint8_t key_id, const std::uint8_t* key) {
  std::uint8_t kb[modes::kKeyRecSize];
  if (store_.read(modes::kRecKey, kb, sizeof kb) == Status::Ok && modes::decode_key(kb).key_set == 1) {
    const modes::KeyRecord k = modes::decode_key(kb);
    return k.key_id == key_id && modes::ct_equal(k.key, key, modes::kKeySize) ? Status::Ok : Status::Busy;
  }
  modes::KeyRecord k;
  std::memcpy(k.key, key, modes::kKeySize);
  k.key_id = key_id;
  k.key_set = 1;
  modes::encode(k, kb);
  const Status s = store_.write(modes::kRecKey, kb, sizeof kb);
  auth_.load();
  return s;
}

void EpsCore::power(int board, bool on) {
  const std::uint8_t bit = static_cast<std::uint8_t>(1U << (board - 1));
  if (((powered_ & bit) != 0) == on) {
    return;
  }
  powered_ = static_cast<std::uint8_t>(on ? (powered_ | bit) : (powered_ & ~bit));
  ++n_.switch_events;
  sw_.set(board, on);
}

Status EpsCore::set_default(std::uint8_t board) {
  std::uint8_t b[modes::kConfigSize];
  modes::ConfigParams c;
  if (store_.read(modes::kRecConfig, b, sizeof b) == Status::Ok) {
    c = modes::decode_config(b);
  }
  c.default_adcs = board;
  modes::encode(c, b);
  const Status s = store_.write(modes::kRecConfig, b, sizeof b);
  if (s == Status::Ok) {
    default_ = board;
  }
  return s;
}

void EpsCore::command(const modes::TcFrame& f, std::vector<std::uint8_t>& reply) {
  using dict::Reason;
  const std::uint8_t id = f.payload_len > 0 ? f.payload[0] : 0;
  const dict::CommandSpec* c = dict::find_command(id);
  reply.assign({id, 0, 0});
  auto refuse = [&](Reason r, std::uint8_t detail, const std::string& why) {
    reply[1] = static_cast<std::uint8_t>(r);
    reply[2] = detail;
    reply.insert(reply.end(), why.begin(), why.end());
  };
  std::size_t body = f.payload_len;
  if (c != nullptr && c->auth == dict::Auth::Session) {
    const modes::AuthResult a = auth_.verify(f, body);
    if (a != modes::AuthResult::Accepted) {
      ++n_.auth_refused;
      refuse(Reason::NotAuthenticated, static_cast<std::uint8_t>(a), std::string("authentication: ") + modes::to_string(a));
      return;
    }
  }
  dict::DecodedCommand d;
  const dict::Verdict v = dict::decode_command(f.payload, body, dict::node::kEpsMask, dict::kAnyState, d);
  if (v.reason != Reason::Ok) {
    ++n_.rejected;
    refuse(v.reason, v.arg, dict::to_string(v.reason));
    return;
  }
  const int board = d.spec->n_args > 0 ? static_cast<int>(d.args[0].i) : 0;
  switch (id) {
    case dict::cmd::kAdcsOn: power(board == 0 ? default_ : board, true); break;
    case dict::cmd::kAdcsOff:
      for (int b = 1; b <= 2; ++b) {
        if (board == 0 || board == b) power(b, false);
      }
      break;
    case dict::cmd::kAdcsSetDefault:
      if (set_default(static_cast<std::uint8_t>(board)) != Status::Ok) {
        ++n_.rejected;
        refuse(Reason::Failed, 0, "EEPROM write failed");
        return;
      }
      break;
    default: break;  // EPS_STATUS
  }
  ++n_.accepted;
  reply.push_back(powered_);
  reply.push_back(default_);
  if (id == dict::cmd::kEpsStatus) {
    reply.push_back(static_cast<std::uint8_t>(n_.switch_events >> 8));
    reply.push_back(static_cast<std::uint8_t>(n_.switch_events));
  }
}

}  // namespace adcs::sim
