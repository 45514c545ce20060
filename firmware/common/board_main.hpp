// main() of the QEMU board images, shared by ADCS1 and ADCS2: boot-mode dispatch, the
// self-test entry and the timed run. App is Adcs1App or Adcs2App; run_selftests is the
// board's list of self-tests (ADCS1 runs the integer/fixed checks only).
#pragma once
#include "firmware/common/qemu_boot.hpp"
#include "firmware/common/selftest.hpp"
#include "hal/console.hpp"
#include "hal/cortexm/semihosting.hpp"
#include "hal/cortexm/systick.hpp"

namespace adcs::fw {

template <class App>
int board_main(const char* board, std::uint32_t cpu_hz, void (*run_selftests)(SelfTest&),
               hal::Console& console) {
  char cmdline[128] = {};
  const BootRequest req =
      hal::semihost::command_line(cmdline, sizeof cmdline) ? parse_boot_request(cmdline) : BootRequest{};
  hal::systick_start();
  if (req.mode == BootMode::SelfTest) {
    SelfTest t(console);
    run_selftests(t);
    return t.finish(board) == 0 ? 0 : 1;
  }
  hal::SysTickClock clock(cpu_hz);
  App app(clock);
  if (!ok(app.init())) {
    console.println("FATAL: application init failed");
    return 2;
  }
  const TimeUs stop_us = static_cast<TimeUs>(req.seconds) * 1000000U;
  for (;;) {
    app.poll();
    if (req.mode == BootMode::Run && clock.now_us() >= stop_us) {
      break;
    }
  }
  console.print(board);
  console.print(" run: control_cycles=");
  console.print_uint(app.counters().control_cycles);
  console.print(" slow_cycles=");
  console.print_uint(app.counters().slow_cycles);
  console.print(" watchdog_kicks=");
  console.print_uint(app.counters().watchdog_kicks);
  console.print("\n");
  return 0;
}

}  // namespace adcs::fw
