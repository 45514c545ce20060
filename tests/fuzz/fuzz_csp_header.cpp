// libFuzzer harness: CSP v1 (32-bit) / v2 (48-bit) header parsing and packing.
// Input: byte 0 selects the version; the next 4 / 6 bytes are a wire header; the following
// 8 bytes are a CspId with arbitrary (possibly out-of-width) fields.
// Properties: read_header -> write_header reproduces the wire bytes exactly (every bit of
// both layouts is a field); unpack(word) packs back to word; pack() succeeds iff
// header_fits(), and then unpack(pack(id)) == id; write_header refuses what does not fit.
#include <cstring>

#include "can_protocol/csp_header.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

using namespace adcs;
using namespace adcs::csp;

bool same_id(const CspId& a, const CspId& b) {
  return a.prio == b.prio && a.src == b.src && a.dst == b.dst && a.dport == b.dport &&
         a.sport == b.sport && a.flags == b.flags;
}

void check_wire(Version v, const std::uint8_t* wire) {
  const CspId id = read_header(wire, v);
  FUZZ_CHECK(header_fits(id, v));
  std::uint8_t back[6]{};
  FUZZ_CHECK(write_header(id, v, back) == Status::Ok);
  FUZZ_CHECK(std::memcmp(back, wire, header_size(v)) == 0);
}

void check_word(Version v, std::uint64_t word) {
  if (v == Version::V1) {
    const auto w = static_cast<std::uint32_t>(word);
    const Result<std::uint32_t> r = pack_v1(unpack_v1(w));
    FUZZ_CHECK(r.ok() && r.value() == w);
  } else {
    const std::uint64_t w = word & 0xFFFFFFFFFFFFull;
    const Result<std::uint64_t> r = pack_v2(unpack_v2(w));
    FUZZ_CHECK(r.ok() && r.value() == w);
  }
}

void check_id(Version v, const CspId& id) {
  const bool fits = header_fits(id, v);
  std::uint8_t out[6]{};
  const Status ws = write_header(id, v, out);
  FUZZ_CHECK((ws == Status::Ok) == fits);
  if (v == Version::V1) {
    const Result<std::uint32_t> r = pack_v1(id);
    FUZZ_CHECK(r.ok() == fits);
    if (fits) {
      FUZZ_CHECK(same_id(unpack_v1(r.value()), id));
    }
  } else {
    const Result<std::uint64_t> r = pack_v2(id);
    FUZZ_CHECK(r.ok() == fits);
    if (fits) {
      FUZZ_CHECK(r.value() <= 0xFFFFFFFFFFFFull);
      FUZZ_CHECK(same_id(unpack_v2(r.value()), id));
    }
  }
  if (fits) {
    FUZZ_CHECK(same_id(read_header(out, v), id));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const Version v = (in.u8() & 1u) != 0u ? Version::V2 : Version::V1;
  std::uint8_t wire[6]{};
  in.bytes(wire, header_size(v));
  check_wire(v, wire);
  std::uint64_t word = 0;
  for (std::size_t i = 0; i < header_size(v); ++i) {
    word = word << 8 | wire[i];
  }
  check_word(v, word);
  CspId id;
  id.prio = in.u8();
  id.src = in.u16();
  id.dst = in.u16();
  id.dport = in.u8();
  id.sport = in.u8();
  id.flags = in.u8();
  check_id(v, id);
  return 0;
}
