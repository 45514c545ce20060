// Ring log and SAMPLE capture end to end on the udp loopback bus: an adcs_node process
// (ADCS2: one log record per second, fixed rate 100 mdeg/s) and the adcs_ground tool:
// dump NODE log / sample NODE -> CSV (columns of ground/verbs_log.cpp), plot only when
// Debian's /usr/bin/python3 with matplotlib is present. References: the node's command line
// (rate, board), Table H.1 (SAMPLE takes DURATION seconds), docs/MODES.md "Logging".
#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/ground/test_bus.hpp"

namespace {

using Out = adcs::test::ground::GroundOut;

Out run(const std::string& args) { return adcs::test::ground::run_tool(ADCS_GROUND_BIN, args); }


std::vector<std::vector<std::string>> read_csv(const std::string& path, std::string& header) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(f, header);
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

enum Col {
  kSeq, kSample, kUptime, kUnix, kMode, kModeName, kFaults, kRateValid, kTimeValid, kEstValid,
  kMag0Valid, kMag0X, kMag0Y, kMag0Z, kMag1Valid, kMag1X, kMag1Y, kMag1Z,
  kQw, kQx, kQy, kQz, kOmegaX, kOmegaY, kOmegaZ, kDipoleX, kDipoleY, kDipoleZ, kNCols
};

// The node's static truth field (host_sim/node/node_main.cpp static_truth): b_B = (20, 10,
// -39) uT = (200, 100, -390) counts at 1 count = 100 nT (drivers/magnetometer/hmc6343.hpp),
// plus the board's permanent magnet at each unit's position (host_sim/devices/sim_board.cpp;
// measured +51 counts on unit 0 z): bound 80 counts = 8 uT per axis.
void expect_field(const std::vector<std::string>& r, int valid_col) {
  ASSERT_EQ(r[valid_col], "1");
  const double want[3] = {200.0, 100.0, -390.0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::stod(r[valid_col + 1 + k]), want[k], 80.0) << "axis " << k << " col " << valid_col;
  }
}

class LogE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    port_ = adcs::test::ground::claim_port(lock_fd_);
    ASSERT_GT(port_, 0) << "no free test bus";
    const std::string tag = "/tmp/adcs-log-test-" + std::to_string(port_);
    key_ = tag + ".key";
    dir_ = tag + ".d";
    std::remove(key_.c_str());
    std::remove((key_ + ".seq").c_str());
    ASSERT_EQ(std::system(("rm -rf '" + dir_ + "'").c_str()), 0);
    ASSERT_EQ(run("keygen " + key_ + " --id 1").rc, 0);
    bus_ = "--bus udp:" + std::to_string(port_);
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    pid_ = ::fork();
    ASSERT_GE(pid_, 0);
    if (pid_ == 0) {
      ::dup2(fds[1], 1);
      ::close(fds[0]);
      const std::string bus = "udp:" + std::to_string(port_);
      ::execl(ADCS_NODE_BIN, ADCS_NODE_BIN, "--board", "adcs2", "--bus", bus.c_str(), "--provision-key",
              key_.c_str(), "--rate-mdps", "100", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    const std::string got = adcs::test::ground::read_first_line(fds[0]);
    ASSERT_NE(got.find("adcs_node: ready board=adcs2"), std::string::npos) << got;
  }

  void TearDown() override {
    if (pid_ > 0) {
      int st = 0;
      ::kill(pid_, SIGTERM);
      EXPECT_EQ(::waitpid(pid_, &st, 0), pid_);
      EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "node exit status " << st;
    }
    std::remove(key_.c_str());
    std::remove((key_ + ".seq").c_str());
    (void)std::system(("rm -rf '" + dir_ + "'").c_str());
    if (lock_fd_ >= 0) ::close(lock_fd_);
  }

  Out ground(const std::string& args) { return run(bus_ + " --json --key " + key_ + " " + args); }

  // Download `source` until pred(rows) holds (bounded: 60 tries, 0.25 s apart; no timing asserted).
  template <class Pred>
  std::vector<std::vector<std::string>> download_until(const std::string& source, Pred pred, std::string& header) {
    std::vector<std::vector<std::string>> rows;
    for (int k = 0; k < 60; ++k) {
      const Out d = ground("dump adcs2 " + source + " -o " + dir_ + " --no-plot");
      EXPECT_EQ(d.rc, 0) << d.out;
      if (d.rc != 0) break;
      EXPECT_EQ(d.json()["csv"], dir_ + "/adcs2_" + source + ".csv");
      rows = read_csv(dir_ + "/adcs2_" + source + ".csv", header);
      EXPECT_EQ(d.json()["rows"].get<std::size_t>(), rows.size());
      if (pred(rows)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    return rows;
  }

  int port_ = 0;
  std::string bus_, key_, dir_;
  pid_t pid_ = -1;
  int lock_fd_ = -1;
};

const char* kHeader =
    "seq,sample,uptime_s,unix_s,mode,mode_name,faults,rate_valid,time_valid,est_valid,"
    "mag0_valid,mag0_x,mag0_y,mag0_z,mag1_valid,mag1_x,mag1_y,mag1_z,q_w,q_x,q_y,q_z,"
    "omega_x_dps,omega_y_dps,omega_z_dps,dipole_x_Am2,dipole_y_Am2,dipole_z_Am2";

TEST_F(LogE2e, RingLogDownloadHoldsOneRecordPerSecondInOrder) {
  std::string header;
  const auto rows = download_until("log", [](const auto& r) { return r.size() >= 3; }, header);
  EXPECT_EQ(header, kHeader);
  ASSERT_GE(rows.size(), 3u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), static_cast<std::size_t>(kNCols));
    EXPECT_EQ(std::stoul(rows[i][kSeq]), i + 1) << "no gap, oldest first";
    EXPECT_EQ(rows[i][kSample], "0");                  // ADCS2 1 Hz: one sample per record
    EXPECT_EQ(rows[i][kModeName], "IDLE");             // diagnostics pass, nobody commanded a mode
    EXPECT_EQ(rows[i][kRateValid], "1");               // --rate-mdps 100
    EXPECT_EQ(rows[i][kTimeValid], "0");               // no TIME_SYNC
    EXPECT_EQ(rows[i][kUnix], "0");
    EXPECT_EQ(rows[i][kFaults], "0");
    expect_field(rows[i], kMag0Valid);                 // raw counts of both units
    expect_field(rows[i], kMag1Valid);
    if (rows[i][kEstValid] == "1") {                   // |q| = 1 within Q15 rounding
      double n2 = 0.0;
      for (int k = kQw; k <= kQz; ++k) n2 += std::stod(rows[i][k]) * std::stod(rows[i][k]);
      EXPECT_NEAR(n2, 1.0, 1e-3);
    }
    if (i > 0) {                                       // ADCS2 log period 1 s (H.2.4: 1 Hz)
      EXPECT_GE(std::stod(rows[i][kUptime]) - std::stod(rows[i - 1][kUptime]), 0.999);
    }
  }
}

TEST_F(LogE2e, SampleCapturesDurationSecondsThenStops) {
  std::string header;
  auto rows = download_until("sample", [](const auto&) { return true; }, header);
  EXPECT_EQ(header, kHeader);
  EXPECT_TRUE(rows.empty()) << "no SAMPLE yet";
  // Unsigned SAMPLE: mutating, refused.
  EXPECT_EQ(run(bus_ + " --json send adcs2 SAMPLE 2").rc, 1);
  ASSERT_EQ(ground("send adcs2 SAMPLE 2").rc, 0);
  rows = download_until("sample", [](const auto& r) { return r.size() >= 2; }, header);
  ASSERT_EQ(rows.size(), 2u);
  // Wait until the log is past the end of the capture, then the capture is still 2 rows.
  const double t_end = std::stod(rows[0][kUptime]) + 2.5;
  (void)download_until("log", [&](const auto& r) { return !r.empty() && std::stod(r.back()[kUptime]) > t_end; }, header);
  // The `sample` verb is the same download.
  const Out d = ground("sample adcs2 -o " + dir_ + " --no-plot");
  ASSERT_EQ(d.rc, 0) << d.out;
  EXPECT_EQ(d.json()["rows"], 2);
  rows = read_csv(dir_ + "/adcs2_sample.csv", header);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][kSeq], "1");
  EXPECT_EQ(rows[1][kSeq], "2");
  EXPECT_GE(std::stod(rows[1][kUptime]) - std::stod(rows[0][kUptime]), 0.999);  // 1 s period
  expect_field(rows[0], kMag0Valid);  // the same content as the ring log
  expect_field(rows[1], kMag1Valid);
}

TEST_F(LogE2e, PlotWhenDebianMatplotlibIsPresent) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 with matplotlib not available";
  }
  std::string header;
  (void)download_until("log", [](const auto& r) { return r.size() >= 2; }, header);
  const Out d = ground("dump adcs2 -o " + dir_);
  ASSERT_EQ(d.rc, 0) << d.out;
  ASSERT_TRUE(d.json()["plot"].is_string()) << d.out;
  std::ifstream png(d.json()["plot"].get<std::string>(), std::ios::binary);
  char sig[8]{};
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace
