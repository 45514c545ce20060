// Scenario tests of adcs_sim / adcs_montecarlo, run as programs (what a user runs).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/sim/sim_run.hpp"
#include "tests/support/verify.hpp"

namespace {

namespace fs = std::filesystem;
using namespace adcs::test::sim;
const std::string kUncontrolled = kRoot + "/host_sim/scenarios/uncontrolled.toml";
const std::string kDemo = kRoot + "/host_sim/scenarios/demo.toml";

Json without_timing(Json s) {
  s.erase("wall_time_s");
  s.erase("speed_factor");
  s.erase("cpu_time_s");
  return s;
}


// (a) uncontrolled spacecraft, at rest, AAUSAT-II orbit: 1 orbit in CI, 10 under verify.
TEST(SimScenario, UncontrolledHoldsSummaryMetrics) {
  const double duration = adcs::test::scaled(5840.0, 58400.0);
  const std::string out = tmpdir("uncontrolled");
  const Output o = run(sim(kUncontrolled + " --duration " + std::to_string(duration) + " --out " + out + " --json"));
  ASSERT_EQ(o.status, 0) << o.text;
  const Json s = read_json(out + "/summary.json");
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), duration);
  // un-Kozai'd SGP4 mean motion of the TLE (14.81792083 rev/day Kozai -> 5830.7 s); Brouwer
  // mean motion is slightly higher: 5827.1 s
  EXPECT_NEAR(s["orbit_period_s"].get<double>(), 5827.1, 1.0);
  const Json w = s["final_omega_BN_B_deg_s"];
  ASSERT_EQ(w.size(), 3u);
  const double rate = std::sqrt(w[0].get<double>() * w[0].get<double>() + w[1].get<double>() * w[1].get<double>() +
                                w[2].get<double>() * w[2].get<double>());
  EXPECT_NEAR(rate, s["final_rate_deg_s"].get<double>(), 1e-12);
  // seed 001 App. E.4: disturbances alone leave an at-rest satellite slowly tumbling
  EXPECT_LT(rate, 0.5);
  EXPECT_GT(s["max_rate_deg_s"].get<double>(), 0.01);  // the disturbances do act
  EXPECT_EQ(s["avg_power_mW"].get<double>(), 0.0);     // no coil commanded
  EXPECT_NEAR(s["avg_board_power_mW"].get<double>(), 57.0, 1e-6);  // ADCS1, seed Table H.9
  EXPECT_EQ(s["final_mode"].get<std::string>(), "none");
  // umbra ~1979 s of 5830 s on this orbit (estimation/sun README, two-body) -> 0.66 sunlit
  EXPECT_NEAR(s["sunlit_fraction"].get<double>(), 0.66, 0.02);
  EXPECT_GT(s["min_altitude_km"].get<double>(), 600.0);
  EXPECT_LT(s["max_altitude_km"].get<double>(), 680.0);
  EXPECT_EQ(s["run"]["firmware"]["adcs1"]["control_cycles"].get<int>(), static_cast<int>(duration * 10));
  // log: header + one row per 10 s (outputs.log_period_s)
  std::ifstream log(out + "/log.csv");
  int lines = 0;
  for (std::string l; std::getline(log, l);) ++lines;
  EXPECT_EQ(lines, 1 + static_cast<int>(duration / 10.0));
  const double speed = s["speed_factor"].get<double>();
  // a benchmark number, not an assertion; only an optimised build gives the figure
#ifdef NDEBUG
  adcs::test::report("C.speed_factor", speed, "x", ">= 5000x (goal 20000x)", speed >= 5000.0);
#else
  std::printf("speed %.0fx in a debug build (the VERIFY row comes from host-release)\n", speed);
#endif
  std::printf("uncontrolled %.0f s: final rate %.4f deg/s, max %.4f deg/s, speed %.0fx wall, %.0fx CPU\n",
              duration, rate, s["max_rate_deg_s"].get<double>(), speed, duration / s["cpu_time_s"].get<double>());
}

// (b) same seed -> identical log and summary (timing aside); different runs -> different.
TEST(SimScenario, DeterministicForASeed) {
  const std::string a = tmpdir("det_a"), b = tmpdir("det_b"), c = tmpdir("det_c");
  const std::string args = kDemo + " --duration 300 --run 3 --seed 7 --set outputs.log_period_s=0.1";
  ASSERT_EQ(run(sim(args + " --out " + a)).status, 0);
  ASSERT_EQ(run(sim(args + " --out " + b)).status, 0);
  ASSERT_EQ(run(sim(kDemo + " --duration 300 --run 4 --seed 7 --set outputs.log_period_s=0.1 --out " + c)).status, 0);
  const std::string la = slurp(a + "/log.csv");
  EXPECT_GT(la.size(), 100000u);
  EXPECT_EQ(la, slurp(b + "/log.csv"));
  EXPECT_EQ(without_timing(read_json(a + "/summary.json")), without_timing(read_json(b + "/summary.json")));
  EXPECT_NE(la, slurp(c + "/log.csv"));  // run 4 draws other dispersions
  EXPECT_NE(read_json(a + "/summary.json")["run"]["dispersed"], read_json(c + "/summary.json")["run"]["dispersed"]);
}

// (b') no dispersions, only the device-noise seed differs: the firmware's magnetometer samples
// (fw_b_B columns) and hence the run differ; the same seed repeats exactly.
TEST(SimScenario, SeedChangesTheDeviceNoise) {
  const std::string a = tmpdir("noise_a"), b = tmpdir("noise_b"), c = tmpdir("noise_c");
  const std::string args = kDemo + " --duration 60 --set outputs.log_period_s=0.1";
  ASSERT_EQ(run(sim(args + " --seed 8 --out " + a)).status, 0);
  ASSERT_EQ(run(sim(args + " --seed 8 --out " + b)).status, 0);
  ASSERT_EQ(run(sim(args + " --seed 9 --out " + c)).status, 0);
  const std::string la = slurp(a + "/log.csv"), lc = slurp(c + "/log.csv");
  EXPECT_EQ(la, slurp(b + "/log.csv"));
  EXPECT_NE(la, lc);
  // the truth starts identical: the first data row (t = 0, before any actuation) matches
  const auto row = [](const std::string& l, int n) {
    std::size_t p = 0;
    for (int i = 0; i < n; ++i) p = l.find('\n', p) + 1;
    return l.substr(p, l.find('\n', p) - p);
  };
  EXPECT_EQ(row(la, 1).substr(0, 60), row(lc, 1).substr(0, 60));
}

// (c) 2 shards into one folder, 2 shards merged from separate folders, unsharded: identical.
TEST(SimScenario, MonteCarloShardsMergeToTheSameStatistics) {
  const int runs = adcs::test::scaled(6, 20);
  const std::string dur = adcs::test::full_size() ? "1200" : "200";
  const std::string mc = std::string(ADCS_MC_BIN) + " " + kDemo + " --quiet --no-plots --duration " + dur +
                         " --runs " + std::to_string(runs);
  const std::string whole = tmpdir("mc_whole"), same = tmpdir("mc_same"), s0 = tmpdir("mc_s0"),
                    s1 = tmpdir("mc_s1"), merged = tmpdir("mc_merged");
  ASSERT_EQ(run(mc + " --jobs 2 --out " + whole).status, 0);
  ASSERT_EQ(run(mc + " --shard 0/2 --out " + same).status, 0);
  ASSERT_EQ(run(mc + " --shard 1/2 --out " + same).status, 0);
  ASSERT_EQ(run(mc + " --shard 0/2 --out " + s0).status, 0);
  ASSERT_EQ(run(mc + " --shard 1/2 --out " + s1).status, 0);
  const Output m = run(std::string(ADCS_MC_BIN) + " --no-plots --merge " + s0 + " " + s1 + " --out " + merged);
  ASSERT_EQ(m.status, 0) << m.text;
  const Json w = read_json(whole + "/stats.json");
  EXPECT_EQ(w["runs"].get<int>(), runs);
  for (const std::string& d : {same, merged}) {
    const Json o = read_json(d + "/stats.json");
    EXPECT_EQ(o["runs"], w["runs"]) << d;
    EXPECT_EQ(o["stats"], w["stats"]) << d;
    EXPECT_EQ(o["histograms"], w["histograms"]) << d;
  }
  // the dispersion of the initial rate shows up in the statistics
  EXPECT_GT(w["stats"]["final_rate_deg_s"]["std"].get<double>(), 0.5);
  const Json st = w["stats"]["final_rate_deg_s"];
  EXPECT_LE(st["min"].get<double>(), st["p50"].get<double>());
  EXPECT_LE(st["p50"].get<double>(), st["p95"].get<double>());
  EXPECT_LE(st["p95"].get<double>(), st["max"].get<double>());
  int total = 0;
  for (const auto& c : w["histograms"]["final_rate_deg_s"]["counts"]) total += c.get<int>();
  EXPECT_EQ(total, runs);
}

// Nested summary blocks (attitude_error_deg.sunlit.p95, ...) are aggregated under dotted
// names: the campaign's max equals the largest per-run value.
TEST(SimScenario, MonteCarloAggregatesNestedMetrics) {
  const std::string out = tmpdir("mc_nested");
  const std::string est = kRoot + "/host_sim/scenarios/estimation.toml";
  ASSERT_EQ(run(std::string(ADCS_MC_BIN) + " " + est + " --quiet --no-plots --duration 300 --runs 2 --jobs 2 --out " + out).status, 0);
  const Json w = read_json(out + "/stats.json");
  ASSERT_TRUE(w["stats"].contains("attitude_error_deg.sunlit.p95")) << w["stats"].dump();
  double mx = 0.0;
  for (const char* r : {"/runs/run_00000/summary.json", "/runs/run_00001/summary.json"})
    mx = std::max(mx, read_json(out + r)["attitude_error_deg"]["sunlit"]["p95"].get<double>());
  EXPECT_DOUBLE_EQ(w["stats"]["attitude_error_deg.sunlit.p95"]["max"].get<double>(), mx);
  EXPECT_EQ(w["stats"]["attitude_error_deg.sunlit.p95"]["n"].get<int>(), 2);
}

// (d) scenario errors name the file, the line and the key; exit status 2.
TEST(SimScenario, ErrorsNameFileLineAndKey) {
  const std::string dir = tmpdir("errors");
  const std::string bad = dir + "/bad.toml";
  std::string text = slurp(kUncontrolled);
  // line numbers below count from the top of uncontrolled.toml
  const std::string good = "omega_BN_B_deg_s = [0.0, 0.0, 0.0]";
  const std::size_t pos = text.find(good);
  ASSERT_NE(pos, std::string::npos);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  text.replace(pos, good.size(), "omega_BN_B_deg_s = [0.0, 0.0]");
  std::ofstream(bad) << text << "\n[sim2]\nfoo = 1\n";
  Output o = run(sim(bad));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find(bad + ":" + std::to_string(line) + ":"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("key 'initial.omega_BN_B_deg_s'"), std::string::npos) << o.text;

  const std::string orig = slurp(kUncontrolled);
  std::ofstream(bad) << orig << "\n[sim2]\nfoo = 1\n";
  const int foo_line = 1 + static_cast<int>(std::count(orig.begin(), orig.end(), '\n')) + 2;
  o = run(sim(bad + " --duration 1"));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find(bad + ":" + std::to_string(foo_line) + ":"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("key 'sim2.foo': unknown key"), std::string::npos) << o.text;

  o = run(sim(kUncontrolled + " --set initial.omega_BN_B_deg_s=[1,2]"));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find("--set initial.omega_BN_B_deg_s:1:"), std::string::npos) << o.text;
  o = run(sim(kUncontrolled + " --set sim.duraton_s=5"));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find("key 'sim.duraton_s': unknown key"), std::string::npos) << o.text;
  o = run(sim(kUncontrolled + " --set sim.boards='[\"adcs3\"]'"));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find("key 'sim.boards'"), std::string::npos) << o.text;
  // a TOML syntax error: file and line from the parser
  std::ofstream(bad) << "[sim]\nduration_s = = 3\n";
  o = run(sim(bad));
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.text.find(bad + ":2:"), std::string::npos) << o.text;
}

}  // namespace
