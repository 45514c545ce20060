// Issue H acceptance through the simulator, in-process like sim_estimation_test (the runner
// adcs_sim calls; the Monte Carlo runs share the process): the ADCS2 application pointing with
// its own estimator in the loop (host_sim/scenarios/pointing_*.toml, slew.toml), metrics from
// host_sim/runner/pointing_metrics (summary.json keys, docs/SCENARIOS.md "Pointing").
// The goals and requirements are reported with report() (PASS/FAIL honestly); what is
// met is asserted, what is not is held by regression bounds (docs/POINTING.md "Firmware").
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/runner/pointing_metrics.hpp"
#include "host_sim/runner/runner.hpp"
#include "host_sim/scenario/random.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "tests/support/verify.hpp"

namespace {

using Json = nlohmann::ordered_json;
using adcs::test::report;
const std::string kScen = std::string(ADCS_SOURCE_DIR) + "/host_sim/scenarios/";

Json run(const adcs::sim::Scenario& sc) {
  adcs::sim::RunOptions o;
  o.progress = false;
  o.write_log = false;
  if (const char* d = std::getenv("ADCS_POINT_OUT")) {  // debugging: log.csv + summary.json there
    o.out_dir = d;
    o.write_log = true;
  }
  return adcs::sim::run_simulation(sc, o);
}

double num(const Json& j, double dflt = 1e9) { return j.is_number() ? j.get<double>() : dflt; }

/// Largest per-axis Euler two_sigma of a block ("sunlit" / "eclipse").
double euler_max(const Json& j, const char* k) {
  double m = 0.0;
  for (const auto& v : j["pointing_euler_two_sigma_deg"][k]) m = std::max(m, num(v, 0.0));  // null: no samples
  return m;
}

void print(const char* id, const Json& j) {
  std::printf("%s: states %s max_el %s by_ref %s\n", id, j["pointing_states"].dump().c_str(),
              j["pointing_max_elevation_deg"].dump().c_str(), j["pointing_error_by_ref_deg"].dump().c_str());
  std::printf("%s: entry %s acq %s sunlit %s eclipse %s euler %s know %s ctrl %s power %s timeline %s\n", id,
              j["pointing_entry_s"].dump().c_str(), j["acquisition_time_s"].dump().c_str(),
              j["pointing_error_deg"]["sunlit"].dump().c_str(), j["pointing_error_deg"]["eclipse"].dump().c_str(),
              j["pointing_euler_two_sigma_deg"].dump().c_str(), j["pointing_knowledge_error_deg"].dump().c_str(),
              j["pointing_control_error_deg"].dump().c_str(), j["avg_power_mW_pointing"].dump().c_str(),
              j["mode_timeline"].dump().c_str());
}

TEST(SimPointing, NadirWithEstimatorInTheLoop) {
  const Json j = run(adcs::sim::load_scenario(kScen + "pointing_nadir.toml"));
  ASSERT_TRUE(j.contains("pointing_error_deg")) << j.dump();
  print("nadir", j);
  const Json& e = j["pointing_error_deg"];
  const double s2 = num(e["sunlit"]["two_sigma"]), e2 = num(e["eclipse"]["two_sigma"]);
  report("H.nadir.two_sigma_sunlit", s2, "deg", "<= 5 (req 10)", s2 <= 5.0);
  report("H.nadir.two_sigma_eclipse", e2, "deg", "<= 8 (req 15)", e2 <= 8.0);
  report("H.nadir.euler_two_sigma_sunlit", euler_max(j, "sunlit"), "deg", "<= 10 (req)", euler_max(j, "sunlit") <= 10.0);
  const double ek = euler_max(j, "eclipse");
  report("H.nadir.euler_two_sigma_eclipse", ek, "deg", "<= 15 (req)", ek <= 15.0);
  const double pw = num(j["avg_power_mW_pointing"]);
  report("H.nadir.avg_power_mW_pointing", pw, "mW", "<= 65 (Table H.8)", pw <= 65.0);
  report("H.nadir.acquisition_time", num(j["acquisition_time_s"]), "s", "(after the POINTING entry)", true);
  report("H.nadir.knowledge_error_p95", num(j["pointing_knowledge_error_deg"]["p95"]), "deg", "(estimate vs truth)", true);
  report("H.nadir.control_error_p95", num(j["pointing_control_error_deg"]["p95"]), "deg", "(estimate vs reference)", true);
  const Json& st = j["pointing_settled_deg"];  // diagnostic: from one orbit after acquisition
  report("H.nadir.settled_two_sigma_sunlit", num(st["sunlit"]["two_sigma"]), "deg", "(diagnostic)", true);
  report("H.nadir.settled_knowledge_two_sigma", num(st["knowledge"]["two_sigma"]), "deg", "(diagnostic)", true);
  // Asserted: what works. With the firmware's time-varying LQR and its waypoint capture
  // (session 8) and the nadir rate process noise of the UKF (session 11) the loop acquires
  // 2 793 s after entry and meets the requirement (2σ 6.39° sunlit / 7.37° eclipse); the
  // sunlit goal is missed (docs/POINTING.md "Session 11"; session 8: 3 362 s, 5.72 / 9.91°;
  // session 7: 3 682 s, 5.28 / 4.98°). The acquisition varies (Monte Carlo: 2 200–11 200 s),
  // hence the loose time bound.
  EXPECT_TRUE(j["pointing_entry_s"].is_number());
  EXPECT_LE(num(j["acquisition_time_s"]), 25000.0);
  EXPECT_LE(s2, 10.0);  // the requirement
  EXPECT_LE(e2, 15.0);  // the eclipse requirement
  EXPECT_LE(ek, 15.0);
  EXPECT_LE(pw, 65.0);
  EXPECT_LE(num(j["pointing_knowledge_error_deg"]["p95"]), 4.0);  // 3.04 measured (session 3: 2–6)
  EXPECT_GT(num(j["pointing_states"]["active"], 0.0), 0.9 * 10.0 * num(j["pointing_time_s"], 0.0));
  // The settled window starts one orbit after the acquisition and holds that many fewer samples
  // (10 Hz) than the acquisition window.
  EXPECT_NEAR(num(st["from_s"]), num(j["acquisition_time_s"]) + num(j["orbit_period_s"]), 1e-6);
  const auto n_of = [](const Json& b) { return num(b["sunlit"]["n"], 0.0) + num(b["eclipse"]["n"], 0.0); };
  EXPECT_NEAR(n_of(e) - n_of(st), 10.0 * num(j["orbit_period_s"]), 2.0);
}

TEST(SimPointing, NadirHoldFromTheReference) {
  // Steady state with the estimator in the loop: pointing_nadir.toml started ON the orbit frame
  // (q_BN = q_ON of the start epoch from python3-sgp4 TEME r, v; omega = orbit rate about -y),
  // 1 orbit after the POINTING command. Separates the steady-state error (knowledge, field,
  // disturbances) from the acquisition transient.
  adcs::sim::LoadOptions lo;
  lo.overrides = {"initial.q_BN=[0.209321, -0.130809, -0.963882, -0.100026]",
                  "initial.omega_BN_B_deg_s=[0.0, -0.06199, 0.0]", std::string("sim.duration_s=") + (std::getenv("ADCS_POINT_SHORT") ? "300.0" : "6000.0")};
  adcs::sim::Scenario sc = adcs::sim::load_scenario(kScen + "pointing_nadir.toml", lo);
  sc.commands.at(0).t_s = 3.0;  // POINTING as soon as the estimate is valid (first at 2.1 s)
  // The estimate trusted from its first step (trust gate off): with the default 1.2° gate
  // POINTING would start at ~120 s, after B-dot in DETUMBLE has spun the body up to
  // 0.47°/s, and the run would measure an acquisition instead of the hold.
  sc.trust_sigma_deg = 180.0;
  const Json j = run(sc);
  print("nadir_hold", j);
  const Json& e = j["pointing_error_by_ref_deg"]["3"];
  const double h2 = num(e["two_sigma"]);
  report("H.nadir_hold.two_sigma", h2, "deg", "<= 5 (goal sunlit)", h2 <= 5.0);
  if (!std::getenv("ADCS_POINT_SHORT")) {
    EXPECT_LE(h2, 10.0);  // 7.41 measured (session 7: 7.56; session 6: 7.88; PD: 13.77; session 3: 153)
  }
  EXPECT_LE(num(j["pointing_knowledge_error_deg"]["p95"]), 12.0);  // the estimator keeps up (6000 s run: 6.2; the first 100 s ~11)
}

// log.csv carries the ADCS2 estimate and the pointing error (docs/SCENARIOS.md "Outputs"; the
// plot pointing.png of scripts/plot_sim.py reads them): nan before the first valid estimate and
// outside POINTING; est_error_deg is the angle between the logged q_est and q_BN, and
// point_error_deg agrees with the pointing metrics' samples (10 Hz; the log keeps one in ten).
TEST(SimPointing, LogCarriesTheEstimateAndThePointingError) {
  adcs::sim::LoadOptions lo;
  lo.overrides = {"initial.q_BN=[0.209321, -0.130809, -0.963882, -0.100026]",
                  "initial.omega_BN_B_deg_s=[0.0, -0.06199, 0.0]", "sim.duration_s=120.0"};
  adcs::sim::Scenario sc = adcs::sim::load_scenario(kScen + "pointing_nadir.toml", lo);
  sc.commands.at(0).t_s = 3.0;
  sc.trust_sigma_deg = 180.0;
  adcs::sim::RunOptions o;
  o.progress = false;
  o.out_dir = testing::TempDir() + "pointing_log_" + std::to_string(::getpid());
  std::filesystem::create_directories(o.out_dir);
  const Json j = adcs::sim::run_simulation(sc, o);
  std::ifstream f(o.out_dir + "/log.csv");
  std::string line;
  ASSERT_TRUE(std::getline(f, line));
  const std::string tail = "q_est_w,q_est_x,q_est_y,q_est_z,est_error_deg,point_error_deg";
  ASSERT_EQ(line.substr(line.size() - tail.size()), tail);
  int rows = 0, estimated = 0, pointed = 0;
  double point_max = 0.0;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    ASSERT_EQ(v.size(), 46u) << line;
    ++rows;
    const double t = v[0], pe = v[45];
    const adcs::math::Quatd q(v[1], v[2], v[3], v[4]), qe(v[40], v[41], v[42], v[43]);
    if (std::isfinite(v[44])) {
      ++estimated;
      EXPECT_NEAR(qe.w * qe.w + qe.x * qe.x + qe.y * qe.y + qe.z * qe.z, 1.0, 1e-6);
      EXPECT_NEAR(v[44], adcs::math::angle_between(qe, q) * 180.0 / M_PI, 1e-5) << "t " << t;
    }
    if (t < 3.0) {
      EXPECT_TRUE(std::isnan(pe)) << "t " << t << ": before the POINTING command";
    }
    if (std::isfinite(pe)) {
      ++pointed;
      point_max = std::max(point_max, pe);
    }
  }
  EXPECT_EQ(rows, 120);
  EXPECT_GE(estimated, 115);  // valid from 2.1 s on (trust gate off)
  EXPECT_GE(pointed, 100);    // POINTING from 13 s (the command at 3 s; measured 107 rows)
  const double metric_max = num(j["pointing_error_by_ref_deg"]["3"]["max"]);
  std::printf("log: %d rows, %d estimated, %d pointing, max %.3f deg (metrics %.3f)\n", rows, estimated, pointed,
              point_max, metric_max);
  EXPECT_LE(point_max, metric_max + 0.05);
  EXPECT_GE(point_max, metric_max - 0.5);
  std::filesystem::remove_all(o.out_dir);
}

TEST(SimPointing, GroundStationPassAalborg) {
  const Json j = run(adcs::sim::load_scenario(kScen + "pointing_groundstation.toml"));
  print("groundstation", j);
  ASSERT_TRUE(j.contains("pointing_error_by_ref_deg")) << j.dump();
  const Json& g = j["pointing_error_by_ref_deg"]["2"];
  const double g2 = num(g["two_sigma"]);
  std::printf("aalborg pass: %s\n", g.dump().c_str());
  report("H.groundstation.two_sigma_above_mask", g2, "deg", "<= 10", g2 <= 10.0);
  EXPECT_TRUE(j["pointing_entry_s"].is_number());
  // Requirement met: session 9 measured 4.60° (1.38-5.29° over --seed 1..8), session 11 4.94°. Session 6
  // measured 16.54° when the nadir phase had not acquired before the pre-pass (docs/POINTING.md
  // "Session 9").
  EXPECT_LE(g2, 10.0);
  EXPECT_GT(num(j["pointing_max_elevation_deg"], 0.0), 70.0);  // the 77° pass was flown
}

TEST(SimPointing, SlewFromRestAboutThePassAxis) {
  // slew.toml: from rest, POINTING with the slew reference (ref 7: from the estimated attitude
  // at entry, ramped to 0.75 deg/s in 120 s about the orbit normal), the estimator in the loop.
  const Json j = run(adcs::sim::load_scenario(kScen + "slew.toml"));
  print("slew", j);
  const double ts = num(j["slew_time_to_0p72_deg_s"]);
  report("H.slew.time_to_0p72_deg_s", ts, "s", "<= 385", ts <= 385.0);
  EXPECT_LE(ts, 385.0);  // §6.6.2 (session 9: 113.7 s; 108.7-154.0 s over 12 seeds and starts)
  EXPECT_TRUE(j["pointing_entry_s"].is_number());
  EXPECT_EQ(j["final_mode"], "pointing");  // the rate stays below omega_hys2 = 1 deg/s
  // Following the turning reference: every sample after entry (no acquisition gate).
  const double follow = num(j["pointing_error_by_ref_deg"]["7"]["two_sigma"]);
  std::printf("slew: error to the turning reference 2 sigma %.2f deg\n", follow);
  EXPECT_LE(follow, 35.0);  // session 9: 26.3 deg (below 9 on the ramp, 26 about 500 s after entry)
}

TEST(SimPointing, MonteCarloNadir) {
  // Dispersed initial attitude, rates, gyro / magnetometer biases and residual dipole
  // (pointing_nadir.toml [[dispersions]]). Every run: requirement 10 / 15 deg (2 sigma, also per
  // Euler axis); over the runs: p95 of the per-run two_sigma against the goals 5 / 8 deg.
  // CI: 5 runs of 600 s + 1.5 orbits (ASan); verify: 50 full runs.
  const int runs = adcs::test::scaled(5, 50);
  std::vector<double> s2, e2, settled_s2, settled_e2;  // settled: diagnostic (pointing_settled_deg)
  int missed = 0, entered = 0;
  for (int i = 0; i < runs; ++i) {
    adcs::sim::LoadOptions lo;
    lo.disperse = true;
    lo.dispersion_seed = adcs::sim::run_seed(11, static_cast<std::uint64_t>(i));
    adcs::sim::Scenario sc = adcs::sim::load_scenario(kScen + "pointing_nadir.toml", lo);
    sc.seed = 1100U + static_cast<unsigned>(i);
    sc.duration_s = adcs::test::scaled(4000.0, sc.duration_s);  // CI: the loop runs; verify: 5 orbits
    const Json j = run(sc);
    const Json& e = j["pointing_error_deg"];
    const double a = num(e["sunlit"]["two_sigma"]), b = num(e["eclipse"]["two_sigma"], 0.0);
    const bool req = a <= 10.0 && b <= 15.0 && euler_max(j, "sunlit") <= 10.0 && euler_max(j, "eclipse") <= 15.0;
    missed += req ? 0 : 1;
    entered += j["pointing_entry_s"].is_number() ? 1 : 0;
    // Still in POINTING: before the LQR's relative-rate gate (session 8) 3 of 50 runs were spun
    // up past omega_hys2 by the capture within 120 s of the entry and stayed in DETUMBLE.
    EXPECT_EQ(j["final_mode"], "pointing") << "run " << i;
    std::printf("run %d: acq %s sunlit %.2f eclipse %.2f euler %s\n", i, j["acquisition_time_s"].dump().c_str(), a, b,
                j["pointing_euler_two_sigma_deg"].dump().c_str());
    s2.push_back(a);
    e2.push_back(b);
    const Json& st = j["pointing_settled_deg"];
    if (st["sunlit"]["two_sigma"].is_number()) settled_s2.push_back(num(st["sunlit"]["two_sigma"]));
    if (st["eclipse"]["two_sigma"].is_number()) settled_e2.push_back(num(st["eclipse"]["two_sigma"]));
  }
  const double ps = adcs::sim::percentile_linear(s2, 0.95), pe = adcs::sim::percentile_linear(e2, 0.95);
  report("H.mc.runs_missing_requirement", missed, "runs", "0", missed == 0);
  report("H.mc.p95_two_sigma_sunlit", ps, "deg", "<= 5", ps <= 5.0);
  report("H.mc.p95_two_sigma_eclipse", pe, "deg", "<= 8", pe <= 8.0);
  if (!settled_s2.empty() && !settled_e2.empty()) {  // the hold without the capture's remainder
    report("H.mc.p95_settled_two_sigma_sunlit", adcs::sim::percentile_linear(settled_s2, 0.95), "deg", "(diagnostic)", true);
    report("H.mc.p95_settled_two_sigma_eclipse", adcs::sim::percentile_linear(settled_e2, 0.95), "deg", "(diagnostic)", true);
  }
  EXPECT_EQ(entered, runs);  // every run reached POINTING (acquisition: not yet, see the rows)
}

}  // namespace
