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

# Simulator speed (issue C): simulated seconds per wall second, physics + one firmware node.
# Appended to adcs_bench: the function above runs first, then this section.
eval "adcs_bench_core() $(declare -f adcs_bench | tail -n +2)"
adcs_bench() { adcs_bench_core "$@"; adcs_bench_sim; }
adcs_bench_sim() {
  step "simulator (simulated seconds per wall second, uncontrolled.toml, 1 orbit, ADCS1 node)"
  build/host-release/host_sim/app/adcs_sim host_sim/scenarios/uncontrolled.toml --duration 5840 \
    --out "$ROOT/out/bench/sim" --no-plots --quiet --json >"$ROOT/out/bench/sim.json" \
    || die "simulator benchmark failed"
  sed -n 's/^  "speed_factor": \(.*\),$/  speed factor: \1 simulated s per wall s/p' "$ROOT/out/bench/sim.json"
}
