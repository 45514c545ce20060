// Issue G acceptance through the simulator: host_sim/scenarios/estimation.toml (seed 001
// Table 6.2 conditions: magnetometer bias (5, 1, −3) µT, gyro bias 0.2 °/s, 1° magnetometer
// displacement, 1 % inertia error, 0.02 rad/s, 2 orbits), the ADCS2 application estimating
// with its drivers, onboard SGP4/IGRF/Sun and the tuned UKF; metrics from
// host_sim/runner/attitude_metrics (summary.json).
// The goals (p95 ≤ 1.5° sunlit / ≤ 3° eclipse, max ≤ 3° / 6°, converged within 300 s)
// are reported with report() and asserted, plus the robustness items (no covariance reset, no
// UKF fault, biases recovered). Measured: docs/ATTITUDE.md "Closed loop" and "Session 5".
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "host_sim/runner/runner.hpp"
#include "host_sim/scenario/random.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "tests/support/verify.hpp"

namespace {

using Json = nlohmann::ordered_json;
const std::string kEst = std::string(ADCS_SOURCE_DIR) + "/host_sim/scenarios/estimation.toml";

Json run(const adcs::sim::Scenario& sc) {
  adcs::sim::RunOptions o;
  o.progress = false;
  o.write_log = false;
  return adcs::sim::run_simulation(sc, o);
}

double num(const Json& j, double dflt = 1e9) { return j.is_number() ? j.get<double>() : dflt; }

TEST(SimEstimation, SeedTable62ConditionsTwoOrbits) {
  const Json j = run(adcs::sim::load_scenario(kEst));
  ASSERT_TRUE(j.contains("attitude_error_deg")) << j.dump();
  const Json& a = j["attitude_error_deg"];
  const double s95 = num(a["sunlit"]["p95"]), smax = num(a["sunlit"]["max"]);
  const double e95 = num(a["eclipse"]["p95"]), emax = num(a["eclipse"]["max"]);
  const double t_init = num(j["filter_init_s"]), t_valid = num(j["estimate_first_valid_s"]);
  const double t_conv = num(j["convergence_time_s"]);
  const double sun95 = num(j["sun_vector_error_deg"]["p95"]), rate95 = num(j["rate_error_deg_s"]["p95"]);
  const Json& e = j["estimation"];
  adcs::test::report("G.sim.attitude_sunlit_p95", s95, "deg", "<= 1.5 deg", s95 <= 1.5);
  adcs::test::report("G.sim.attitude_eclipse_p95", e95, "deg", "<= 3 deg", e95 <= 3.0);
  adcs::test::report("G.sim.attitude_sunlit_max", smax, "deg", "<= 3 deg", smax <= 3.0);
  adcs::test::report("G.sim.attitude_eclipse_max", emax, "deg", "<= 6 deg", emax <= 6.0);
  const Json& a3 = j["attitude_error_after_300s_deg"];
  const double s3max = num(a3["sunlit"]["max"]), e3max = num(a3["eclipse"]["max"]);
  adcs::test::report("G.sim.attitude_sunlit_max_after_300s", s3max, "deg", "<= 3 deg", s3max <= 3.0);
  adcs::test::report("G.sim.attitude_eclipse_max_after_300s", e3max, "deg", "<= 6 deg", e3max <= 6.0);
  adcs::test::report("G.sim.convergence_time", t_conv, "s", "<= 300 s from the start", t_conv <= 300.0);
  adcs::test::report("G.sim.sun_vector_p95", sun95, "deg", "(photodiodes, albedo in truth)", true);
  adcs::test::report("G.sim.rate_error_p95", rate95, "deg/s", "(after convergence)", true);
  // All goals met since session 5 (seed 7; docs/ATTITUDE.md "Session 5 — final"): sunlit p95
  // 1.04° / max 2.83°, eclipse p95 1.58° / max 2.71° (session 4: 1.40 / 4.68°, 2.35 / 3.13°):
  // the trust gate (filter initialised at 1 s, valid at 126 s when its 1σ came below 1.2°; the
  // 8° Wahba start with the uncorrected magnetometer bias excluded), the cut sun axis left out
  // of the update (the eclipse-exit peaks of 3.3°) and the onboard magnetometer alignment;
  // converged (valid and below 5° for good) at 126 s.
  EXPECT_LE(e95, 3.0);
  EXPECT_LE(emax, 6.0);
  EXPECT_LE(t_conv, 300.0);
  EXPECT_LE(t_init, 5.0);
  EXPECT_LE(t_valid, 200.0);
  EXPECT_LE(s95, 1.5);
  EXPECT_LE(smax, 3.0);
  EXPECT_LE(s3max, 3.0);
  EXPECT_LE(num(j["euler_error_max_deg"]["sunlit_after_1000s"]), 5.41);   // seed Table 6.2 last row
  EXPECT_LE(num(j["euler_error_max_deg"]["eclipse_after_1000s"]), 9.51);  // seed
  EXPECT_LE(sun95, 5.7);  // measured 4.13° (session 4)
  EXPECT_LE(rate95, 0.05);
  EXPECT_EQ(e["p_resets"].get<int>(), 0);
  EXPECT_EQ(e["ukf_fault_steps"].get<int>(), 0);
  EXPECT_EQ(e["inits"].get<int>(), 1);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e["gyro_bias_deg_s"][i].get<double>(), 0.2, 0.01) << i;
}

TEST(SimEstimation, MonteCarloNoDivergence) {
  // Dispersed initial attitude, rates (±1.5 °/s) and biases (gyro ±0.3 °/s, magnetometer ±6 µT):
  // no run diverges (error > 20° after convergence or a covariance reset); p95 over runs of
  // the per-run sunlit p95 reported against the 2°.
  const int runs = adcs::test::scaled(10, 100);
  std::vector<double> p95s;
  int diverged = 0;
  for (int i = 0; i < runs; ++i) {
    adcs::sim::LoadOptions lo;
    lo.disperse = true;
    lo.dispersion_seed = adcs::sim::run_seed(7, static_cast<std::uint64_t>(i));
    adcs::sim::Scenario sc = adcs::sim::load_scenario(kEst, lo);
    sc.seed = 7000U + static_cast<unsigned>(i);
    sc.duration_s = adcs::test::scaled(3000.0, 11700.0);  // CI: sunlit arc only (ASan ~20 s a run)
    const Json j = run(sc);
    const double smax = num(j["attitude_error_deg"]["sunlit"]["max"], 0.0);
    const double emax = num(j["attitude_error_deg"]["eclipse"]["max"], 0.0);
    const bool conv = j["convergence_time_s"].is_number();
    const bool bad = !conv || smax > 20.0 || emax > 20.0 || j["estimation"]["p_resets"].get<int>() != 0;
    diverged += bad ? 1 : 0;
    EXPECT_FALSE(bad) << "run " << i << ": " << j["attitude_error_deg"].dump() << " " << j["estimation"].dump();
    const Json& p = j["attitude_error_deg"]["sunlit"]["p95"];
    if (p.is_number()) p95s.push_back(p.get<double>());
  }
  std::sort(p95s.begin(), p95s.end());
  const double p = p95s.empty() ? 1e9 : p95s[static_cast<std::size_t>(0.95 * double(p95s.size() - 1))];
  adcs::test::report("G.sim.mc_runs_diverged", diverged, "runs", "0", diverged == 0);
  adcs::test::report("G.sim.mc_p95_of_sunlit_p95", p, "deg", "<= 2 deg", p <= 2.0);
}

}  // namespace
