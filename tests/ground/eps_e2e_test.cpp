// EPS over the udp loopback bus: adcs_eps powers a real adcs_node process as ADCS2 (seed 001
// Table H.1 ADCS_ON / ADCS_OFF / ADCS_SET_DEFAULT), driven by adcs_ground --key. A power cut
// (ADCS_OFF) makes the board disappear from the bus; power on again and it answers, with its
// boot counter (persisted in its EEPROM file) one higher: the power cycle is a real one.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/ground/test_bus.hpp"

namespace {

using Out = adcs::test::ground::GroundOut;

Out run(const std::string& args) { return adcs::test::ground::run_tool(ADCS_GROUND_BIN, args); }


/// Retry a read-only request until the node answers (it needs a moment after power-on).
Out until_ok(const std::string& args) {
  Out r;
  for (int k = 0; k < 40; ++k) {
    r = run(args);
    if (r.rc == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return r;
}

TEST(EpsE2e, PowersTheDefaultBoardAndCutsItsPowerOnCommand) {
  int lock = -1;
  const int port = adcs::test::ground::claim_port(lock);
  ASSERT_GT(port, 0);
  const std::string base = "/tmp/adcs-eps-e2e-" + std::to_string(port);
  const std::string key = base + ".key", eeprom = base + ".adcs2", eps_eeprom = base + ".eps";
  for (const std::string& f : {key, key + ".seq", eeprom, eps_eeprom}) std::remove(f.c_str());
  ASSERT_EQ(run("keygen " + key).rc, 0);
  const std::string bus = "udp:" + std::to_string(port);
  const std::string node = std::string(ADCS_NODE_BIN) + " --board adcs2 --bus " + bus + " --eeprom " + eeprom +
                           " --provision-key " + key + " >/dev/null 2>&1";
  const pid_t eps = ::fork();
  ASSERT_GE(eps, 0);
  if (eps == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 2);
    ::execl(ADCS_EPS_BIN, ADCS_EPS_BIN, "--bus", bus.c_str(), "--eeprom", eps_eeprom.c_str(), "--provision-key",
            key.c_str(), "--adcs2", node.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const std::string g = "--bus " + bus + " --json --key " + key + " ";
  // Seed: ADCS1 per default; nothing is configured for ADCS1 here, so ADCS2 is off.
  Out st = until_ok(g + "send eps EPS_STATUS");
  ASSERT_EQ(st.rc, 0) << st.out;
  EXPECT_EQ(st.json()["reply"]["default_adcs"], 1);
  EXPECT_EQ(st.json()["reply"]["powered"], 1);
  EXPECT_EQ(run(g + "--timeout 0.3 ping adcs2").rc, 1);
  // Unsigned: refused, nothing switched.
  EXPECT_EQ(run("--bus " + bus + " --json send eps ADCS_ON 2").rc, 1);
  ASSERT_EQ(run(g + "send eps ADCS_SET_DEFAULT 2").rc, 0);
  const Out on = run(g + "send eps ADCS_ON 0");  // 0 = the default board, now ADCS2
  ASSERT_EQ(on.rc, 0) << on.out;
  EXPECT_EQ(on.json()["reply"]["powered"], 3);
  Out w = until_ok(g + "watch adcs2 --count 1");
  ASSERT_EQ(w.rc, 0) << w.out;
  const int boots = w.json()["boot_count"].get<int>();
  EXPECT_EQ(boots, 1);
  ASSERT_EQ(run(g + "send adcs2 DETUMBLE").rc, 0);
  ASSERT_EQ(run(g + "send eps ADCS_OFF 2").rc, 0);
  EXPECT_EQ(run(g + "--timeout 0.3 ping adcs2").rc, 1);  // gone: power cut
  ASSERT_EQ(run(g + "send eps ADCS_ON 2").rc, 0);
  w = until_ok(g + "watch adcs2 --count 1");
  ASSERT_EQ(w.rc, 0) << w.out;
  EXPECT_EQ(w.json()["boot_count"], boots + 1);  // a real power cycle, EEPROM kept
  EXPECT_EQ(w.json()["key_id"], 1);
  // Detumbling had started before the cut: the new boot goes DIAGNOSTICS -> DETUMBLE (§3.6.1).
  EXPECT_EQ(w.json()["state_name"], "DETUMBLE");
  // Commands keep working after the cycle: the replay counter survived in the EEPROM file
  // and the ground's counter is above it.
  const Out sb = run(g + "send adcs2 STANDBY");
  EXPECT_EQ(sb.rc, 0) << sb.out;
  ::kill(eps, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(eps, &status, 0), eps);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(run("--bus " + bus + " --timeout 0.3 ping adcs2").rc, 1);  // EPS off: boards off
  for (const std::string& f : {key, key + ".seq", eeprom, eps_eeprom}) std::remove(f.c_str());
  ::close(lock);
}

}  // namespace
