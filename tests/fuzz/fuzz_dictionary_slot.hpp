// Slot for the dictionary decoders (telecommand / telemetry, issue E dictionary/): the
// "decoders" fuzz harness hands every fuzzed CSP payload to decode_dictionary(). Until the
// dictionary lands it does nothing; to add it, call the dictionary's decode functions from
// fuzz_dictionary_slot.cpp and add their library to tests/fuzz/CMakeLists.txt.
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::fuzz {

void decode_dictionary(const std::uint8_t* payload, std::size_t n);

}  // namespace adcs::fuzz
