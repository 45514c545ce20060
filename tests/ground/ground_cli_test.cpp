// Cross-process ground/node test on the udp loopback bus: starts adcs_node in the
// background (session key provisioned, root key in its "flash", fixed rate 100 mdeg/s), runs
// adcs_ground --json --key against it and checks the decoded results, for CSP v1 and v2. References: the dictionary (hash, ranges, Table H.1 states), the project version
// (CMake PROJECT_VERSION), Vallado's SGP4-VER TLE (epoch 00179.78495062).
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/ground/test_bus.hpp"
#include "can_protocol/dictionary/dictionary_gen.hpp"

namespace {

struct Out {
  int rc = -1;
  std::string out;
  nlohmann::json json() const {
    const auto nl = out.find('\n');
    return nlohmann::json::parse(out.substr(0, nl), nullptr, false);
  }
};

Out run(const std::string& args) {
  const std::string cmd = std::string(ADCS_GROUND_BIN) + " " + args + " 2>/dev/null";
  Out r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) {
    return r;
  }
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) {
    r.out.append(buf, n);
  }
  const int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}


class GroundCli : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    port_ = adcs::test::ground::claim_port(lock_fd_);
    ASSERT_GT(port_, 0) << "no free test bus";
    key_ = "/tmp/adcs-ground-test-" + std::to_string(port_) + ".key";
    root_ = "/tmp/adcs-ground-test-" + std::to_string(port_) + ".root";
    for (const std::string& f : {key_, key_ + ".seq", root_, root_ + ".seq"}) std::remove(f.c_str());
    ASSERT_EQ(run("keygen " + key_ + " --id 1").rc, 0);
    ASSERT_EQ(run("keygen " + root_ + " --id 255").rc, 0);
    bus_ = "--bus udp:" + std::to_string(port_) + " --csp-version " + std::to_string(GetParam());
    // Wait for the ready line (bounded: the node prints it once it listens on the bus).
    const std::string got = adcs::test::ground::spawn(
        {ADCS_NODE_BIN, "--board", "adcs2", "--bus", "udp:" + std::to_string(port_), "--csp-version",
         std::to_string(GetParam()), "--provision-key", key_, "--root-key", root_, "--rate-mdps", "100"},
        pid_);
    ASSERT_GT(pid_, 0);
    ASSERT_NE(got.find("adcs_node: ready board=adcs2 address=5"), std::string::npos) << got;
  }

  void TearDown() override {
    release();
  }

  void release() {
    if (pid_ > 0) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == 0) {
        ::kill(pid_, SIGTERM);
        ASSERT_EQ(::waitpid(pid_, &st, 0), pid_);
      }
      EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "node exit status " << st;
    }
    for (const std::string& f : {key_, key_ + ".seq", root_, root_ + ".seq"}) std::remove(f.c_str());
    if (lock_fd_ >= 0) {
      ::close(lock_fd_);  // releases the flock
      lock_fd_ = -1;
    }
  }

  Out ground(const std::string& args) { return run(bus_ + " --json --key " + key_ + " " + args); }
  Out unsigned_ground(const std::string& args) { return run(bus_ + " --json " + args); }

  int port_ = 0;
  std::string bus_;
  std::string key_, root_;
  pid_t pid_ = -1;
  int lock_fd_ = -1;
};

TEST_P(GroundCli, PingPrintsRtt) {
  const Out r = ground("ping adcs2");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = r.json();
  ASSERT_TRUE(j.contains("rtt_ms")) << r.out;
  EXPECT_GT(j["rtt_ms"].get<double>(), 0.0);
  EXPECT_EQ(j["size"], 8);
  // By address too, 200 bytes (25-26 CAN frames per direction).
  const Out r2 = ground("ping --size 200 5");
  ASSERT_EQ(r2.rc, 0) << r2.out;
  EXPECT_EQ(r2.json()["size"], 200);
}

TEST_P(GroundCli, IdentReportsFirmwareVersionAndDictionaryHash) {
  const Out r = ground("ident adcs2");
  ASSERT_EQ(r.rc, 0) << r.out;
  const auto j = r.json();
  EXPECT_EQ(j["hostname"], "adcs2");
  EXPECT_EQ(j["firmware_version"], ADCS_PROJECT_VERSION);
  char h[16];
  std::snprintf(h, sizeof h, "0x%08X", adcs::dict::kDictionaryHash);
  EXPECT_EQ(j["dictionary_hash"], h);
  EXPECT_EQ(j["dictionary_match"], true);
}

TEST_P(GroundCli, UptimeCountsSecondsSinceStart) {
  const Out r = ground("uptime adcs2");
  ASSERT_EQ(r.rc, 0) << r.out;
  // The node was started by SetUp: well under a minute ago.
  EXPECT_LT(r.json()["uptime_s"].get<int>(), 60);
}

TEST_P(GroundCli, UnknownCommandIsAUsageError) {
  const Out r = ground("send adcs2 NO_SUCH_COMMAND");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.json()["kind"], "usage");
  EXPECT_NE(r.json()["error"].get<std::string>().find("unknown command 'NO_SUCH_COMMAND'"), std::string::npos);
  EXPECT_EQ(ground("frobnicate adcs2").rc, 2);
  EXPECT_EQ(ground("ping adcs9").rc, 2);
}

TEST_P(GroundCli, OutOfRangeArgumentNamesTheRange) {
  // Table H.1: SAMPLE duration 0000-6000 s.
  const Out r = ground("send adcs2 SAMPLE 6001");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.json()["error"].get<std::string>().find("[0, 6000] s"), std::string::npos) << r.out;
  const Out t = ground("send adcs2 SAMPLE ten");
  EXPECT_EQ(t.rc, 2);
  EXPECT_NE(t.json()["error"].get<std::string>().find("not an integer"), std::string::npos) << t.out;
  EXPECT_EQ(ground("set adcs2 test_gain 10.5").rc, 2);
  EXPECT_EQ(ground("set adcs2 firmware_version 1").rc, 2);
}

TEST_P(GroundCli, AbsentNodeTimesOut) {
  const Out r = ground("--timeout 0.3 ping adcs1");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(r.json()["kind"], "timeout");
  EXPECT_NE(r.json()["error"].get<std::string>().find("no reply from adcs1"), std::string::npos);
}

TEST_P(GroundCli, StateCheckNacksAndTransitions) {
  // Boot: DIAGNOSTICS (passed) -> IDLE. POINTING needs DETUMBLE (Table H.1) -> NACK, exit 1,
  // and the reason names the state.
  const Out nack = ground("send adcs2 POINTING");
  EXPECT_EQ(nack.rc, 1);
  EXPECT_EQ(nack.json()["kind"], "nack");
  EXPECT_NE(nack.json()["error"].get<std::string>().find("state IDLE; accepted in: DETUMBLE"), std::string::npos)
      << nack.out;
  EXPECT_EQ(ground("send adcs2 DETUMBLE").rc, 0);
  EXPECT_EQ(ground("send adcs2 POINTING").rc, 0);
  const Out w = ground("watch adcs2 --count 1");
  ASSERT_EQ(w.rc, 0) << w.out;
  EXPECT_EQ(w.json()["state_name"], "POINTING");
  EXPECT_EQ(w.json()["commands_rejected"], 1);
  EXPECT_EQ(w.json()["commands_accepted"], 2);
}

TEST_P(GroundCli, ParametersAndEchoRoundTrip) {
  EXPECT_EQ(ground("get adcs2 default_adcs").json()["value"], 1);  // Table H.2 default
  const Out s = ground("set adcs2 test_gain 2.25");
  ASSERT_EQ(s.rc, 0) << s.out;
  EXPECT_EQ(ground("get adcs2 test_gain").json()["value"], 2.25);
  EXPECT_EQ(ground("send adcs2 USE_MAGNETORQUER_SET 2").rc, 0);
  EXPECT_EQ(ground("get adcs2 magnetorquer_set").json()["value"], 2);
  EXPECT_EQ(ground("send adcs2 DIS_DRIVER 1").rc, 0);  // default mask 7 -> 6
  EXPECT_EQ(ground("get adcs2 drivers_enabled").json()["value"], 6);
  const Out e = ground("send adcs2 TEST_ECHO -7 0.5");
  ASSERT_EQ(e.rc, 0) << e.out;
  EXPECT_EQ(e.json()["reply"]["a"], -7);
  EXPECT_EQ(e.json()["reply"]["x"], 0.5);
}

TEST_P(GroundCli, DumpTimeSyncAndTleUpload) {
  ASSERT_EQ(ground("send adcs2 SAMPLE 5").rc, 0);
  const Out d = ground("dump adcs2 housekeeping");
  ASSERT_EQ(d.rc, 0) << d.out;
  const std::string csv = d.json()["csv"];
  EXPECT_EQ(csv.rfind("uptime_s,state,control_cycles,rx_packets\n", 0), 0u) << csv;
  EXPECT_GE(d.json()["rows"].get<int>(), 1);
  const Out t = ground("time-sync adcs2");
  ASSERT_EQ(t.rc, 0) << t.out;
  EXPECT_EQ(t.json()["node_had_time"], false);
  const std::string tle = "/tmp/adcs_ground_test_" + std::to_string(port_) + ".tle";
  {
    std::ofstream f(tle);
    f << "00005\n1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753\n"
         "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667\n";
  }
  const Out u = ground("tle-upload adcs2 " + tle);
  ASSERT_EQ(u.rc, 0) << u.out;
  EXPECT_EQ(u.json()["epoch_year"], 0);
  EXPECT_DOUBLE_EQ(u.json()["epoch_day"].get<double>(), 179.784);  // 179.78495062 to 1e-3
  {
    std::ofstream f(tle);
    f << "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4754\n"
         "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667\n";
  }
  const Out bad = ground("tle-upload adcs2 " + tle);
  EXPECT_EQ(bad.rc, 2);
  EXPECT_NE(bad.json()["error"].get<std::string>().find("bad format"), std::string::npos) << bad.out;
  std::remove(tle.c_str());
}

TEST_P(GroundCli, UnsignedAndReplayedCommandsAreRefusedAndCounted) {
  const Out r = unsigned_ground("send adcs2 DETUMBLE");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.json()["error"].get<std::string>().find("not authenticated"), std::string::npos) << r.out;
  // The ground counter set back: the node refuses the reused sequence number as a replay.
  ASSERT_EQ(ground("send adcs2 DETUMBLE").rc, 0);
  { std::ofstream f(key_ + ".seq"); f << "0\n"; }
  const Out rep = ground("send adcs2 STANDBY");
  EXPECT_EQ(rep.rc, 1);
  EXPECT_NE(rep.json()["error"].get<std::string>().find("authentication: replay"), std::string::npos) << rep.out;
  const Out w = ground("watch adcs2 --count 1");
  ASSERT_EQ(w.rc, 0) << w.out;
  EXPECT_EQ(w.json()["state_name"], "DETUMBLE");
  EXPECT_EQ(w.json()["auth_refused"], 2);
  EXPECT_EQ(w.json()["key_id"], 1);
  EXPECT_EQ(w.json()["auth_last"], 6);  // modes::AuthResult::Replay
}

TEST_P(GroundCli, RekeyWithTheRootKeyInstallsANewSessionKey) {
  const std::string k2 = key_ + "2";
  std::remove(k2.c_str());
  std::remove((k2 + ".seq").c_str());
  ASSERT_EQ(run("keygen " + k2 + " --id 2").rc, 0);
  ASSERT_EQ(ground("send adcs2 DETUMBLE").rc, 0);  // counter 1 on the node
  // Signed with the session key instead of the root key: refused.
  const Out bad = run(bus_ + " --json --root-key " + key_ + " rekey adcs2 " + k2);
  EXPECT_EQ(bad.rc, 1) << bad.out;
  const Out r = run(bus_ + " --json --root-key " + root_ + " rekey adcs2 " + k2 + " --floor 1000");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.json()["key_id"], 2);
  const Out old_key = ground("send adcs2 STANDBY");
  EXPECT_EQ(old_key.rc, 1);
  EXPECT_NE(old_key.json()["error"].get<std::string>().find("wrong key id"), std::string::npos) << old_key.out;
  const Out new_key = run(bus_ + " --json --key " + k2 + " send adcs2 STANDBY");
  EXPECT_EQ(new_key.rc, 0) << new_key.out;
  const Out w = run(bus_ + " --json watch adcs2 --count 1");
  EXPECT_EQ(w.json()["key_id"], 2);
  EXPECT_EQ(w.json()["auth_seq"], 1001);  // floor 1000, then one command
  EXPECT_EQ(w.json()["state_name"], "STANDBY");
  std::remove(k2.c_str());
  std::remove((k2 + ".seq").c_str());
}

TEST_P(GroundCli, UnsignedRebootIsIgnoredSignedRebootStopsTheNode) {
  ASSERT_EQ(unsigned_ground("reboot adcs2").rc, 0);  // sent, but refused by the node
  EXPECT_EQ(ground("ping adcs2").rc, 0);             // still running
  EXPECT_EQ(ground("watch adcs2 --count 1").json()["auth_refused"], 1);
  ASSERT_EQ(ground("reboot adcs2").rc, 0);
  int st = 0;
  ASSERT_EQ(::waitpid(pid_, &st, 0), pid_);  // the node exits by itself (no kill)
  pid_ = -1;
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
}

INSTANTIATE_TEST_SUITE_P(CspVersions, GroundCli, ::testing::Values(1, 2),
                         [](const auto& p) { return "v" + std::to_string(p.param); });

}  // namespace

// Issue F deliverable 4: the DIAGNOSTICS result table in telemetry. adcs_node --diag gyro_stuck
// runs the ADCS2 sensor checks with the x gyro output frozen: the decoded telemetry shows the
// failed check (diag_gyro bit 9 "x stuck", check ran), the verdict "recovered", the latched
// axis in gyro_faults, a magnetometer and coil table without faults, and the verdict time.
TEST(GroundCliDiag, FailedGyroCheckShowsInTheDecodedTelemetry) {
  int lock_fd = -1;
  const int port = adcs::test::ground::claim_port(lock_fd);
  ASSERT_GT(port, 0) << "no free test bus";
  pid_t pid = -1;
  const std::string got = adcs::test::ground::spawn(
      {ADCS_NODE_BIN, "--board", "adcs2", "--bus", "udp:" + std::to_string(port), "--diag", "gyro_stuck"}, pid);
  ASSERT_GT(pid, 0);
  EXPECT_NE(got.find("adcs_node: ready board=adcs2"), std::string::npos) << got;
  const std::string bus = "--bus udp:" + std::to_string(port);
  const Out j = run(bus + " --json watch adcs2 --count 1");
  const Out t = run(bus + " watch adcs2 --count 1");
  ::kill(pid, SIGTERM);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ::close(lock_fd);
  ASSERT_EQ(j.rc, 0) << j.out;
  const nlohmann::json v = j.json();
  EXPECT_EQ(v["diag_gyro"], 0x8000 | (1 << 9)) << v.dump();
  EXPECT_EQ(v["diag_gyro_text"], "x stuck");
  EXPECT_EQ(v["diag_result"], 2);
  EXPECT_EQ(v["diag_result_name"], "recovered");
  EXPECT_EQ(v["gyro_faults"], 1);
  EXPECT_EQ(v["diag_mag"], 0);
  EXPECT_EQ(v["diag_coil_fail"], 0);
  EXPECT_EQ(v["diag_sun"].get<std::uint32_t>() & 0x8000000FU, 0x80000000U) << "sun check ran, boards answer";
  EXPECT_GE(v["diag_t_s"].get<int>(), 3);
  EXPECT_NE(t.out.find("0x8200 (x stuck)"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("2 (recovered)"), std::string::npos) << t.out;
}
