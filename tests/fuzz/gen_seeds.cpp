// Writes the seed corpora of the fuzz harnesses from valid encodings (run by
// scripts/fuzz.sh --seeds; the output is checked in under tests/fuzz/corpus/<harness>/).
//   cfp_reassembly: whole packets (lengths 0, 1, 2, 5, 10, 31, 100, 256) of both versions
//                   fragmented by cfp1/cfp2::encode, as 14-byte frame records;
//   csp_header:     the two hand-derived vectors of docs/CSP.md plus their CspId;
//   decoders:       ping, CMP ident, if_stats, ps, uptime requests and a packet for a bound
//                   socket, in both versions.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "can_protocol/cfp.hpp"
#include "can_protocol/csp_header.hpp"

namespace {

using namespace adcs;
using namespace adcs::csp;
using Bytes = std::vector<std::uint8_t>;

void write_file(const std::string& dir, const std::string& name, const Bytes& b) {
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::perror(path.c_str());
    return;
  }
  std::fwrite(b.data(), 1, b.size(), f);
  std::fclose(f);
}

CspId id_for(Version v) {
  CspId id;
  id.prio = 2;
  id.src = 10;
  id.dst = 4;
  id.dport = 1;
  id.sport = 40;
  id.flags = v == Version::V1 ? 0x00 : 0x01;
  return id;
}

void put32(Bytes& b, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) {
    b.push_back(static_cast<std::uint8_t>(x >> s));
  }
}

void seeds_reassembly(const std::string& dir) {
  const std::size_t lens[] = {0, 1, 2, 5, 10, 31, 100, 256};
  for (int vi = 0; vi < 2; ++vi) {
    const Version v = vi == 0 ? Version::V1 : Version::V2;
    for (std::size_t len : lens) {
      Packet p;
      p.id = id_for(v);
      p.length = static_cast<std::uint16_t>(len);
      for (std::size_t i = 0; i < len; ++i) {
        p.data[i] = static_cast<std::uint8_t>(i * 7 + 3);
      }
      hal::CanFrame fr[kMaxFramesPerPacket];
      std::size_t n = 0;
      const Status s = v == Version::V1 ? cfp1::encode(p, 4, 0x2A5, fr, kMaxFramesPerPacket, n)
                                        : cfp2::encode(p, 10, 1, fr, kMaxFramesPerPacket, n);
      if (s != Status::Ok) {
        std::fprintf(stderr, "encode failed\n");
        continue;
      }
      Bytes b{static_cast<std::uint8_t>(vi)};
      for (std::size_t k = 0; k < n; ++k) {
        put32(b, fr[k].id);
        b.push_back(fr[k].dlc);
        b.insert(b.end(), fr[k].data, fr[k].data + 8);
        b.push_back(k + 1 == n ? 200 : 0);  // time step after the last frame: a timeout
      }
      write_file(dir, "v" + std::to_string(vi + 1) + "_len" + std::to_string(len), b);
    }
  }
}

void seeds_header(const std::string& dir) {
  // docs/CSP.md vectors.
  const Bytes v1{0x00, 0x94, 0x50, 0x68, 0x01, 0, 2, 0, 10, 0, 5, 1, 40, 1};
  const Bytes v2{0x01, 0x92, 0x34, 0x2a, 0xf0, 0x78, 0x49, 2, 0x0A, 0xBC, 0x12, 0x34, 7, 33, 9};
  write_file(dir, "v1_doc_vector", v1);
  write_file(dir, "v2_doc_vector", v2);
}

void seeds_decoders(const std::string& dir) {
  struct Req {
    const char* name;
    std::uint8_t dport;
    Bytes payload;
  };
  const std::vector<Req> reqs = {
      {"ping", 1, {1, 2, 3, 4, 5, 6, 7, 8}},
      {"cmp_ident", 0, {0x00, 0x01}},
      {"cmp_ident_ext", 0, {0x00, 0x41}},
      {"cmp_if_stats", 0, {0x00, 0x03, 'C', 'A', 'N', 0, 0, 0, 0, 0, 0, 0, 0}},
      {"ps", 2, {0x55}},
      {"uptime", 6, {}},
      {"memfree", 3, {}},
      {"socket10", 10, {0xDE, 0xAD}},
      {"conn11", 11, {0xBE, 0xEF, 0x01}},
  };
  for (int vi = 0; vi < 2; ++vi) {
    const Version v = vi == 0 ? Version::V1 : Version::V2;
    for (const Req& r : reqs) {
      CspId id = id_for(v);
      id.flags = 0;
      id.dport = r.dport;
      std::uint8_t hdr[6]{};
      if (write_header(id, v, hdr) != Status::Ok) {
        continue;
      }
      Bytes b{static_cast<std::uint8_t>(vi)};
      b.insert(b.end(), hdr, hdr + header_size(v));
      b.push_back(static_cast<std::uint8_t>(r.payload.size()));
      b.insert(b.end(), r.payload.begin(), r.payload.end());
      b.push_back(1);  // time step
      write_file(dir, std::string("v") + std::to_string(vi + 1) + "_" + r.name, b);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_ROOT\n", argv[0]);
    return 2;
  }
  const std::string root = argv[1];
  seeds_reassembly(root + "/cfp_reassembly");
  seeds_header(root + "/csp_header");
  seeds_decoders(root + "/decoders");
  return 0;
}
