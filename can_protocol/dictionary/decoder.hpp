// Decoder and encoder for dictionary-driven telecommands and parameters (flight code,
// header-only: no heap, bounded loops). The ground tool runs the same decoder on what it is
// about to send, so a range/type error is reported before anything goes on the bus.
// Integer only (ADCS1 is float-free): f32 ranges are compared on the IEEE-754 bit patterns.
// Wire formats: docs/DICTIONARY.md. Tables: dictionary_gen.hpp (generated).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "can_protocol/dictionary/dictionary_gen.hpp"
#include "can_protocol/dictionary/types.hpp"

namespace adcs::dict {

/// Why a request was refused (byte 1 of every reply; docs/DICTIONARY.md).
enum class Reason : std::uint8_t {
  Ok = 0,
  UnknownCommand = 1,
  WrongNode = 2,
  BadLength = 3,
  OutOfRange = 4,
  WrongState = 5,
  BadFormat = 6,
  UnknownParam = 7,
  ReadOnly = 8,
  BadRequest = 9,
  UnknownBuffer = 10,
  NotAuthenticated = 11,  //!< detail: modes::AuthResult
  Refused = 12,           //!< a guard refused it; detail: modes::Reject
  Failed = 13,            //!< the board could not carry it out (storage, TLE parse)
};

constexpr const char* to_string(Reason r) {
  switch (r) {
    case Reason::Ok: return "ok";
    case Reason::UnknownCommand: return "unknown command";
    case Reason::WrongNode: return "not accepted by this node";
    case Reason::BadLength: return "wrong request length";
    case Reason::OutOfRange: return "argument out of range";
    case Reason::WrongState: return "not accepted in the current state";
    case Reason::BadFormat: return "bad format";
    case Reason::UnknownParam: return "unknown parameter";
    case Reason::ReadOnly: return "parameter is read-only";
    case Reason::BadRequest: return "bad request";
    case Reason::UnknownBuffer: return "unknown buffer";
    case Reason::NotAuthenticated: return "not authenticated";
    case Reason::Refused: return "refused by a guard";
    case Reason::Failed: return "failed on board";
  }
  return "unknown reason";
}

inline constexpr std::size_t kMaxArgs = 6;
inline constexpr std::uint8_t kAnyState = 0xFF;  //!< decode_command: skip the state check
inline constexpr std::uint8_t kAnyNode = 0xFF;   //!< decode_command: skip the node check
inline constexpr std::uint8_t kParamGet = 1;
inline constexpr std::uint8_t kParamSet = 2;
inline constexpr std::uint8_t kTelemetryRequest = 1;

/// One decoded value. Integers in i, f32 in f, tle/key point into the request.
struct Value {
  ValueType type = ValueType::U8;
  std::int64_t i = 0;
  float f = 0.0F;
  const std::uint8_t* bytes = nullptr;
};

struct Verdict {
  Reason reason = Reason::Ok;
  std::uint8_t arg = 0;  //!< argument index for OutOfRange / BadFormat
};

struct DecodedCommand {
  const CommandSpec* spec = nullptr;
  Value args[kMaxArgs]{};
};

template <class T, std::size_t N>
constexpr std::size_t count_of(const T (&)[N]) { return N; }

inline const CommandSpec* find_command(std::uint8_t id) {
  for (const CommandSpec& c : kCommands) {
    if (c.id == id) {
      return &c;
    }
  }
  return nullptr;
}

inline const ParamSpec* find_param(std::uint8_t id) {
  for (const ParamSpec& p : kParams) {
    if (p.id == id) {
      return &p;
    }
  }
  return nullptr;
}

inline const BufferSpec* find_buffer(std::uint8_t id) {
  for (const BufferSpec& b : kBuffers) {
    if (b.id == id) {
      return &b;
    }
  }
  return nullptr;
}

// ---- big-endian scalars ----
inline std::uint32_t load_be(const std::uint8_t* p, std::size_t n) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < n && k < 4u; ++k) {
    v = (v << 8) | p[k];
  }
  return v;
}

inline void store_be(std::uint8_t* p, std::uint32_t v, std::size_t n) {
  for (std::size_t k = 0; k < n && k < 4u; ++k) {
    p[n - 1u - k] = static_cast<std::uint8_t>(v >> (8u * k));
  }
}

/// Read one value of type t from p (wire_size(t) bytes available).
inline Value load_value(ValueType t, const std::uint8_t* p) {
  Value v;
  v.type = t;
  const bool blob = t == ValueType::Tle || t == ValueType::Key;
  const std::uint32_t raw = blob ? 0u : load_be(p, wire_size(t));
  switch (t) {
    case ValueType::U8:
    case ValueType::U16:
    case ValueType::U32: v.i = static_cast<std::int64_t>(raw); break;
    // Two's complement sign extension done arithmetically (no signed-char conversions).
    case ValueType::I8: v.i = static_cast<std::int64_t>(raw & 0xFFu) - ((raw & 0x80u) != 0u ? 0x100 : 0); break;
    case ValueType::I16: v.i = static_cast<std::int64_t>(raw & 0xFFFFu) - ((raw & 0x8000u) != 0u ? 0x10000 : 0); break;
    case ValueType::I32: v.i = static_cast<std::int32_t>(raw); break;
    case ValueType::F32: std::memcpy(&v.f, &raw, sizeof raw); break;
    case ValueType::Tle:
    case ValueType::Key: v.bytes = p; break;
  }
  return v;
}

/// Write v as type t; returns the bytes written (tle/key: copies them from v.bytes).
inline std::size_t store_value(ValueType t, const Value& v, std::uint8_t* p) {
  const std::size_t n = wire_size(t);
  if (t == ValueType::Tle || t == ValueType::Key) {
    if (v.bytes != nullptr) {
      std::memcpy(p, v.bytes, n);
    }
    return n;
  }
  std::uint32_t raw = static_cast<std::uint32_t>(v.i);
  if (t == ValueType::F32) {
    std::memcpy(&raw, &v.f, sizeof raw);
  }
  store_be(p, raw, n);
  return n;
}

/// Modulo-10 checksum of a TLE line: digits count their value, '-' counts 1 (NORAD format).
inline bool tle_line_ok(const std::uint8_t* line, char line_no) {
  if (line[0] != static_cast<std::uint8_t>(line_no) || line[1] != ' ') {
    return false;
  }
  unsigned sum = 0;
  for (std::size_t k = 0; k + 1 < kTleLineLen; ++k) {
    const std::uint8_t c = line[k];
    if (c < 0x20u || c > 0x7Eu) {
      return false;
    }
    sum += (c >= '0' && c <= '9') ? static_cast<unsigned>(c - '0') : (c == '-' ? 1u : 0u);
  }
  const std::uint8_t last = line[kTleLineLen - 1u];
  return last >= '0' && last <= '9' && static_cast<unsigned>(last - '0') == sum % 10u;
}

/// IEEE-754 single bits -> an integer with the same order (-0 = +0); false for NaN.
/// Integer only, so the f32 range check needs no floating-point unit or soft-float routine.
inline bool f32_order(float f, std::int64_t& key) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  const std::uint32_t mag = b & 0x7FFFFFFFu;
  if (mag > 0x7F800000u) {
    return false;
  }
  key = (b & 0x80000000u) != 0u ? -static_cast<std::int64_t>(mag) : static_cast<std::int64_t>(mag);
  return true;
}

inline bool f32_in_range(float x, float lo, float hi) {
  std::int64_t kx = 0, klo = 0, khi = 0;
  return f32_order(x, kx) && f32_order(lo, klo) && f32_order(hi, khi) && kx >= klo && kx <= khi;
}

/// Type-specific validity: range for numbers, line format and checksums for tle.
inline Reason check_value(const Range& r, const Value& v) {
  switch (r.type) {
    case ValueType::F32:
      return f32_in_range(v.f, r.fmin, r.fmax) ? Reason::Ok : Reason::OutOfRange;  // NaN fails
    case ValueType::Key:
      return v.bytes != nullptr ? Reason::Ok : Reason::BadFormat;
    case ValueType::Tle:
      return (v.bytes != nullptr && tle_line_ok(v.bytes, '1') &&
              tle_line_ok(v.bytes + kTleLineLen, '2'))
                 ? Reason::Ok
                 : Reason::BadFormat;
    default:
      return (v.i >= r.imin && v.i <= r.imax) ? Reason::Ok : Reason::OutOfRange;
  }
}

/// Decode a telecommand request [cmd id][args...]. node_mask: NodeSpec::mask of this board
/// (kAnyNode on the ground); state: current state index (kAnyState on the ground).
inline Verdict decode_command(const std::uint8_t* p, std::size_t n, std::uint8_t node_mask,
                              std::uint8_t state, DecodedCommand& out) {
  if (n < 1u) {
    return {Reason::BadLength, 0};
  }
  const CommandSpec* c = find_command(p[0]);
  if (c == nullptr) {
    return {Reason::UnknownCommand, 0};
  }
  out.spec = c;
  if (node_mask != kAnyNode && (c->nodes & node_mask) == 0u) {
    return {Reason::WrongNode, 0};
  }
  std::size_t need = 1;
  for (std::size_t a = 0; a < c->n_args; ++a) {
    need += wire_size(kArgs[c->first_arg + a].range.type);
  }
  if (n != need) {
    return {Reason::BadLength, 0};
  }
  std::size_t off = 1;
  for (std::size_t a = 0; a < c->n_args && a < kMaxArgs; ++a) {
    const ArgSpec& s = kArgs[c->first_arg + a];
    out.args[a] = load_value(s.range.type, p + off);
    off += wire_size(s.range.type);
    const Reason r = check_value(s.range, out.args[a]);
    if (r != Reason::Ok) {
      return {r, static_cast<std::uint8_t>(a)};
    }
  }
  if (state != kAnyState && (state >= 8u || (c->states & (1u << state)) == 0u)) {
    return {Reason::WrongState, 0};
  }
  return {Reason::Ok, 0};
}

/// Decode and validate the value of a parameter set request (the bytes after [2][id]).
inline Verdict decode_param_value(const ParamSpec& s, const std::uint8_t* p, std::size_t n,
                                  Value& out) {
  if (!s.writable) {
    return {Reason::ReadOnly, 0};
  }
  if (n != wire_size(s.range.type)) {
    return {Reason::BadLength, 0};
  }
  out = load_value(s.range.type, p);
  return {check_value(s.range, out), 0};
}

/// Default value of a parameter.
inline Value param_default(const ParamSpec& s) {
  Value v;
  v.type = s.range.type;
  v.i = s.idefault;
  v.f = s.fdefault;
  return v;
}

}  // namespace adcs::dict
