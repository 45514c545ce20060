// Strict TLE parser: field values of a known TLE and one named error per field.
// Reference TLE: AAUSAT-II, seed 001 line 971 (columns per the TLE format, see
// VERIFIED-RECIPES.md); checksums 9 and 3 verified by hand (mod-10, '-' counts 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sgp4/tle.hpp"

namespace adcs::est {
namespace {

constexpr const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
constexpr const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";

struct Line {
  char c[80];
};

Line make(const char* s) {
  Line l{};  // zero-filled, so the copy below stays NUL-terminated
  const std::size_t n = std::min(std::strlen(s), sizeof(l.c) - 1);
  std::memcpy(l.c, s, n);
  return l;
}

// Writes text at 1-based column col and recomputes the checksum (so only the field is bad).
Line mutate(const char* base, int col, const char* text) {
  Line l = make(base);
  std::memcpy(l.c + col - 1, text, std::strlen(text));
  const int sum = tle_checksum(l.c);
  if (sum >= 0) l.c[68] = static_cast<char>('0' + sum);
  return l;
}

TEST(TleChecksum, KnownLines) {
  EXPECT_EQ(tle_checksum(kL1), 9);
  EXPECT_EQ(tle_checksum(kL2), 3);
  // '-' counts 1: line 1 of 04632 in SGP4-VER.TLE, "-.00000084", checksum 5.
  EXPECT_EQ(tle_checksum("1 04632U 70093B   04031.91070959 -.00000084  00000-0  10000-3 0  9955"), 5);
  EXPECT_EQ(tle_checksum("1 2345"), -1);
}

TEST(TleParse, AausatFields) {
  Tle t{};
  const TleParseResult r = parse_tle(kL1, kL2, t);
  ASSERT_TRUE(r.ok()) << r.field_name() << ": " << r.reason;
  EXPECT_EQ(t.catalog_number, 32788U);
  EXPECT_EQ(t.classification, 'U');
  EXPECT_STREQ(t.intl_designator, "08021F  ");
  EXPECT_EQ(t.epoch_year, 2009);
  EXPECT_DOUBLE_EQ(t.epoch_day, 279.82913737);
  EXPECT_DOUBLE_EQ(t.ndot_over_2, 0.00000416);
  EXPECT_DOUBLE_EQ(t.nddot_over_6, 0.0);
  EXPECT_DOUBLE_EQ(t.bstar, 0.59418e-4);
  EXPECT_EQ(t.ephemeris_type, 0);
  EXPECT_EQ(t.element_set_number, 477);
  EXPECT_DOUBLE_EQ(t.inclination_deg, 97.9326);
  EXPECT_DOUBLE_EQ(t.raan_deg, 342.7215);
  EXPECT_DOUBLE_EQ(t.eccentricity, 0.0016322);
  EXPECT_DOUBLE_EQ(t.arg_perigee_deg, 34.9001);
  EXPECT_DOUBLE_EQ(t.mean_anomaly_deg, 325.3249);
  EXPECT_DOUBLE_EQ(t.mean_motion_rev_day, 14.81792083);
  EXPECT_EQ(t.rev_number, 7798U);
}

TEST(TleParse, ExponentFieldsWithSigns) {
  // SGP4-VER.TLE 16925: nddot/6 "-30915-6", bstar " 18784-3"; 21897: bstar "-13525-3".
  Tle t{};
  ASSERT_TRUE(parse_tle("1 16925U 86065D   06151.67415771  .02550794 -30915-6  18784-3 0  4486",
                        "2 16925  62.0906 295.0239 5596327 245.1593  47.9690  4.88511875148616", t)
                  .ok());
  EXPECT_DOUBLE_EQ(t.nddot_over_6, -0.30915e-6);
  EXPECT_DOUBLE_EQ(t.bstar, 0.18784e-3);
  EXPECT_DOUBLE_EQ(t.ndot_over_2, 0.02550794);
  ASSERT_TRUE(parse_tle("1 21897U 92011A   06176.02341244 -.00001273  00000-0 -13525-3 0  3044",
                        "2 21897  62.1749 198.0096 7421690 253.0462  20.1561  2.01269994104880", t)
                  .ok());
  EXPECT_DOUBLE_EQ(t.bstar, -0.13525e-3);
  EXPECT_DOUBLE_EQ(t.ndot_over_2, -0.00001273);
}

TEST(TleParse, BlankDesignatorAndEphemerisType) {
  // SGP4-VER.TLE 11801 (original STR#3 case): no designator, blank ephemeris type.
  Tle t{};
  const TleParseResult r =
      parse_tle("1 11801U          80230.29629788  .01431103  00000-0  14311-1      13",
                "2 11801  46.7916 230.4354 7318036  47.4722  10.4117  2.28537848    13", t);
  ASSERT_TRUE(r.ok()) << r.field_name();
  EXPECT_STREQ(t.intl_designator, "        ");
  EXPECT_EQ(t.epoch_year, 1980);
  EXPECT_DOUBLE_EQ(t.bstar, 0.14311e-1);
  EXPECT_EQ(t.element_set_number, 1);
}

TEST(TleParse, TrailingNewlineAccepted) {
  Tle t{};
  EXPECT_TRUE(parse_tle((std::string(kL1) + "\n").c_str(), (std::string(kL2) + "\r\n").c_str(), t)
                  .ok());
}

TEST(TleParse, OutputUntouchedOnError) {
  Tle t{};
  t.catalog_number = 4242;
  const Line bad = mutate(kL2, 9, "181.0000");
  EXPECT_FALSE(parse_tle(kL1, bad.c, t).ok());
  EXPECT_EQ(t.catalog_number, 4242U);
}

struct FieldCase {
  int line;  // 1 or 2
  int col;
  const char* text;
  TleField field;
  Status status;
};

class TleFieldError : public ::testing::TestWithParam<FieldCase> {};

TEST_P(TleFieldError, NamesTheField) {
  const FieldCase& fc = GetParam();
  const Line l = mutate(fc.line == 1 ? kL1 : kL2, fc.col, fc.text);
  Tle t{};
  const TleParseResult r = fc.line == 1 ? parse_tle(l.c, kL2, t) : parse_tle(kL1, l.c, t);
  EXPECT_EQ(r.field, fc.field) << "got " << r.field_name() << " (" << r.reason << ")";
  EXPECT_EQ(r.status, fc.status) << to_string(r.status);
  EXPECT_STRNE(r.reason, "ok");
}

INSTANTIATE_TEST_SUITE_P(
    AllFields, TleFieldError,
    ::testing::Values(
        FieldCase{1, 9, "X", TleField::Line1Separator, Status::InvalidArgument},
        FieldCase{1, 3, "3X", TleField::CatalogNumber, Status::InvalidArgument},
        FieldCase{1, 8, "X", TleField::Classification, Status::InvalidArgument},
        FieldCase{1, 10, "a", TleField::IntlDesignator, Status::InvalidArgument},
        FieldCase{1, 15, "1", TleField::IntlDesignator, Status::InvalidArgument},
        FieldCase{1, 19, "A", TleField::EpochYear, Status::InvalidArgument},
        FieldCase{1, 24, ",", TleField::EpochDay, Status::InvalidArgument},
        FieldCase{1, 21, "000", TleField::EpochDay, Status::OutOfRange},
        FieldCase{1, 21, "366", TleField::EpochDay, Status::OutOfRange},  // 2009 not leap
        FieldCase{1, 35, "x", TleField::NdotOver2, Status::InvalidArgument},
        FieldCase{1, 46, "A", TleField::NddotOver6, Status::InvalidArgument},
        FieldCase{1, 51, "*", TleField::NddotOver6, Status::InvalidArgument},
        FieldCase{1, 55, "x", TleField::Bstar, Status::InvalidArgument},
        FieldCase{1, 60, "0", TleField::Bstar, Status::InvalidArgument},
        FieldCase{1, 63, "X", TleField::EphemerisType, Status::InvalidArgument},
        FieldCase{1, 66, "A", TleField::ElementSetNumber, Status::InvalidArgument},
        FieldCase{2, 17, "X", TleField::Line2Separator, Status::InvalidArgument},
        FieldCase{2, 3, "Z", TleField::CatalogNumber2, Status::InvalidArgument},
        FieldCase{2, 12, "x", TleField::Inclination, Status::InvalidArgument},
        FieldCase{2, 9, "181.0000", TleField::Inclination, Status::OutOfRange},
        FieldCase{2, 18, "360.0000", TleField::Raan, Status::OutOfRange},
        FieldCase{2, 27, "-", TleField::Eccentricity, Status::InvalidArgument},
        FieldCase{2, 35, "400.0000", TleField::ArgPerigee, Status::OutOfRange},
        FieldCase{2, 45, "a", TleField::MeanAnomaly, Status::InvalidArgument},
        FieldCase{2, 53, "20.81792083", TleField::MeanMotion, Status::OutOfRange},
        FieldCase{2, 53, "00.00000000", TleField::MeanMotion, Status::OutOfRange},
        FieldCase{2, 65, "x", TleField::RevNumber, Status::InvalidArgument}));

TEST(TleParse, ChecksumError) {
  Line l = make(kL1);
  l.c[68] = '0';
  Tle t{};
  const TleParseResult r = parse_tle(l.c, kL2, t);
  EXPECT_EQ(r.field, TleField::Line1Checksum);
  EXPECT_EQ(r.status, Status::Crc);
  EXPECT_STREQ(r.field_name(), "line1.checksum");
  Line l2 = make(kL2);
  l2.c[68] = '4';
  EXPECT_EQ(parse_tle(kL1, l2.c, t).field, TleField::Line2Checksum);
  // A digit changed without fixing the checksum is caught too.
  Line l3 = make(kL2);
  l3.c[10] = '8';
  EXPECT_EQ(parse_tle(kL1, l3.c, t).status, Status::Crc);
  // The verification-file reader's escape hatch.
  TleParseOptions lax;
  lax.verify_checksum = false;
  EXPECT_TRUE(parse_tle(l.c, kL2, t, lax).ok());
}

TEST(TleParse, WrongLineNumber) {
  Tle t{};
  TleParseResult r = parse_tle(kL2, kL1, t);  // swapped
  EXPECT_EQ(r.field, TleField::Line1Number);
  EXPECT_EQ(r.status, Status::InvalidArgument);
  const Line l = mutate(kL2, 1, "3");
  r = parse_tle(kL1, l.c, t);
  EXPECT_EQ(r.field, TleField::Line2Number);
  EXPECT_STREQ(r.field_name(), "line2.line_number");
}

TEST(TleParse, MismatchedCatalogNumber) {
  const Line l = mutate(kL2, 3, "32789");
  Tle t{};
  const TleParseResult r = parse_tle(kL1, l.c, t);
  EXPECT_EQ(r.field, TleField::CatalogMismatch);
  EXPECT_EQ(r.status, Status::InvalidArgument);
}

TEST(TleParse, WrongLength) {
  Tle t{};
  Line shorter = make(kL1);
  shorter.c[68] = '\0';
  TleParseResult r = parse_tle(shorter.c, kL2, t);
  EXPECT_EQ(r.field, TleField::Line1Length);
  EXPECT_STREQ(r.reason, "line shorter than 69 columns");
  r = parse_tle(kL1, "2 32788", t);
  EXPECT_EQ(r.field, TleField::Line2Length);
  r = parse_tle(kL1, "", t);
  EXPECT_EQ(r.field, TleField::Line2Length);
  // Verification-file style: extra columns after 69 are rejected by the strict parser.
  const std::string longer = std::string(kL2) + "      0.0      1440.0        120.00";
  r = parse_tle(kL1, longer.c_str(), t);
  EXPECT_EQ(r.field, TleField::Line2Length);
  EXPECT_STREQ(r.reason, "line longer than 69 columns");
  EXPECT_EQ(parse_tle(nullptr, kL2, t).field, TleField::Line1Length);
}

TEST(TleParse, DeepSpaceRejectedByInit) {
  // SGP4-VER.TLE 08195, MOLNIYA 2-14: 2.0049 rev/day (period ~718 min) -> needs SDP4.
  Tle t{};
  ASSERT_TRUE(parse_tle("1 08195U 75081A   06176.33215444  .00000099  00000-0  11873-3 0   813",
                        "2 08195  64.1586 279.0717 6877146 264.7651  20.2257  2.00491383225656", t)
                  .ok());
  Sgp4 sgp4;
  const Sgp4Error e = sgp4.init(t);
  EXPECT_EQ(e, Sgp4Error::DeepSpace);
  EXPECT_EQ(to_status(e), Status::Unsupported);
  EXPECT_STREQ(to_string(e), "deep-space elements (period >= 225 min): no SDP4");
  EXPECT_FALSE(sgp4.initialised());
  math::Vec3d r;
  math::Vec3d v;
  EXPECT_EQ(sgp4.propagate(0.0, r, v), Sgp4Error::NotInitialised);
}

TEST(TleParse, DeepSpaceBoundaryIsOnUnKozaiPeriod) {
  // 6.4 rev/day = 225.0 min Kozai period; the un-Kozai'd (Brouwer) mean motion is slightly
  // lower for i = 10 deg (d1 > 0), so the period is just above 225 min: deep space.
  // 6.41 rev/day (224.6 min) stays near-Earth.
  Tle t{};
  Line l = mutate(kL2, 53, " 6.40000000");
  l = mutate(l.c, 9, " 10.0000");
  ASSERT_TRUE(parse_tle(kL1, l.c, t).ok());
  Sgp4 sgp4;
  EXPECT_EQ(sgp4.init(t), Sgp4Error::DeepSpace);
  l = mutate(l.c, 53, " 6.41000000");
  ASSERT_TRUE(parse_tle(kL1, l.c, t).ok());
  EXPECT_EQ(sgp4.init(t), Sgp4Error::None);
  EXPECT_TRUE(sgp4.initialised());
}

TEST(Sgp4Errors, NamesAndStatus) {
  EXPECT_EQ(static_cast<int>(Sgp4Error::MeanEccentricity), 1);
  EXPECT_EQ(static_cast<int>(Sgp4Error::MeanMotion), 2);
  EXPECT_EQ(static_cast<int>(Sgp4Error::PerturbedEccentricity), 3);
  EXPECT_EQ(static_cast<int>(Sgp4Error::SemiLatusRectum), 4);
  EXPECT_EQ(static_cast<int>(Sgp4Error::SubOrbitalEpoch), 5);
  EXPECT_EQ(static_cast<int>(Sgp4Error::Decayed), 6);
  EXPECT_STREQ(to_string(Sgp4Error::Decayed), "6: satellite decayed");
  EXPECT_EQ(to_status(Sgp4Error::Decayed), Status::OutOfRange);
  EXPECT_EQ(to_status(Sgp4Error::MeanEccentricity), Status::Numerical);
  EXPECT_EQ(to_status(Sgp4Error::None), Status::Ok);
}

}  // namespace
}  // namespace adcs::est
