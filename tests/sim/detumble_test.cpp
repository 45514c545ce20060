// Issue D acceptance through `adcs_sim ... --json` (the user's command): detumbling from the
// deployment tumble at three coil temperatures on both boards, the fast tumbles, the actuator
// subsets of seed 001 Table 7.2 and the seed replication (Table 7.1). Reduced set in CI
// (`./adcs test`), every case under `./adcs verify` (ADCS_VERIFY=1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/sim/sim_run.hpp"
#include "tests/support/verify.hpp"

namespace {

using namespace adcs::test::sim;
using adcs::test::full_size;
using adcs::test::report;

const std::string kScen = kRoot + "/host_sim/scenarios/";

/// Runs a scenario with --set overrides; returns summary.json.
Json run_case(const std::string& scenario, const std::vector<std::string>& sets, const std::string& name,
              double duration_s = 0.0) {
  std::string args = kScen + scenario + " --no-log --json --out " + tmpdir(name);
  for (const std::string& s : sets) args += " --set '" + s + "'";
  if (duration_s > 0.0) args += " --duration " + std::to_string(duration_s);
  const Output o = run(sim(args));
  EXPECT_EQ(o.status, 0) << o.text;
  const std::size_t brace = o.text.find('{');
  return brace == std::string::npos ? Json::object() : Json::parse(o.text.substr(brace));
}

double num(const Json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN; }

// (10,10,10) deg/s -> every axis below 0.3 deg/s in <= 1.5 orbits (goal 1.0), first-orbit
// power <= 60 mW, energy <= 100 mWh (coils + the Table H.2 default drivers 1-3).
TEST(Detumble, DeploymentTumbleAtThreeCoilTemperaturesOnBothBoards) {
  struct Case { const char* board; int t_C; };
  std::vector<Case> cases = {{"adcs1", -25}, {"adcs1", 30}, {"adcs1", 85}, {"adcs2", 30}};
  if (full_size()) cases = {{"adcs1", -25}, {"adcs1", 30}, {"adcs1", 85}, {"adcs2", -25}, {"adcs2", 30}, {"adcs2", 85}};
  for (const Case& c : cases) {
    const std::string id = std::string(c.board) + ".T" + std::to_string(c.t_C);
    const Json s = run_case("detumble.toml",
                            {"sim.boards=[\"" + std::string(c.board) + "\"]",
                             "actuators.coil_temperature_C=" + std::to_string(c.t_C)},
                            "d10_" + id);
    const double orbits = num(s, "detumble_time_orbits");
    const double p1 = s["avg_power_mW_per_orbit"].empty() ? NAN : s["avg_power_mW_per_orbit"][0].get<double>();
    const double e = num(s, "energy_to_detumble_mWh");
    report(("D.detumble10." + id + ".orbits").c_str(), orbits, "orbits", "<= 1.5 (goal 1.0; seed 1.77-2.75)",
           orbits <= 1.5);
    report(("D.detumble10." + id + ".power_orbit1").c_str(), p1, "mW", "<= 60 (seed 38-42)", p1 <= 60.0);
    report(("D.detumble10." + id + ".energy").c_str(), e, "mWh", "<= 100 (seed ~140)", e <= 100.0);
    EXPECT_LE(orbits, 1.5) << id;  // NaN (never detumbled) fails too
    EXPECT_LE(p1, 60.0) << id;
    EXPECT_LE(e, 100.0) << id;
    EXPECT_LT(num(s, "max_coil_current_mA"), 20.5) << id;  // 1.25 V on the -25 degC coil: 19.9 mA
  }
}

// (500,500,500) deg/s -> below 0.4 deg/s in <= 8 orbits (goal 6). CI: one orbit, the rate
// must already fall (the seed's filter and our outlier window alone spin it up instead).
TEST(Detumble, FastTumble500PerAxis) {
  if (!full_size()) {
    const Json s = run_case("detumble_fast.toml", {}, "fast_short", 5827.1);
    const double r = num(s, "final_rate_deg_s");
    std::printf("500 deg/s per axis (866 deg/s), 1 orbit: %.1f deg/s\n", r);
    EXPECT_LT(r, 0.93 * 866.0);
    return;
  }
  for (const char* b : {"adcs1", "adcs2"}) {
    const Json s = run_case("detumble_fast.toml", {"sim.boards=[\"" + std::string(b) + "\"]"}, std::string("fast_") + b);
    const double orbits = num(s, "detumble_time_orbits");
    report((std::string("D.detumble500.") + b + ".orbits").c_str(), orbits, "orbits", "<= 8 (goal 6; seed 11.92)",
           orbits <= 8.0);
    EXPECT_LE(orbits, 8.0) << b;
  }
}

// A 720 deg/s-magnitude tumble recovers (every axis below 0.3 deg/s, held one orbit) in
// <= 3 days (requirement §6.5.2: two weeks). Full size only.
TEST(Detumble, Tumble720RecoversWithinThreeDays) {
  if (!full_size()) GTEST_SKIP() << "3 simulated days: ./adcs verify";
  for (const char* b : {"adcs1", "adcs2"}) {
    const Json s = run_case("detumble_720.toml", {"sim.boards=[\"" + std::string(b) + "\"]"}, std::string("t720_") + b);
    const double days = num(s, "detumble_time_s") / 86400.0;
    report((std::string("D.detumble720.") + b + ".days").c_str(), days, "days", "<= 3 (requirement 14)", days <= 3.0);
    EXPECT_LE(days, 3.0) << b;
  }
}

// Seed 001 Table 7.2: with one axis of coils lost (and the magnet) all three rates still
// fall and z ends antiparallel to the field (the −z magnet as a compass); with only the z
// coil and the magnet x and y are damped while the z spin decays slowly (through the products
// of inertia): z aligns only once ω_z < ~1.4 deg/s, after ~120 orbits (150 under verify).
TEST(Detumble, ActuatorSubsetsOfTable72) {
  struct Case { const char* name; const char* lost; int stable_min; bool aligned; double orbits; };
  std::vector<Case> cases = {{"xyp", "[\"z\"]", 3, true, 3.0}, {"zp", "[\"x\",\"y\"]", 2, false, 3.0}};
  if (full_size()) {
    cases = {{"xyp", "[\"z\"]", 3, true, 6.0},
             {"xzp", "[\"y\"]", 3, true, 6.0},
             {"yzp", "[\"x\"]", 3, true, 6.0},
             {"zp", "[\"x\",\"y\"]", 2, true, 150.0}};
  }
  for (const Case& c : cases) {
    const Json s = run_case("detumble.toml", {std::string("actuators.coil_axes_lost=") + c.lost},
                            std::string("t72_") + c.name, c.orbits * 5827.1);
    const Json& r = s["rate_rms_deg_s_per_orbit"];
    ASSERT_GE(r.size(), 3u) << c.name;
    const Json& first = r.front();
    const Json& last = r.back();
    int stable = 0;
    for (int i = 0; i < 3; ++i) stable += last[i].get<double>() < 0.5 * first[i].get<double>() ? 1 : 0;
    const double zcos = s["z_field_cos_per_orbit"].back().get<double>();
    report((std::string("D.table72.") + c.name + ".stable_axes").c_str(), stable, "axes",
           c.stable_min == 3 ? ">= 3 (Table 7.2)" : ">= 2 (Table 7.2)", stable >= c.stable_min);
    EXPECT_GE(stable, c.stable_min) << c.name;
    // every axis keeps decreasing from orbit to orbit (the z spin of "zp" too, slowly)
    for (int i = 0; i < 3; ++i) EXPECT_LT(last[i].get<double>(), first[i].get<double>()) << c.name << " axis " << i;
    if (c.aligned) {
      report((std::string("D.table72.") + c.name + ".z_cos").c_str(), zcos, "", "<= -0.8 (z antiparallel to B)",
             zcos <= -0.8);
      EXPECT_LE(zcos, -0.8) << c.name;
    }
  }
}

// Seed replication: the seed's controller (C_d = 6000, w_c = 0.7 rad/s, T_s = 0.1 s) in our
// truth model, beside seed Table 7.1 (2.75 / 2.54 / 1.77 orbits at 85 / 30 / -25 degC). Our
// model detumbles it 2-5x faster, as does the independent minimal model of
// tests/unit/bdot (0.72 orbits): the reason is documented in docs/BDOT.md "Seed replication";
// the row reports the ratio and the test holds what both models agree on.
TEST(Detumble, SeedReplicationBesideTable71) {
  struct Case { int t_C; double seed_orbits; };
  std::vector<Case> cases = {{30, 2.54}};
  if (full_size()) cases = {{85, 2.75}, {30, 2.54}, {-25, 1.77}};
  for (const Case& c : cases) {
    const Json s = run_case("detumble_seed.toml", {"actuators.coil_temperature_C=" + std::to_string(c.t_C)},
                            "seedrep_T" + std::to_string(c.t_C), 3.0 * 5827.1);
    const double orbits = num(s, "detumble_time_orbits");
    const double ratio = orbits / c.seed_orbits;
    report(("D.seed_replication.T" + std::to_string(c.t_C) + ".ratio").c_str(), ratio, "x seed",
           "0.75-1.25, or documented (docs/BDOT.md)", ratio >= 0.75 && ratio <= 1.25);
    EXPECT_LT(orbits, 3.0) << c.t_C;  // requirement §6.5.1, which the seed also meets
    // and the designed controller is faster than the seed's at 30 degC (deliverable 1)
    if (c.t_C == 30) {
      const Json d = run_case("detumble.toml", {}, "designed_T30", 3.0 * 5827.1);
      EXPECT_LT(num(d, "detumble_time_orbits"), 0.8 * orbits);
    }
  }
}

}  // namespace
