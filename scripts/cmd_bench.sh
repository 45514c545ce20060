# ./adcs bench — host ns/op (Google Benchmark, host-release) and deterministic target
# instruction counts (QEMU -icount shift=0, calibrated SysTick; see bench/target/).
adcs_bench() {
  adcs_build host-release adcs1 adcs2
  local out="$ROOT/out/bench"
  mkdir -p "$out"
  step "host (ns per call, Google Benchmark)"
  build/host-release/bench/adcs_bench_host --benchmark_min_time=0.05 | tee "$out/host.txt"
  local board
  for board in adcs1 adcs2; do
    step "target $board (instructions per call, deterministic)"
    adcs_qemu "$board" "build/$board/bench/target/bench_$board.elf" "" -icount shift=0 >"$out/$board.txt" \
      || { cat "$out/$board.txt"; die "benchmark image for $board failed"; }
    grep -q BENCH_DONE "$out/$board.txt" || { cat "$out/$board.txt"; die "benchmark image for $board did not finish"; }
    awk '/^BENCH_CALIBRATION/{printf "  (%.1f instructions per SysTick tick)\n", $3/1000}
         /^BENCH /{printf "  %-28s %12s instructions\n", $2, $3}' "$out/$board.txt"
  done
  echo
  echo "bench output: $out"
}
