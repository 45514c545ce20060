# ./adcs demo — the main job. Until the simulator exists (issue C) it boots both board
# images under QEMU: self-test, then a 3-second run of the scheduler skeleton.
adcs_demo() {
  adcs_build adcs1 adcs2
  local out="$ROOT/out/demo"
  mkdir -p "$out"
  local board rc=0
  for board in adcs1 adcs2; do
    step "$board under QEMU: self-test"
    adcs_qemu "$board" "build/$board/firmware/$board.elf" selftest | tee "$out/$board-selftest.txt" || rc=1
    step "$board under QEMU: 3 s of the 10 Hz / 1 Hz scheduler"
    adcs_qemu "$board" "build/$board/firmware/$board.elf" "run 3" | tee "$out/$board-run.txt" || rc=1
  done
  echo
  echo "demo output: $out"
  return $rc
}
