// Host runs of the firmware skeleton: the board self-tests (same code as on QEMU), the
// scheduler's release/overrun arithmetic, the boot-mode parser and the watchdog policy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "firmware/common/qemu_boot.hpp"
#include "firmware/common/scheduler.hpp"
#include "firmware/common/selftest.hpp"

namespace {

class CaptureConsole final : public adcs::hal::Console {
 public:
  void write(const char* text) override { text_ += text; }
  std::string text_;
};

class FakeClock final : public adcs::hal::Clock {
 public:
  adcs::TimeUs now_us() override { return t_us; }
  adcs::TimeUs t_us = 0;
};

}  // namespace

TEST(BoardSelfTest, AllCoreChecksPassOnHost) {
  CaptureConsole out;
  adcs::fw::SelfTest t(out);
  adcs::fw::selftest_fixed_point(t);
  adcs::fw::selftest_containers(t);
  adcs::fw::selftest_scheduler(t);
  adcs::fw::selftest_quaternion(t);
  EXPECT_EQ(t.finish("host"), 0U) << out.text_;
  EXPECT_EQ(t.checks(), 34U);  // the ADCS2 image reports the same count under QEMU
  EXPECT_NE(out.text_.find("SELFTEST host PASS checks=34 failures=0"), std::string::npos);
}

TEST(BoardSelfTest, FailureIsReportedAndCounted) {
  CaptureConsole out;
  adcs::fw::SelfTest t(out);
  t.check(false, "deliberate");
  EXPECT_EQ(t.finish("host"), 1U);
  EXPECT_NE(out.text_.find("FAIL deliberate"), std::string::npos);
  EXPECT_NE(out.text_.find("SELFTEST host FAIL"), std::string::npos);
}

TEST(Scheduler, RejectsBadSlotsAndFullTable) {
  adcs::fw::Scheduler<1> s;
  auto fn = [](void*, adcs::TimeUs) {};
  EXPECT_EQ(s.add("zero", 0, 0, fn, nullptr), adcs::Status::InvalidArgument);
  EXPECT_EQ(s.add("a", 10, 0, fn, nullptr), adcs::Status::Ok);
  EXPECT_EQ(s.add("b", 10, 0, fn, nullptr), adcs::Status::NoResource);
  EXPECT_EQ(s.next_release_us(), 0U);
}

TEST(BootMode, ParsesQemuCommandLine) {
  using adcs::fw::BootMode;
  EXPECT_EQ(adcs::fw::parse_boot_request("build/adcs1/firmware/adcs1.elf selftest").mode, BootMode::SelfTest);
  const auto run = adcs::fw::parse_boot_request("x.elf run 25");
  EXPECT_EQ(run.mode, BootMode::Run);
  EXPECT_EQ(run.seconds, 25U);
  EXPECT_EQ(adcs::fw::parse_boot_request("x.elf").mode, BootMode::Flight);
  EXPECT_EQ(adcs::fw::parse_boot_request("").mode, BootMode::Flight);
}

template <class App>
void run_app_for(App& app, FakeClock& clock, adcs::TimeUs duration_us) {
  for (; clock.t_us < duration_us; clock.t_us += 1000) {
    app.poll();
  }
}

// TEST mode on ADCS1 (Table 3.11 controller Manual, Table H.2 test_sequence): the chain
// commands step i's dipole frac/127 of m_max = 250 * 0.075^2 m^2 * 15.78 mA = 22190.6 uA m^2
// (BdotConfig::designed, Table 3.8) for exactly its duration at 10 Hz, then nothing.
TEST(BoardApp, Adcs1TestModeDrivesTheStoredSequenceThenCoilsOff) {
  FakeClock clock;
  adcs::fw::Adcs1App a1(clock);
  ASSERT_EQ(a1.init(), adcs::Status::Ok);
  adcs::modes::TestSequence q{};
  q.steps[0] = {{127, 0, -64}, 2};
  q.steps[1] = {{0, 50, 0}, 1};
  std::uint8_t b[adcs::modes::kTestSeqSize];
  adcs::modes::encode(q, b);
  ASSERT_EQ(a1.modes().store().write(adcs::modes::kRecTestSeq, b, sizeof b), adcs::Status::Ok);
  run_app_for(a1, clock, 1050000);
  ASSERT_TRUE(a1.modes().request(clock.t_us, adcs::modes::Mode::Standby).accepted);
  ASSERT_TRUE(a1.modes().request(clock.t_us, adcs::modes::Mode::Test).accepted);
  constexpr double kMmax_uAm2 = 250.0 * 0.075 * 0.075 * 0.01578 * 1e6;
  const double want[2][3] = {{kMmax_uAm2, 0.0, -64.0 / 127.0 * kMmax_uAm2}, {0.0, 50.0 / 127.0 * kMmax_uAm2, 0.0}};
  int periods[3] = {0, 0, 0};  // step 0, step 1, off
  for (int k = 0; k < 50; ++k) {
    run_app_for(a1, clock, 1050000 + (k + 1) * 100000);  // one control slot
    const auto& tm = a1.telemetry();
    const int s = k < 20 ? 0 : (k < 30 ? 1 : 2);
    if (s < 2) {
      bool match = a1.detumble().enabled() && tm.m_valid;
      for (int i = 0; i < 3; ++i) match = match && std::abs(tm.m_B_uAm2[i] - want[s][i]) <= 2.0;  // Q24 rounding
      periods[s] += match ? 1 : 0;
    } else {
      periods[2] += a1.detumble().enabled() ? 0 : 1;
    }
  }
  EXPECT_EQ(periods[0], 20);
  EXPECT_EQ(periods[1], 10);
  EXPECT_EQ(periods[2], 20);
  EXPECT_EQ(a1.modes().mode(), adcs::modes::Mode::Test);
}

TEST(BoardApp, TenHertzControlOneHertzSlowAndWatchdogKicks) {
  FakeClock clock;
  adcs::fw::Adcs1App a1(clock);
  ASSERT_EQ(a1.init(), adcs::Status::Ok);
  run_app_for(a1, clock, 10000000);  // 10 s
  EXPECT_EQ(a1.counters().control_cycles, 100U);
  EXPECT_EQ(a1.counters().slow_cycles, 10U);
  EXPECT_EQ(a1.counters().watchdog_kicks, 4U);  // checks at t = 2, 4, 6, 8 s
  EXPECT_EQ(a1.counters().watchdog_withheld, 0U);

  FakeClock clock2;
  adcs::fw::Adcs2App a2(clock2);
  ASSERT_EQ(a2.init(), adcs::Status::Ok);
  run_app_for(a2, clock2, 3000000);
  EXPECT_EQ(a2.counters().control_cycles, 30U);
  EXPECT_EQ(a2.counters().slow_cycles, 3U);
}
