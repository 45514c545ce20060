// Issue F acceptance through the simulator (host_sim runner, firmware apps on SimBoards):
//  * cold boot (host_sim/scenarios/boot.toml, start_mode = "boot"): DETUMBLE starts inside
//    [30, 45] min after the first power-on (seed 001 §6.8) in every seeded run, with 0..2
//    random resets / brown-outs (below the reset-storm limit of 3 short boots, docs/MODES.md)
//    and 1..3 magnetometer dropouts of <= 10 s during the wait, some right after a reset
//    (inside the DIAGNOSTICS check); a reset after the start resumes DETUMBLE within 60 s;
//  * two boards: a magnetometer of ADCS1 fails while both detumble -> detected within 10 s,
//    the redundant unit selected, ADCS1 stays in DETUMBLE; ADCS2 hangs -> its watchdog resets
//    it and ADCS1 drives the coils meanwhile; the coils are never commanded by both boards in
//    overlapping on-times (checked every control period, coils_double_driven_periods).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "host_sim/runner/runner.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "tests/sim/fault_entry.hpp"
#include "tests/support/verify.hpp"

namespace {

using adcs::sim::Fault;
using adcs::sim::Scenario;
using Json = nlohmann::ordered_json;

const std::string kBoot = std::string(ADCS_SOURCE_DIR) + "/host_sim/scenarios/boot.toml";
constexpr double kMin_s = 30.0 * 60.0;  // §6.8
constexpr double kMax_s = 45.0 * 60.0;

Json run(const Scenario& sc) {
  adcs::sim::RunOptions o;
  o.progress = false;
  o.write_log = false;
  return adcs::sim::run_simulation(sc, o);
}

using adcs::test::fault;

/// Random faults of run i: i % 3 resets/brown-outs, 1..3 dropouts (some just after a reset).
void random_faults(Scenario& sc, int i, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> t_wait(5.0, 2050.0), off(0.1, 120.0), drop(1.0, 10.0), u01(0.0, 1.0);
  const char* units[3] = {"adcs1.mag0", "adcs1.mag1", "adcs1.mag"};
  for (int r = 0; r < i % 3; ++r) {
    const double t = t_wait(rng);
    const bool brown = u01(rng) < 0.5;
    const double off_s = brown ? off(rng) : 0.0;
    sc.faults.push_back(fault(t, brown ? "brownout" : "reset", "adcs1", off_s));
    if (u01(rng) < 0.5) {  // a dropout inside the DIAGNOSTICS check after that power-on
      sc.faults.push_back(fault(t + off_s + 0.1 + 2.0 * u01(rng), "mag_dropout", units[rng() % 3], drop(rng)));
    }
  }
  const int n_drop = 1 + static_cast<int>(rng() % 3);
  for (int d = 0; d < n_drop; ++d) sc.faults.push_back(fault(t_wait(rng), "mag_dropout", units[rng() % 3], drop(rng)));
}

double first_detumble(const Json& tl) {
  for (const auto& e : tl)
    if (e[1] == "detumble") return e[0].get<double>();
  return -1.0;
}

}  // namespace

TEST(SimBoot, AutonomousDetumbleStartInsideTheWindowDespiteResetsAndDropouts) {
  const int runs = adcs::test::scaled(10, 100);
  double t_min = 1e9, t_max = 0.0, resume_max = 0.0;
  int inside = 0, retried = 0, recovered = 0;
  for (int i = 0; i < runs; ++i) {
    Scenario sc = adcs::sim::load_scenario(kBoot);
    sc.seed = 1000U + static_cast<unsigned>(i);
    sc.duration_s = 2900.0;
    std::mt19937_64 rng(0x5EED0000ULL + static_cast<unsigned>(i));
    random_faults(sc, i, rng);
    // The later reset (after the latest possible start, 45 min): reset or brown-out.
    const bool brown = i % 2 == 1;
    sc.faults.push_back(fault(2760.0, brown ? "brownout" : "reset", "adcs1", brown ? 15.0 : 0.0));
    const Json j = run(sc);
    const double t = j["time_to_detumble_start_s"].is_null() ? -1.0 : j["time_to_detumble_start_s"].get<double>();
    EXPECT_EQ(t, first_detumble(j["mode_timeline"])) << i;
    const bool ok = t >= kMin_s && t <= kMax_s;
    inside += ok ? 1 : 0;
    EXPECT_TRUE(ok) << "run " << i << ": start " << t << " s, timeline " << j["mode_timeline"].dump();
    if (t >= 0.0) {
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
    ASSERT_TRUE(j["detumble_resume_max_s"].is_number()) << i << " " << j["mode_timeline"].dump();
    const double resume = j["detumble_resume_max_s"].get<double>();
    EXPECT_LE(resume, 60.0) << i;
    resume_max = std::max(resume_max, resume);
    EXPECT_EQ(j["mode_timeline"].back()[1], "detumble") << i;
    EXPECT_GE(j["resets"].get<int>(), 1) << i;  // a reset during a power loss does nothing
    bool r = false, v = false;
    for (const auto& e : j["mode_timeline"]) {
      r = r || e[2].get<std::string>().find("retried") != std::string::npos;
      v = v || e[2].get<std::string>().find("working set") != std::string::npos;
    }
    retried += r ? 1 : 0;
    recovered += v ? 1 : 0;
  }
  // The dropouts placed inside DIAGNOSTICS must exercise both accommodations.
  EXPECT_GT(retried + recovered, 0);
  std::printf("runs with a diagnostics retry: %d, with a unit dropped in DIAGNOSTICS: %d (of %d)\n", retried,
              recovered, runs);
  const double pct = 100.0 * inside / runs;
  adcs::test::report("F.sim.boot_start_inside_30_45min", pct, "%", "100 % of runs", inside == runs);
  adcs::test::report("F.sim.boot_start_min", t_min, "s", ">= 1800 s", t_min >= kMin_s);
  adcs::test::report("F.sim.boot_start_max", t_max, "s", "<= 2700 s", t_max <= kMax_s);
  adcs::test::report("F.sim.resume_after_reset_max", resume_max, "s", "<= 60 s", resume_max <= 60.0);
}

TEST(SimBoot, MagnetometerFailureOnAdcs1AndAHungAdcs2) {
  Scenario sc = adcs::sim::load_scenario(kBoot);
  sc.boards = {"adcs1", "adcs2"};
  sc.duration_s = 2400.0;
  const double t_fail = 2200.0, t_hang = 2300.0;
  sc.faults.push_back(fault(t_fail, "mag_fail", "adcs1.mag0", 0.0));
  sc.faults.push_back(fault(t_hang, "hang", "adcs2", 30.0));
  const Json j = run(sc);
  const Json& a1 = j["run"]["firmware"]["adcs1"];
  const Json& a2 = j["run"]["firmware"]["adcs2"];
  // Both boards wait 35 min, then detumble; ADCS2 holds the coils (§3.5.2).
  EXPECT_NEAR(first_detumble(a1["mode_timeline"]), 2100.0, 0.2);
  EXPECT_NEAR(first_detumble(a2["mode_timeline"]), 2100.0, 0.2);
  // Detection: the first MagFault of unit 0 after the injection; then the switch to unit 1.
  double t_detect = -1.0, t_switch = -1.0;
  for (const auto& e : a1["fdi_events"]) {
    const double t = e[0].get<double>();
    if (t < t_fail) continue;
    if (e[1] == 0 && e[2] == 0 && t_detect < 0.0) t_detect = t;
    if (e[1] == 3 && e[3] == 1 && t_switch < 0.0) t_switch = t;
  }
  ASSERT_GE(t_detect, 0.0) << a1["fdi_events"].dump();
  EXPECT_LE(t_detect - t_fail, 10.0);
  EXPECT_NEAR(t_switch, t_detect, 1e-9);
  // ADCS1 never left DETUMBLE after its start (the failure is accommodated, not a mode change).
  EXPECT_EQ(a1["mode_timeline"].back()[1], "detumble") << a1["mode_timeline"].dump();
  EXPECT_EQ(a1["mode_timeline"].size(), 3U) << a1["mode_timeline"].dump();
  // ADCS2 hung: reset by its watchdog, then resumes DETUMBLE.
  EXPECT_EQ(a2["watchdog_resets"], 1);
  EXPECT_EQ(a2["mode_timeline"].back()[1], "detumble") << a2["mode_timeline"].dump();
  EXPECT_EQ(j["coils_double_driven_periods"], 0);
  EXPECT_GE(j["faults_detected"].get<int>(), 1);
  adcs::test::report("F.sim.mag_failure_detection", t_detect - t_fail, "s", "<= 10 s", t_detect - t_fail <= 10.0);
  adcs::test::report("F.sim.coils_double_driven_periods", j["coils_double_driven_periods"].get<double>(), "periods",
                     "0", j["coils_double_driven_periods"] == 0);
}

TEST(SimBoot, StuckMagnetometerIsDroppedAndDetumblingContinues) {
  Scenario sc = adcs::sim::load_scenario(kBoot);
  sc.duration_s = 2300.0;
  const double t_fail = 2200.0;
  sc.faults.push_back(fault(t_fail, "mag_stuck", "adcs1.mag0", 0.0));
  const Json j = run(sc);
  const Json& a1 = j["run"]["firmware"]["adcs1"];
  double t_detect = -1.0, t_switch = -1.0;
  for (const auto& e : a1["fdi_events"]) {
    const double t = e[0].get<double>();
    if (t >= t_fail && e[1] == 0 && e[2] == 0 && t_detect < 0.0) t_detect = t;
    if (t >= t_fail && e[1] == 3 && e[3] == 1 && t_switch < 0.0) t_switch = t;
  }
  ASSERT_GE(t_detect, 0.0) << a1["fdi_events"].dump();
  EXPECT_LE(t_detect - t_fail, 10.0);
  EXPECT_GE(t_switch, t_fail);
  EXPECT_EQ(j["final_mode"], "detumble");
  EXPECT_EQ(a1["mode_timeline"].size(), 3U) << a1["mode_timeline"].dump();
  adcs::test::report("F.sim.mag_stuck_detection", t_detect - t_fail, "s", "<= 10 s", t_detect - t_fail <= 10.0);
}
