// Telecommand authentication; see tc_auth.hpp.
#include "modes/tc_auth.hpp"

#include <cstring>

namespace adcs::modes {

namespace {

void put_be64(std::uint8_t* p, std::uint64_t v) {
  for (unsigned k = 0; k < 8; ++k) p[k] = static_cast<std::uint8_t>(v >> (56U - 8U * k));
}
std::uint64_t get_be64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (unsigned k = 0; k < 8; ++k) v = (v << 8) | p[k];
  return v;
}

/// Feed the authenticated fields into a keyed HMAC (begin() already called).
void feed(HmacSha256& mac, std::uint8_t key_id, std::uint64_t seq, const TcFrame& f, std::size_t body_len) {
  const std::uint8_t label[4] = {'A', 'T', 'C', '1'};
  mac.update(label, sizeof label);
  std::uint8_t pre[10];
  pre[0] = key_id;
  put_be64(pre + 1, seq);
  pre[9] = static_cast<std::uint8_t>(f.header_len);
  mac.update(pre, sizeof pre);
  mac.update(f.header, f.header_len);
  const std::uint8_t mid[3] = {f.port, static_cast<std::uint8_t>(body_len >> 8), static_cast<std::uint8_t>(body_len)};
  mac.update(mid, sizeof mid);
  mac.update(f.payload, body_len);
}

/// Key-wrap pad HMAC(K_root, "AKW1" | seq(8, BE) | next key id): unique per accepted seq.
void key_pad(HmacSha256& root, std::uint64_t seq, std::uint8_t new_key_id, std::uint8_t pad[kSha256Digest]) {
  std::uint8_t msg[4 + 8 + 1] = {'A', 'K', 'W', '1'};
  put_be64(msg + 4, seq);
  msg[12] = new_key_id;
  root.begin();
  root.update(msg, sizeof msg);
  root.finish(pad);
}

bool all_zero(const std::uint8_t* p, std::size_t n) {
  std::uint8_t acc = 0;
  for (std::size_t i = 0; i < n; ++i) acc = static_cast<std::uint8_t>(acc | p[i]);
  return acc == 0;
}

}  // namespace

TcAuthenticator::TcAuthenticator(ParamStore& store, const std::uint8_t* root_key, AuthConfig cfg)
    : store_(store), cfg_(cfg) {
  root_set_ = root_key != nullptr && !all_zero(root_key, kKeySize);
  if (root_set_) root_.set_key(root_key, kKeySize);
}

void TcAuthenticator::load() {
  key_set_ = false;
  std::uint8_t kb[kKeyRecSize];
  if (store_.read(kRecKey, kb, sizeof kb) == Status::Ok) {
    KeyRecord k = decode_key(kb);
    key_set_ = k.key_set == 1 && k.key_id != 0 && k.key_id != kRootKeyId;
    key_id_ = k.key_id;
    if (key_set_) session_.set_key(k.key, kKeySize);
    std::memset(k.key, 0, sizeof k.key);
  }
  std::memset(kb, 0, sizeof kb);
  std::uint8_t rb[kReplaySize];
  last_seq_ = store_.read(kRecReplay, rb, sizeof rb) == Status::Ok ? decode_replay(rb).last_seq : 0;
}

void TcAuthenticator::sign(const std::uint8_t* key, std::uint8_t key_id, std::uint64_t seq, const TcFrame& f,
                           std::size_t body_len, std::uint8_t trailer[kTrailerSize]) {
  HmacSha256 mac;
  mac.set_key(key, kKeySize);
  mac.begin();
  feed(mac, key_id, seq, f, body_len);
  std::uint8_t d[kSha256Digest];
  mac.finish(d);
  mac.wipe();
  trailer[0] = key_id;
  put_be64(trailer + 1, seq);
  std::memcpy(trailer + 9, d, kTagSize);
}

void TcAuthenticator::wrap_key(const std::uint8_t* root_key, std::uint64_t seq, std::uint8_t new_key_id,
                               const std::uint8_t* new_key, std::uint8_t wrapped[kKeySize]) {
  HmacSha256 mac;
  mac.set_key(root_key, kKeySize);
  std::uint8_t pad[kSha256Digest];
  key_pad(mac, seq, new_key_id, pad);
  mac.wipe();
  for (std::size_t i = 0; i < kKeySize; ++i) wrapped[i] = static_cast<std::uint8_t>(new_key[i] ^ pad[i]);
}

AuthResult TcAuthenticator::check(HmacSha256& mac, std::uint8_t want_id, const TcFrame& f,
                                  std::size_t& body_len, std::uint64_t& seq) const {
  if (f.payload_len < kTrailerSize || f.header_len > 255 || f.payload_len - kTrailerSize > 0xFFFF) {
    return AuthResult::TooShort;
  }
  body_len = f.payload_len - kTrailerSize;
  const std::uint8_t* tr = f.payload + body_len;
  if (tr[0] != want_id) return AuthResult::WrongKeyId;
  seq = get_be64(tr + 1);
  mac.begin();
  feed(mac, want_id, seq, f, body_len);
  std::uint8_t d[kSha256Digest];
  mac.finish(d);
  if (!ct_equal(d, tr + 9, kTagSize)) return AuthResult::BadTag;
  return AuthResult::Accepted;
}

Status TcAuthenticator::persist_seq(std::uint64_t seq) {
  std::uint8_t rb[kReplaySize];
  encode(ReplayRecord{seq}, rb);
  const Status s = store_.write(kRecReplay, rb, sizeof rb);
  if (s == Status::Ok) last_seq_ = seq;
  return s;
}

AuthResult TcAuthenticator::verify(const TcFrame& f, std::size_t& body_len) {
  body_len = 0;
  if (store_.security_lost()) return refuse(AuthResult::SecurityLost);
  if (!key_set_) return refuse(AuthResult::NoKey);
  std::uint64_t seq = 0;
  std::size_t n = 0;
  const AuthResult r = check(session_, key_id_, f, n, seq);
  if (r != AuthResult::Accepted) return refuse(r);
  if (seq <= last_seq_) return refuse(AuthResult::Replay);
  if (seq - last_seq_ > cfg_.window) return refuse(AuthResult::OutsideWindow);
  if (persist_seq(seq) != Status::Ok) return refuse(AuthResult::PersistFailed);
  body_len = n;
  return AuthResult::Accepted;
}

AuthResult TcAuthenticator::rekey(const TcFrame& f, std::size_t body_offset) {
  if (!root_set_) return refuse(AuthResult::BadRekey);
  std::uint64_t seq = 0;
  std::size_t n = 0;
  const AuthResult r = check(root_, kRootKeyId, f, n, seq);
  if (r != AuthResult::Accepted) return refuse(r);
  std::uint8_t rb[kReplaySize];
  const bool counter_known = store_.read(kRecReplay, rb, sizeof rb) == Status::Ok;
  // With the counter lost the floor in the body is all we have (residual risk: docs/MODES.md).
  if (counter_known && seq <= last_seq_) return refuse(AuthResult::Replay);
  if (body_offset > n || n - body_offset != kRekeyBodySize) return refuse(AuthResult::BadRekey);
  const std::uint8_t* body = f.payload + body_offset;
  const std::uint8_t new_id = body[0];
  if (new_id == 0 || new_id == kRootKeyId) return refuse(AuthResult::BadRekey);
  const std::uint64_t floor = get_be64(body + 1);
  KeyRecord k;
  std::uint8_t pad[kSha256Digest];
  key_pad(root_, seq, new_id, pad);
  for (std::size_t i = 0; i < kKeySize; ++i) k.key[i] = static_cast<std::uint8_t>(body[9 + i] ^ pad[i]);
  std::memset(pad, 0, sizeof pad);
  k.key_id = new_id;
  k.key_set = 1;
  // Counter first: if the key write is then cut, the re-key is lost but not replayable.
  if (persist_seq(seq > floor ? seq : floor) != Status::Ok) return refuse(AuthResult::PersistFailed);
  std::uint8_t kb[kKeyRecSize];
  encode(k, kb);
  std::memset(k.key, 0, sizeof k.key);
  const Status s = store_.write(kRecKey, kb, sizeof kb);
  std::memset(kb, 0, sizeof kb);
  if (s != Status::Ok) return refuse(AuthResult::PersistFailed);
  load();
  return AuthResult::Accepted;
}

}  // namespace adcs::modes
