// Dictionary decoder (can_protocol/dictionary/decoder.hpp) against named references:
// Table H.1 ranges and accepting states (seed 001 App. H), the NORAD TLE checksum on
// Vallado's SGP4 verification TLE (data/sgp4/SGP4-VER.TLE, satellite 00005), and the
// dictionary hash recomputed independently from dictionary/adcs.json.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "can_protocol/dictionary/decoder.hpp"

namespace d = adcs::dict;

namespace {

// Vallado et al. 2006, SGP4-VER.TLE, first case (line 2 cut to its 69 TLE columns).
const char* kL1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const char* kL2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

std::vector<std::uint8_t> cmd(std::uint8_t id, std::initializer_list<std::uint8_t> bytes) {
  std::vector<std::uint8_t> v{id};
  v.insert(v.end(), bytes);
  return v;
}

d::Verdict decode(const std::vector<std::uint8_t>& v, std::uint8_t node, std::uint8_t state,
                  d::DecodedCommand& out) {
  return d::decode_command(v.data(), v.size(), node, state, out);
}

// zlib CRC-32 (ISO-HDLC, reflected 0xEDB88320), bitwise: an independent implementation.
std::uint32_t crc32_zlib(const std::string& s) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char ch : s) {
    c ^= ch;
    for (int k = 0; k < 8; ++k) {
      c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
  }
  return ~c;
}

}  // namespace

TEST(DictionaryDecoder, SampleDurationRangeIsTableH1) {
  // Table H.1 ADCS2_SAMPLE_0001: "integer value between 0000-6000" seconds.
  d::DecodedCommand out;
  EXPECT_EQ(decode(cmd(d::cmd::kSample, {0x17, 0x70}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::Ok);
  EXPECT_EQ(out.args[0].i, 6000);
  const d::Verdict v = decode(cmd(d::cmd::kSample, {0x17, 0x71}), d::kAnyNode, d::kAnyState, out);
  EXPECT_EQ(v.reason, d::Reason::OutOfRange);
  EXPECT_EQ(v.arg, 0);
  EXPECT_EQ(decode(cmd(d::cmd::kSample, {0x17}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::BadLength);
}

TEST(DictionaryDecoder, DriverIndexIsOneToNine) {
  d::DecodedCommand out;
  EXPECT_EQ(decode(cmd(d::cmd::kEnDriver, {0}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::OutOfRange);
  EXPECT_EQ(decode(cmd(d::cmd::kEnDriver, {1}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::Ok);
  EXPECT_EQ(decode(cmd(d::cmd::kEnDriver, {9}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::Ok);
  EXPECT_EQ(decode(cmd(d::cmd::kEnDriver, {10}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::OutOfRange);
}

TEST(DictionaryDecoder, StateTransitionsFollowTableH1) {
  d::DecodedCommand out;
  // "Switch to POINTING state if in DETUMBLE state."
  EXPECT_EQ(decode(cmd(d::cmd::kPointing, {}), d::node::kAdcs2Mask, d::state::kDetumble, out).reason, d::Reason::Ok);
  EXPECT_EQ(decode(cmd(d::cmd::kPointing, {}), d::node::kAdcs2Mask, d::state::kStandby, out).reason, d::Reason::WrongState);
  // "Switch to IDLE/SLEEP state if in STANDBY state."
  EXPECT_EQ(decode(cmd(d::cmd::kIdle, {}), d::node::kAdcs1Mask, d::state::kStandby, out).reason, d::Reason::Ok);
  EXPECT_EQ(decode(cmd(d::cmd::kIdle, {}), d::node::kAdcs1Mask, d::state::kPointing, out).reason, d::Reason::WrongState);
  // DETUMBLE from IDLE, STANDBY or POINTING, not from TEST.
  for (std::uint8_t s : {d::state::kIdle, d::state::kStandby, d::state::kPointing}) {
    EXPECT_EQ(decode(cmd(d::cmd::kDetumble, {}), d::node::kAdcs2Mask, s, out).reason, d::Reason::Ok);
  }
  EXPECT_EQ(decode(cmd(d::cmd::kDetumble, {}), d::node::kAdcs2Mask, d::state::kTest, out).reason, d::Reason::WrongState);
  EXPECT_EQ(out.spec->goto_state, d::state::kDetumble);
}

TEST(DictionaryDecoder, NodeMaskAndUnknownCommand) {
  d::DecodedCommand out;
  EXPECT_EQ(decode(cmd(d::cmd::kPointing, {}), d::node::kAdcs1Mask, d::kAnyState, out).reason, d::Reason::WrongNode);
  EXPECT_EQ(decode(cmd(0xEE, {}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::UnknownCommand);
  EXPECT_EQ(d::decode_command(nullptr, 0, d::kAnyNode, d::kAnyState, out).reason, d::Reason::BadLength);
}

TEST(DictionaryDecoder, SignedAndFloatArguments) {
  d::DecodedCommand out;
  // TEST_ECHO a = -1000 (0xFC18), x = 1.5f (0x3FC00000): both at their limits.
  EXPECT_EQ(decode(cmd(d::cmd::kTestEcho, {0xFC, 0x18, 0x3F, 0xC0, 0, 0}), d::kAnyNode, d::kAnyState, out).reason, d::Reason::Ok);
  EXPECT_EQ(out.args[0].i, -1000);
  EXPECT_EQ(out.args[1].f, 1.5F);
  // a = -1001 (0xFC17)
  EXPECT_EQ(decode(cmd(d::cmd::kTestEcho, {0xFC, 0x17, 0, 0, 0, 0}), d::kAnyNode, d::kAnyState, out).arg, 0);
  // x = NaN (0x7FC00000) and 1.5000001f (0x3FC00001) are out of range.
  d::Verdict v = decode(cmd(d::cmd::kTestEcho, {0, 0, 0x7F, 0xC0, 0, 0}), d::kAnyNode, d::kAnyState, out);
  EXPECT_EQ(v.reason, d::Reason::OutOfRange);
  EXPECT_EQ(v.arg, 1);
  v = decode(cmd(d::cmd::kTestEcho, {0, 0, 0x3F, 0xC0, 0, 1}), d::kAnyNode, d::kAnyState, out);
  EXPECT_EQ(v.reason, d::Reason::OutOfRange);
}

TEST(DictionaryDecoder, TleChecksumsOnValladoCase) {
  std::vector<std::uint8_t> req{d::cmd::kTleUpload};
  req.insert(req.end(), kL1, kL1 + 69);
  req.insert(req.end(), kL2, kL2 + 69);
  d::DecodedCommand out;
  EXPECT_EQ(decode(req, d::node::kAdcs2Mask, d::kAnyState, out).reason, d::Reason::Ok);
  req[68] = '4';  // line 1 checksum digit 3 -> 4
  EXPECT_EQ(decode(req, d::node::kAdcs2Mask, d::kAnyState, out).reason, d::Reason::BadFormat);
  req[68] = '3';
  req[1 + 69 + 10] = '5';  // a digit of line 2 changed: its checksum no longer matches
  EXPECT_EQ(decode(req, d::node::kAdcs2Mask, d::kAnyState, out).reason, d::Reason::BadFormat);
}

TEST(DictionaryDecoder, ParameterSetChecksRangeAndAccess) {
  const d::ParamSpec* p = d::find_param(d::param::kDefaultAdcs);
  ASSERT_NE(p, nullptr);
  d::Value v;
  const std::uint8_t two = 2, three = 3;
  EXPECT_EQ(d::decode_param_value(*p, &two, 1, v).reason, d::Reason::Ok);  // Table H.2 {1, 2}
  EXPECT_EQ(d::decode_param_value(*p, &three, 1, v).reason, d::Reason::OutOfRange);
  EXPECT_EQ(d::param_default(*p).i, 1);  // Table H.2 default 1 (ADCS1)
  const d::ParamSpec* fw = d::find_param(d::param::kFirmwareVersion);
  ASSERT_NE(fw, nullptr);
  const std::uint8_t four[4] = {0, 0, 1, 0};
  EXPECT_EQ(d::decode_param_value(*fw, four, 4, v).reason, d::Reason::ReadOnly);
}

TEST(DictionaryDecoder, ValueEncodingIsBigEndian) {
  d::Value v;
  v.i = -2;
  std::uint8_t b[4]{};
  EXPECT_EQ(d::store_value(d::ValueType::I16, v, b), 2u);
  EXPECT_EQ(b[0], 0xFF);
  EXPECT_EQ(b[1], 0xFE);
  v.f = -2.0F;  // IEEE-754: 0xC0000000
  EXPECT_EQ(d::store_value(d::ValueType::F32, v, b), 4u);
  EXPECT_EQ(b[0], 0xC0);
  EXPECT_EQ(b[3], 0x00);
  EXPECT_EQ(d::load_value(d::ValueType::F32, b).f, -2.0F);
}

TEST(DictionaryHash, MatchesCanonicalJsonOfTheSource) {
  std::ifstream f(std::string(ADCS_SOURCE_DIR) + "/dictionary/adcs.json");
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  // Canonical form of scripts/gen_dictionary.py: sorted keys, "," and ":" separators, ASCII.
  const std::string canon = j.dump(-1, ' ', true);
  EXPECT_EQ(crc32_zlib(canon), d::kDictionaryHash);
  EXPECT_EQ(crc32_zlib("123456789"), 0xCBF43926u);  // CRC-32/ISO-HDLC check value
}
