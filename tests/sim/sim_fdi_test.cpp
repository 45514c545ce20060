// Issue F deliverable 5 through the simulator: coil FDI on ADCS1 (seed 001 §6.7 "open or
// shorted coils", §3.6.3 switching to the working set). Cold boot (boot.toml), DETUMBLE from
// 2100 s; then the x air-core coil A (driver 1) opens and the y air-core coil A (driver 2) is
// shorted across its winding. The coil probes (drivers/hbridge/coil_signature.hpp: one driver
// alone at 1.25 V once per second, magnetometers sampled in the on-time, field change vs the
// calibrated signature) latch each fault within kDetect_s, the supervisor switches the axis to
// the second air-core half (drivers 4, 5), the coil outputs follow (ModeDecision::
// coil_driver_mask) and the detumbling still ends below 0.3 deg/s per axis (seed 001 Table 7.1
// requirement), held one orbit. No coil fault is latched before the injection (false alarms).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "drivers/hbridge/coil_signature.hpp"
#include "host_sim/devices/sim_actuators.hpp"
#include "host_sim/devices/sim_board.hpp"
#include "host_sim/runner/runner.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "tests/sim/fault_entry.hpp"
#include "tests/support/verify.hpp"

namespace {

using adcs::sim::Fault;
using adcs::sim::Scenario;
using Json = nlohmann::ordered_json;

const std::string kBoot = std::string(ADCS_SOURCE_DIR) + "/host_sim/scenarios/boot.toml";
const std::string kEst = std::string(ADCS_SOURCE_DIR) + "/host_sim/scenarios/estimation.toml";
constexpr double kDetect_s = 30.0;  // [s] detection bound asserted (3 trials per driver, 1 probe/s)

using adcs::test::fault;

Json run(const Scenario& sc) {
  adcs::sim::RunOptions o;
  o.progress = false;
  o.write_log = false;
  return adcs::sim::run_simulation(sc, o);
}

/// First FDI event of `kind` (modes::FdiEventKind) for `unit` at or after t0; -1 if none.
double first_event(const Json& ev, int kind, int unit, double t0, int* detail = nullptr) {
  for (const auto& e : ev) {
    if (e[0].get<double>() < t0 || e[1] != kind || e[2] != unit) continue;
    if (detail != nullptr) *detail = e[3].get<int>();
    return e[0].get<double>();
  }
  return -1.0;
}

/// The driver mask carried by the last DriverSwitched event (kind 4: unit = bits 0-7, detail = bit 8).
int last_mask(const Json& ev) {
  int m = -1;
  for (const auto& e : ev)
    if (e[1] == 4) m = e[2].get<int>() | (e[3].get<int>() << 8);
  return m;
}

}  // namespace

// The flight calibration table (scripts/oracle_coil_signature.py: numerical Biot–Savart and
// point dipoles) against the simulator's coil field (host_sim/devices/coil_field.cpp: exact
// finite-wire sums) with the coil driven at +1.25 V, 30 °C, read 80 ms later (iron core τ = L/R = 5.6 ms).
TEST(SimFdi, CoilSignatureTableMatchesTheSimulatorsCoilField) {
  double worst = 0.0;
  for (int board = 1; board <= 2; ++board) {
    const adcs::sim::SimBoardConfig bc = adcs::sim::default_board_config(board, 1);
    for (int unit = 0; unit < 2; ++unit) {
      for (int d = 1; d <= 9; ++d) {
        adcs::sim::SimActuators a;
        a.command_duty(1, d - 1, 6250, 0.0);  // 1.25 V on the full bridge
        a.command_enable(1, d, true, 0.0);
        const adcs::math::Vec3d b = a.coil_field_at_point_B(0.08, bc.mag[unit].position_B) * 1e9;
        std::int32_t e[3];
        adcs::drivers::expected_coil_field_nT(board, unit, d, 1250, e);
        const double n = b.norm();
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(e[i], b[i], 0.002 * n + 1.0) << "board " << board << " unit " << unit << " driver " << d;
          worst = std::fmax(worst, std::fabs(e[i] - b[i]) / n);
        }
      }
    }
  }
  std::printf("coil signature table vs simulator: worst %.2e of |B|\n", worst);
}

// DIAGNOSTICS actuator check at the cold boot on the simulator (air-core and iron-core probes
// through the runner's polling): the coil open from the start fails, every other one passes.
TEST(SimFdi, DiagnosticsActuatorCheckFailsAnOpenCoilAtBoot) {
  Scenario sc = adcs::sim::load_scenario(kBoot);
  sc.duration_s = 20.0;
  sc.faults.push_back(fault(0.0, "coil_open", "coil.y.air_b", 0.0));  // driver 5
  const Json j = run(sc);
  const Json& ev = j["run"]["firmware"]["adcs1"]["fdi_events"];
  int n_coil = 0;
  for (const auto& e : ev) n_coil += e[1] == 2 ? 1 : 0;
  EXPECT_EQ(n_coil, 1) << ev.dump();
  const double t = first_event(ev, 2, 4, 0.0);
  EXPECT_GT(t, 0.0) << ev.dump();
  EXPECT_LE(t, 6.5) << "inside DIAGNOSTICS (coil check deadline 6 s)";
  EXPECT_EQ(last_mask(ev), -1) << "driver 5 was not in use: the working set 0x007 is unchanged";
  EXPECT_EQ(j["mode_timeline"][0][1], "diagnostics") << j["mode_timeline"].dump();
  EXPECT_EQ(j["mode_timeline"].back()[2], "diagnostics: switched to working set") << j["mode_timeline"].dump();
  adcs::test::report("F.sim.diag_coil_check_detects_open", t, "s", "inside DIAGNOSTICS", t > 0.0 && t <= 6.5);
}

TEST(SimFdi, OpenAndShortedCoilsAreDetectedSwitchedAndDetumblingEnds) {
  Scenario sc = adcs::sim::load_scenario(kBoot);
  const double t_open = 2300.0, t_short = 2600.0;
  sc.duration_s = 20000.0;  // the start at 2100 s, detumbling, one orbit (5.9e3 s) held below 0.3 deg/s
  sc.faults.push_back(fault(t_open, "coil_open", "coil.x.air_a", 0.0));
  sc.faults.push_back(fault(t_short, "coil_short", "driver2", 0.0));
  const Json j = run(sc);
  const Json& ev = j["run"]["firmware"]["adcs1"]["fdi_events"];
  // No coil fault before the first injection.
  for (const auto& e : ev) {
    if (e[1] == 2) {
      EXPECT_GE(e[0].get<double>(), t_open) << "false coil alarm: " << e.dump();
    }
  }
  int d_open = -1, d_short = -1;
  const double t1 = first_event(ev, 2, 0, t_open, &d_open);   // CoilFault, driver index 0
  const double t2 = first_event(ev, 2, 1, t_short, &d_short);  // driver index 1
  ASSERT_GE(t1, 0.0) << ev.dump() << j["run"]["firmware"]["adcs1"]["mode_timeline"].dump();
  ASSERT_GE(t2, 0.0) << ev.dump();
  EXPECT_EQ(d_open, 3) << "NoField (no current sense on this H-bridge)";
  EXPECT_EQ(d_short, 3);
  EXPECT_LE(t1 - t_open, kDetect_s);
  EXPECT_LE(t2 - t_short, kDetect_s);
  EXPECT_EQ(last_mask(ev), 0x01C) << "x: driver 4, y: driver 5, z: driver 3";
  EXPECT_EQ(j["final_mode"], "detumble");
  ASSERT_TRUE(j["detumble_time_s"].is_number()) << "detumbling did not end below 0.3 deg/s (held 1 orbit)";
  const double t_det = j["detumble_time_s"].get<double>();
  std::printf("open detected after %.1f s, short after %.1f s, detumbled %.0f s after the start\n", t1 - t_open,
              t2 - t_short, t_det);
  adcs::test::report("F.sim.coil_open_detection", t1 - t_open, "s", "<= 30 s", t1 - t_open <= kDetect_s);
  adcs::test::report("F.sim.coil_short_detection", t2 - t_short, "s", "<= 30 s", t2 - t_short <= kDetect_s);
  adcs::test::report("F.sim.detumble_with_coil_faults", t_det, "s", "below 0.3 deg/s", true);
}

// ADCS2 gyro FDI (issue F deliverable 5) on estimation.toml (seed Table 6.2 errors, 0.02 rad/s,
// estimator running): the x gyro output freezes (gyro_stuck), dies (gyro_dead) or gets 2 °/s of
// noise (gyro_noisy, 10× the datasheet) at 400 s, after the filter has converged. The FDI
// latches that axis (GyroFault event), the estimator leaves the gyro out (UKF on its dynamics
// model: estimation.gyro_excluded grows) and the attitude estimate stays valid and within 5°
// (convergence_time_s stays before the fault: the error never reached 5° again; the error of
// the last 300 s stays below 5°). 1000 s each; CI runs gyro_stuck, ADCS_VERIFY=1 all three.
TEST(SimFdi, GyroFaultsAreDetectedAndTheEstimateStaysValid) {
  const double t_fault = 400.0, t_end = 1000.0;
  struct Case { const char* kind; double value; int detail; double bound_s; };
  const Case cases[] = {{"gyro_stuck", 0.0, 2, 2.5}, {"gyro_dead", 0.0, 1, 1.5}, {"gyro_noisy", 2.0, 3, 6.5}};
  for (const Case& c : cases) {
    if (!adcs::test::full_size() && std::string(c.kind) != "gyro_stuck") continue;  // CI: one of three (20 s)
    Scenario sc = adcs::sim::load_scenario(kEst);
    sc.duration_s = t_end;
    sc.faults.push_back(fault(t_fault, c.kind, "gyro.x", c.value));
    const Json j = run(sc);
    const Json& ev = j["run"]["firmware"]["adcs2"]["fdi_events"];
    for (const auto& e : ev) {
      if (e[1] == 1) {
        EXPECT_GE(e[0].get<double>(), t_fault) << "false gyro alarm: " << e.dump();
      }
    }
    int detail = -1;
    const double t = first_event(ev, 1, 0, t_fault, &detail);  // GyroFault, axis x
    ASSERT_GE(t, 0.0) << c.kind << " " << ev.dump();
    EXPECT_EQ(detail, c.detail) << c.kind << " (modes::SensorFault)";
    EXPECT_LE(t - t_fault, c.bound_s) << c.kind;
    const Json& e = j["estimation"];
    EXPECT_GT(e["gyro_excluded"].get<double>(), 0.95 * 10.0 * (t_end - t)) << c.kind << " " << e.dump();
    const double t_conv = j["convergence_time_s"].is_number() ? j["convergence_time_s"].get<double>() : 1e9;
    EXPECT_LT(t_conv, t_fault) << c.kind << ": the error reached 5 deg after the fault";
    EXPECT_EQ(e["state"], 3) << c.kind << " (EstState::Running: estimate valid at the end)";
    const Json& last = j["attitude_error_last_300s_deg"];  // 300..600 s after the fault
    const double amax = last["max"].is_number() ? last["max"].get<double>() : 99.0;
    const double a95 = last["p95"].is_number() ? last["p95"].get<double>() : 99.0;
    EXPECT_LT(amax, 5.0) << c.kind;
    std::printf("%s: detected %.1f s after the injection; attitude error 300-600 s after it p95 %.2f max %.2f deg, "
                "valid fraction %.3f, %d gyro samples excluded\n",
                c.kind, t - t_fault, a95, amax, e["valid_fraction"].get<double>(), e["gyro_excluded"].get<int>());
    adcs::test::report((std::string("F.sim.") + c.kind + "_detection").c_str(), t - t_fault, "s", "latched, gyro left out", t - t_fault <= c.bound_s);
    adcs::test::report((std::string("F.sim.") + c.kind + "_attitude_error_max").c_str(), amax, "deg", "< 5 deg 300-600 s after the fault",
                       t_conv < t_fault && amax < 5.0);
  }
}
