# ./adcs demo — the main job. First a short check of both board images under QEMU (self-test,
# then 3 s of the 10 Hz / 1 Hz scheduler), then the flagship simulator run
# host_sim/scenarios/demo.toml (physics + the ADCS1 firmware node in lockstep) into
# out/demo/sim with log.csv, summary.json, plots and report.md.
adcs_demo() {
  adcs_build adcs1 adcs2
  # shellcheck source=scripts/cmd_sim.sh
  source "$ROOT/scripts/cmd_sim.sh"
  adcs_build_sim_target adcs_sim
  local out="$ROOT/out/demo"
  mkdir -p "$out"
  local board rc=0
  for board in adcs1 adcs2; do
    step "$board under QEMU: self-test"
    adcs_qemu "$board" "build/$board/firmware/$board.elf" selftest | tee "$out/$board-selftest.txt" || rc=1
    step "$board under QEMU: 3 s of the 10 Hz / 1 Hz scheduler"
    adcs_qemu "$board" "build/$board/firmware/$board.elf" "run 3" | tee "$out/$board-run.txt" || rc=1
  done
  step "simulator: host_sim/scenarios/demo.toml (physics + firmware in lockstep)"
  build/host-release/host_sim/app/adcs_sim host_sim/scenarios/demo.toml --out "$out/sim" "$@" || rc=1
  step "ground session over the loopback bus (node + ground tool, scripts/demo_ground.sh)"
  demo_ground_session || rc=1
  echo
  echo "demo output: $out"
  if [ -f "$out/sim/report.md" ]; then
    echo "simulation report: $out/sim/report.md"
  fi
  return $rc
}

# shellcheck source=scripts/demo_ground.sh
source "$ROOT/scripts/demo_ground.sh"
