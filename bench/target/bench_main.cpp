// Entry of the benchmark images (bench_adcs1.elf / bench_adcs2.elf). Run with
// qemu-system-arm -icount shift=0 (scripts/bench_target.sh does).
#include "bench/target/kernels.hpp"
#include "hal/cortexm/semihost_console.hpp"
#include "hal/cortexm/systick.hpp"

extern "C" int board_entry() {
  adcs::hal::SemihostConsole console;
  adcs::hal::systick_start();
  adcs::bench::TargetBench bench(console);
  bench.calibrate();
  adcs::bench::run_fixed_kernels(bench);
  adcs::bench::run_csp_kernels(bench);
  adcs::bench::run_bdot_kernels(bench);
#if defined(ADCS_BOARD_ADCS2)
  adcs::bench::run_quaternion_kernels(bench);
  adcs::bench::run_model_kernels(bench, console);
  adcs::bench::run_attitude_kernels(bench, console);
  adcs::bench::run_sun_rate_kernels(bench);
#endif
  console.print("BENCH_DONE\n");
  return 0;
}
