// SHA-256 vs FIPS 180-4 examples (NIST CSRC "SHA256.pdf" / FIPS 180-2 App. B), HMAC-SHA-256 vs
// RFC 4231 §4.2-4.8. Padding-boundary digests were produced once with Python's hashlib
// (/usr/bin/python3 -c "import hashlib; print(hashlib.sha256(b'a'*n).hexdigest())").
#include "modes/sha256.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace adcs::modes {
namespace {

std::string hex(const std::uint8_t* d, std::size_t n) {
  static const char* k = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += k[d[i] >> 4];
    s += k[d[i] & 15];
  }
  return s;
}

std::string sha(const std::string& m) {
  Sha256 h;
  h.update(reinterpret_cast<const std::uint8_t*>(m.data()), m.size());
  std::uint8_t d[kSha256Digest];
  h.finish(d);
  return hex(d, sizeof d);
}

TEST(Sha256, Fips180Examples) {
  EXPECT_EQ(sha("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  Sha256 h;  // one million 'a', fed in uneven chunks
  const std::string chunk(997, 'a');
  std::size_t left = 1000000;
  while (left > 0) {
    const std::size_t n = left < chunk.size() ? left : chunk.size();
    h.update(reinterpret_cast<const std::uint8_t*>(chunk.data()), n);
    left -= n;
  }
  std::uint8_t d[kSha256Digest];
  h.finish(d);
  EXPECT_EQ(hex(d, 32), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  const std::pair<int, const char*> v[] = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
      {128, "6836cf13bac400e9105071cd6af47084dfacad4e5e302c94bfed24e013afb73e"},
  };
  for (const auto& [n, want] : v) EXPECT_EQ(sha(std::string(static_cast<std::size_t>(n), 'a')), want) << n;
}

TEST(HmacSha256, Rfc4231) {
  struct Case {
    std::vector<std::uint8_t> key;
    std::string data;
    const char* mac;
    std::size_t len;
  };
  std::vector<std::uint8_t> k4;
  for (int i = 1; i <= 25; ++i) k4.push_back(static_cast<std::uint8_t>(i));
  const Case cases[] = {
      {std::vector<std::uint8_t>(20, 0x0b), "Hi There",
       "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7", 32},
      {{'J', 'e', 'f', 'e'}, "what do ya want for nothing?",
       "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843", 32},
      {std::vector<std::uint8_t>(20, 0xaa), std::string(50, '\xdd'),
       "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe", 32},
      {k4, std::string(50, '\xcd'), "82558a389a443c0ea4cc819899f2083a85f0faa3e578f8077a2e3ff46729665b", 32},
      {std::vector<std::uint8_t>(20, 0x0c), "Test With Truncation", "a3b6167473100ee06e0c796c2955552b", 16},
      {std::vector<std::uint8_t>(131, 0xaa), "Test Using Larger Than Block-Size Key - Hash Key First",
       "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54", 32},
      {std::vector<std::uint8_t>(131, 0xaa),
       "This is a test using a larger than block-size key and a larger than block-size data. The key "
       "needs to be hashed before being used by the HMAC algorithm.",
       "9b09ffa71b942fcb27635fbcd5b0e944bfdc63644f0713938a7f51535c3a35e2", 32},
  };
  int i = 1;
  for (const Case& c : cases) {
    std::uint8_t d[kSha256Digest];
    hmac_sha256(c.key.data(), c.key.size(), reinterpret_cast<const std::uint8_t*>(c.data.data()), c.data.size(), d);
    EXPECT_EQ(hex(d, c.len), c.mac) << "RFC 4231 test case " << i;
    ++i;
  }
}

TEST(HmacSha256, ConstantTimeCompare) {
  const std::uint8_t a[4] = {1, 2, 3, 4}, b[4] = {1, 2, 3, 5};
  EXPECT_TRUE(ct_equal(a, a, 4));
  EXPECT_FALSE(ct_equal(a, b, 4));
  EXPECT_TRUE(ct_equal(a, b, 3));
}

}  // namespace
}  // namespace adcs::modes
