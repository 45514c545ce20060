// Vallado's SGP4 verification set: every near-Earth case of tcppver.out, row by row, with
// the test driver's conventions (t = 0 row first, then start..stop by step; after an error
// the driver writes no further rows). Deep-space cases must be rejected by init().
// Reference: Vallado et al. 2006, AIAA 2006-6753, SGP4-VER.TLE / tcppver.out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sgp4/tle.hpp"
#include "tests/unit/sgp4/verification_reader.hpp"

namespace adcs::est {
namespace {

constexpr double kTolR_km = 1.0e-7;     // brief: <= 1e-7 km (file prints 8 decimals)
constexpr double kTolV_km_s = 2.0e-9;   // brief: <= 2e-9 km/s (file prints 9 decimals)
constexpr double kTolT_min = 1.0e-6;

struct ExpectedStop {
  Sgp4Error error;
  double t_min;
};

// Near-Earth cases that end in an SGP4 error, with the error code and time. tcppver.out
// shows only that the rows stop; the codes come from the independent oracle python3-sgp4
// 2.15 (Vallado's code, WGS-72) run with the same driver loop, and match the comments in
// SGP4-VER.TLE (22312 "decayed", 28872 "lost in 50 minutes", 29141 "lost in under 420 min").
const std::map<std::uint32_t, ExpectedStop>& expected_stops() {
  static const std::map<std::uint32_t, ExpectedStop> m{
      {22312, {Sgp4Error::MeanEccentricity, 494.2028672}},
      {28350, {Sgp4Error::MeanEccentricity, 1560.0}},
      {28872, {Sgp4Error::Decayed, 55.0}},
      {29141, {Sgp4Error::Decayed, 440.0}},
  };
  return m;
}

// Edited cases of the verification file whose checksums were not updated (Vallado's driver
// does not check them). Everything else must pass the strict parser unchanged.
bool has_stale_checksum(std::uint32_t satnum) { return satnum >= 33333 && satnum <= 33335; }

struct Stats {
  double max_dr_km = 0.0;
  double max_dv_km_s = 0.0;
  int rows = 0;
  int near_earth = 0;
  int deep_space = 0;
};

class Sgp4Verification : public ::testing::Test {
 protected:
  void SetUp() override {
    cases_ = test::read_verification_tle(ADCS_SOURCE_DIR "/data/sgp4/SGP4-VER.TLE");
    blocks_ = test::read_reference_output(ADCS_SOURCE_DIR "/data/sgp4/tcppver.out");
    ASSERT_EQ(cases_.size(), 33U);
    ASSERT_EQ(blocks_.size(), cases_.size());
  }
  std::vector<test::VerificationTle> cases_;
  std::vector<test::ReferenceBlock> blocks_;
};

Tle parse_case(const test::VerificationTle& c) {
  Tle tle{};
  TleParseResult strict = parse_tle(c.line1, c.line2, tle);
  if (!strict.ok()) {
    EXPECT_EQ(strict.status, Status::Crc) << c.line1;
    TleParseOptions lax;
    lax.verify_checksum = false;
    strict = parse_tle(c.line1, c.line2, tle, lax);
    EXPECT_TRUE(strict.ok()) << c.line1 << " " << strict.field_name() << ": " << strict.reason;
    EXPECT_TRUE(has_stale_checksum(tle.catalog_number)) << c.line1;
  } else {
    EXPECT_FALSE(has_stale_checksum(tle.catalog_number));
  }
  return tle;
}

void compare_row(const test::ReferenceRow& ref, const math::Vec3d& r, const math::Vec3d& v,
                 std::uint32_t satnum, Stats& st) {
  for (int i = 0; i < 3; ++i) {
    const double dr = std::fabs(r[i] - ref.r_km[i]);
    const double dv = std::fabs(v[i] - ref.v_km_s[i]);
    st.max_dr_km = std::max(st.max_dr_km, dr);
    st.max_dv_km_s = std::max(st.max_dv_km_s, dv);
    EXPECT_LE(dr, kTolR_km) << satnum << " t=" << ref.t_min << " r[" << i << "]";
    EXPECT_LE(dv, kTolV_km_s) << satnum << " t=" << ref.t_min << " v[" << i << "]";
  }
  ++st.rows;
}

// Runs the driver loop for one near-Earth case against its block of reference rows.
void run_near_earth(const Sgp4& sgp4, const test::VerificationTle& c,
                    const test::ReferenceBlock& b, Stats& st) {
  const auto times = test::driver_times(c.start_min, c.stop_min, c.step_min);
  std::size_t row = 0;
  Sgp4Error stop = Sgp4Error::None;
  double t_stop = 0.0;
  for (double t : times) {
    math::Vec3d r;
    math::Vec3d v;
    const Sgp4Error e = sgp4.propagate(t, r, v);
    if (e != Sgp4Error::None) {
      stop = e;
      t_stop = t;
      break;
    }
    ASSERT_LT(row, b.rows.size()) << b.catalog_number << " propagated past the reference";
    EXPECT_NEAR(b.rows[row].t_min, t, kTolT_min) << b.catalog_number;
    compare_row(b.rows[row], r, v, b.catalog_number, st);
    ++row;
  }
  EXPECT_EQ(row, b.rows.size()) << b.catalog_number << ": rows left in the reference";
  const auto it = expected_stops().find(b.catalog_number);
  if (it == expected_stops().end()) {
    EXPECT_EQ(stop, Sgp4Error::None) << b.catalog_number << " " << to_string(stop);
  } else {
    EXPECT_EQ(stop, it->second.error) << b.catalog_number << " " << to_string(stop);
    EXPECT_NEAR(t_stop, it->second.t_min, kTolT_min) << b.catalog_number;
  }
}

TEST_F(Sgp4Verification, EveryNearEarthCaseMatchesAndDeepSpaceIsRejected) {
  Stats st;
  for (std::size_t i = 0; i < cases_.size(); ++i) {
    const Tle tle = parse_case(cases_[i]);
    ASSERT_EQ(tle.catalog_number, blocks_[i].catalog_number);
    Sgp4 sgp4;
    const Sgp4Error init = sgp4.init(tle);
    const double period_min = 1440.0 / tle.mean_motion_rev_day;  // Kozai, for the split only
    if (init == Sgp4Error::DeepSpace) {
      EXPECT_GT(period_min, 225.0) << tle.catalog_number;
      EXPECT_FALSE(sgp4.initialised());
      ++st.deep_space;
      continue;
    }
    ASSERT_EQ(init, Sgp4Error::None) << tle.catalog_number << " " << to_string(init);
    EXPECT_LT(period_min, 225.0) << tle.catalog_number;
    ++st.near_earth;
    run_near_earth(sgp4, cases_[i], blocks_[i], st);
  }
  // SGP4-VER.TLE: 9 near-Earth cases (00005 06251 22312 28057 28350 28872 29141 29238 88888).
  EXPECT_EQ(st.near_earth, 9);
  EXPECT_EQ(st.deep_space, 24);
  EXPECT_EQ(st.rows, 158);  // counted in tcppver.out (awk over the 9 blocks)
  std::printf("sgp4 verification: %d near-Earth cases, %d rows, max |dr| = %.3e km, "
              "max |dv| = %.3e km/s; %d deep-space cases rejected\n",
              st.near_earth, st.rows, st.max_dr_km, st.max_dv_km_s, st.deep_space);
}

}  // namespace
}  // namespace adcs::est
