// Types of the generated dictionary tables (dictionary_gen.hpp, from dictionary/adcs.json by
// scripts/gen_dictionary.py). Flight code: constexpr data only, no heap. Wire encoding of
// every value: big-endian, f32 as its IEEE-754 bit pattern, tle as two 69-character lines,
// key as 32 raw bytes.
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::dict {

enum class ValueType : std::uint8_t { U8, U16, U32, I8, I16, I32, F32, Tle, Key };

inline constexpr std::size_t kTleLineLen = 69;  //!< characters per TLE line (NORAD format)
inline constexpr std::size_t kKeyLen = 32;      //!< bytes of a key value (wrapped session key)

/// How a telecommand is authenticated (modes/tc_auth.hpp trailer).
enum class Auth : std::uint8_t {
  Session,  //!< mutating: session-key trailer required
  Open,     //!< read-only: no trailer
  Root,     //!< re-key: root-key trailer (key id 0xFF)
};

/// Bytes a value of type t occupies on the wire.
constexpr std::size_t wire_size(ValueType t) {
  switch (t) {
    case ValueType::U8:
    case ValueType::I8: return 1;
    case ValueType::U16:
    case ValueType::I16: return 2;
    case ValueType::U32:
    case ValueType::I32:
    case ValueType::F32: return 4;
    case ValueType::Tle: return 2 * kTleLineLen;
    case ValueType::Key: return kKeyLen;
  }
  return 0;
}

constexpr const char* to_string(ValueType t) {
  switch (t) {
    case ValueType::U8: return "u8";
    case ValueType::U16: return "u16";
    case ValueType::U32: return "u32";
    case ValueType::I8: return "i8";
    case ValueType::I16: return "i16";
    case ValueType::I32: return "i32";
    case ValueType::F32: return "f32";
    case ValueType::Tle: return "tle";
    case ValueType::Key: return "key";
  }
  return "?";
}

/// Allowed values: [imin, imax] for integer types, [fmin, fmax] for f32 (NaN never allowed).
struct Range {
  ValueType type = ValueType::U8;
  std::int64_t imin = 0;
  std::int64_t imax = 0;
  float fmin = 0.0F;
  float fmax = 0.0F;
};

struct NodeSpec {
  const char* name;
  std::uint16_t address;  //!< CSP address (fits v1's 5 bits)
  std::uint8_t mask;      //!< bit used in CommandSpec/ParamSpec::nodes (0: not a board)
};

struct ArgSpec {
  const char* name;
  Range range;
  const char* unit;
};

struct FieldSpec {
  const char* name;
  std::uint8_t id;
  ValueType type;
  const char* unit;
};

struct CommandSpec {
  const char* name;
  std::uint8_t id;
  std::uint8_t nodes;         //!< NodeSpec::mask bits of the boards that accept it
  std::uint8_t states;        //!< bit s: accepted in state s
  std::int8_t goto_state;     //!< state entered on success, -1: none
  std::uint8_t first_arg;     //!< index into kArgs
  std::uint8_t n_args;
  std::uint8_t first_reply;   //!< index into kReplyFields
  std::uint8_t n_reply;
  std::int16_t sets_param;    //!< parameter id the command writes (arg 0), -1: none
  Auth auth;                  //!< authentication the command needs
};

struct ParamSpec {
  const char* name;
  std::uint8_t id;
  Range range;
  std::uint8_t nodes;
  bool writable;
  std::int64_t idefault;
  float fdefault;
  const char* unit;
};

struct BufferSpec {
  const char* name;
  std::uint8_t id;
  std::uint16_t rows;
  std::uint8_t first_col;  //!< index into kBufferColumns (which holds kTelemetry indices)
  std::uint8_t n_cols;
};

}  // namespace adcs::dict
