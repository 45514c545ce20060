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
  // Static storage, not the stack: the application object (about 1.4 KB on ADCS1 with the
  // detumble chain) would take most of ADCS1's 2 KB stack. board_main() runs once per boot.
  static hal::SysTickClock clock(cpu_hz);
  // Flight start (issue F): cold boot through DIAGNOSTICS and the §6.8 timer. No EEPROM on
  // the QEMU machines: the parameter store lives in RAM (nothing persists across runs).
  static App app(clock, ModeHardware{nullptr, nullptr, modes::ResetCause::PowerOn, StartMode::Boot});
  if (!ok(app.init())) {
    console.println("FATAL: application init failed");
    return 2;
  }
  const TimeUs stop_us = static_cast<TimeUs>(req.seconds) * 1000000U;
  for (;;) {
    const TimeUs now = clock.now_us();  // one read decides both: no slot runs at/after stop
    if (req.mode == BootMode::Run && now >= stop_us) {
      break;
    }
    app.poll_at(now);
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
