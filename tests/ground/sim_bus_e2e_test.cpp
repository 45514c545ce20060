// The simulator on the bus (issue F, `./adcs sim SCENARIO --bus udp:PORT`): an adcs_sim process
// runs pointing_nadir.toml (ADCS2 app with physics, bench start in DETUMBLE) at 50x real time
// with its board on a udp loopback bus of its own; the adcs_ground tool pings it, commands
// STANDBY then DETUMBLE (Table H.1: STANDBY from DETUMBLE, DETUMBLE from STANDBY) and sees
// each mode change in telemetry of the same application, and the board clock advancing with
// the simulated time (not the wall clock). Reference: the scenario (start mode, board), Table
// H.1 source states; no timing is asserted (bounded retries only).
// ADCS_TLE through the flight path: the uploaded TLE (tests/support/tle_fixture.hpp B, epoch
// day 280.5) is in telemetry, a signed CSP reboot resets the simulated board, and the next boot
// reports reset cause 6 (commanded), boot count + 1 and the same TLE epoch (from the EEPROM).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/ground/test_bus.hpp"
#include "tests/support/tle_fixture.hpp"

namespace {

using Out = adcs::test::ground::GroundOut;

Out run(const std::string& args) { return adcs::test::ground::run_tool(ADCS_GROUND_BIN, args); }

class SimBusE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    port_ = adcs::test::ground::claim_port(lock_fd_);
    ASSERT_GT(port_, 0) << "no free test bus";
    const std::string tag = "/tmp/adcs-simbus-test-" + std::to_string(port_);
    key_ = tag + ".key";
    out_ = tag + ".d";
    std::remove(key_.c_str());
    std::remove((key_ + ".seq").c_str());
    ASSERT_EQ(run("keygen " + key_ + " --id 1").rc, 0);
    const std::string got = adcs::test::ground::spawn(
        {ADCS_SIM_BIN, std::string(ADCS_SOURCE_DIR) + "/host_sim/scenarios/pointing_nadir.toml", "--bus",
         "udp:" + std::to_string(port_), "--key", key_, "--realtime", "50", "--out", out_, "--no-log", "--no-plots",
         "--quiet"},
        pid_);
    ASSERT_GT(pid_, 0);
    ASSERT_NE(got.find("adcs_sim: ready bus adcs2@5"), std::string::npos) << got;
  }

  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int st = 0;
      EXPECT_EQ(::waitpid(pid_, &st, 0), pid_);
    }
    std::remove(key_.c_str());
    std::remove((key_ + ".seq").c_str());
    (void)std::system(("rm -rf '" + out_ + "'").c_str());
    if (lock_fd_ >= 0) ::close(lock_fd_);
  }

  Out ground(const std::string& args) {
    return run("--bus udp:" + std::to_string(port_) + " --json --key " + key_ + " " + args);
  }
  nlohmann::json watch() { return ground("watch adcs2 --count 1").json(); }

  int port_ = 0;
  int lock_fd_ = -1;
  std::string key_, out_;
  pid_t pid_ = -1;
};

TEST_F(SimBusE2e, GroundCommandsTheSimulatedBoard) {
  ASSERT_EQ(ground("ping adcs2").rc, 0);
  const nlohmann::json w0 = watch();
  ASSERT_TRUE(w0.is_object());
  EXPECT_EQ(w0["state_name"], "DETUMBLE");  // scenario bench start
  const Out sb = ground("send adcs2 STANDBY");
  ASSERT_EQ(sb.rc, 0) << sb.out;
  EXPECT_EQ(watch()["state_name"], "STANDBY");
  const Out dt = ground("send adcs2 DETUMBLE");
  ASSERT_EQ(dt.rc, 0) << dt.out;
  const nlohmann::json w1 = watch();
  EXPECT_EQ(w1["state_name"], "DETUMBLE");
  EXPECT_EQ(w1["commands_accepted"], 2);
  // The board clock is the simulation's: it runs 50x faster than the wall clock, so after
  // 0.5 s of wall time it has advanced by more than the 0.5 s a wall-clock node would show.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const nlohmann::json w2 = watch();
  EXPECT_GT(w2["uptime_s"].get<double>() - w1["uptime_s"].get<double>(), 5.0);
  // A refusal names the state (Table H.1: TEST is not reachable from DETUMBLE).
  const Out bad = ground("send adcs2 TEST");
  EXPECT_EQ(bad.rc, 1);
  EXPECT_NE(bad.out.find("state DETUMBLE"), std::string::npos) << bad.out;
}

TEST_F(SimBusE2e, UploadedTleSurvivesACommandedReboot) {
  const std::string tle = out_ + ".tle";
  {
    std::ofstream f(tle);
    f << adcs::test::kTleB1 << "\n" << adcs::test::kTleB2 << "\n";
  }
  const Out u = ground("tle-upload adcs2 " + tle);
  std::remove(tle.c_str());
  ASSERT_EQ(u.rc, 0) << u.out;
  const nlohmann::json w0 = watch();
  EXPECT_EQ(w0["tle_epoch_day_x1e3"], 280500);
  const int boots = w0["boot_count"].get<int>();
  ASSERT_EQ(ground("reboot adcs2").rc, 0);
  nlohmann::json w1;
  for (int k = 0; k < 50; ++k) {  // bounded: the node is rebuilt at the next simulated step
    w1 = watch();
    if (w1.is_object() && w1["boot_count"].get<int>() == boots + 1) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(w1.is_object());
  EXPECT_EQ(w1["boot_count"], boots + 1);
  EXPECT_EQ(w1["reset_cause"], 6) << "modes::ResetCause::Commanded";
  EXPECT_EQ(w1["tle_epoch_day_x1e3"], 280500) << "the TLE came back from the EEPROM";
}

}  // namespace
