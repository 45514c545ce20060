#include "tests/fuzz/fuzz_dictionary_slot.hpp"

namespace adcs::fuzz {

// DICTIONARY DECODER SLOT: decode `payload` with every dictionary decoder here (each must
// accept arbitrary bytes without a sanitizer report, refusing what it cannot parse).
void decode_dictionary(const std::uint8_t* payload, std::size_t n) {
  (void)payload;
  (void)n;
}

}  // namespace adcs::fuzz
