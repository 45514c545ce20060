// Dictionary look-ups and value text <-> wire conversions for the ground tool (host only).
// Names are matched case-insensitively; everything comes from the generated tables.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "can_protocol/dictionary/decoder.hpp"

namespace adcs::ground {

struct NodeRef {
  std::string name;          //!< dictionary name, or "node<addr>" for a bare address
  std::uint16_t address = 0;
  std::uint8_t mask = dict::kAnyNode;  //!< board mask, kAnyNode if unknown
};

/// NODE argument: a dictionary node name or a CSP address (0..max for the version).
NodeRef resolve_node(const std::string& text, std::uint16_t max_address);
const dict::CommandSpec& find_command(const std::string& name);
/// Index into dict::kParams.
std::size_t find_param(const std::string& name);
const dict::BufferSpec& find_buffer(const std::string& name);

/// Parse text as a value of range.type and check it against the range (UsageError with the
/// range on failure). what: "argument 'duration' of SAMPLE".
dict::Value parse_value(const std::string& text, const dict::Range& range, const std::string& what,
                        const char* unit = nullptr);
std::string range_text(const dict::Range& r, const char* unit);
/// Value as text (integers exactly, f32 with 9 significant digits).
std::string value_text(dict::ValueType t, const dict::Value& v);
double value_number(dict::ValueType t, const dict::Value& v);
/// "SAMPLE DURATION  (duration: u16 0..6000 s)" plus the help text.
std::string command_usage(const dict::CommandSpec& c);
std::string lower(std::string s);

}  // namespace adcs::ground
