# ./adcs verify — every acceptance item at full size, as a table: item | measured | target |
# result. Host items come from the unit/acceptance tests run with ADCS_VERIFY=1 (they print
# VERIFY| lines, see tests/support/verify.hpp); board items from the QEMU images.
adcs_verify() {
  [ $# -eq 0 ] || die "verify takes no arguments (got: $*)" "run './adcs verify'"
  adcs_build host-release adcs1 adcs2
  local out="$ROOT/out/verify"
  mkdir -p "$out"
  : >"$out/rows.txt"
  step "acceptance tests at full size (ADCS_VERIFY=1, host-release)"
  ADCS_VERIFY=1 ctest --test-dir build/host-release -j "$JOBS" -V --timeout 7200 >"$out/ctest.log" 2>&1
  local ctest_rc=$?
  grep -ho 'VERIFY|.*' "$out/ctest.log" | sort -u >>"$out/rows.txt" || true
  step "board items"
  verify_board_items >>"$out/rows.txt"
  step "fuzzing: 1e7 executions per harness (./adcs fuzz)"
  "$ROOT/scripts/fuzz.sh" >"$out/fuzz.log" 2>&1 || true
  grep -ho 'VERIFY|.*' "$out/fuzz.log" >>"$out/rows.txt" || echo "VERIFY|E.fuzz|see $out/fuzz.log|>= 1e7 execs, 0 crashes|FAIL|full" >>"$out/rows.txt"
  {
    echo "| item | measured | target | result | size |"
    echo "|---|---|---|---|---|"
    sed 's/^VERIFY|//; s/|/ | /g; s/^/| /; s/$/ |/' "$out/rows.txt"
  } >"$out/verify.md"
  cat "$out/verify.md"
  local fails
  fails=$(grep -c '|FAIL|' "$out/rows.txt" || true)
  echo
  echo "verify: $(wc -l <"$out/rows.txt") items, $fails failed; ctest exit $ctest_rc; table: $out/verify.md, log: $out/ctest.log"
  [ "$fails" = 0 ] && [ "$ctest_rc" = 0 ]
}

verify_board_items() {
  local board elf r
  for board in adcs1 adcs2; do
    elf="build/$board/firmware/$board.elf"
    if scripts/target_check.sh selftest "$board" "$elf" >/dev/null 2>&1; then r=PASS; else r=FAIL; fi
    echo "VERIFY|A.$board.selftest_qemu|$(adcs_qemu "$board" "$elf" selftest | grep -o 'checks=[0-9]* failures=[0-9]*')|all pass, exit 0|$r|full"
    read -r flash ram < <(awk '{print $5, $12}' "$elf.size.txt")
    local fb rb
    if [ "$board" = adcs1 ]; then fb=262144 rb=16384; else fb=524288 rb=131072; fi
    if [ "$flash" -le "$fb" ] && [ "$ram" -le "$rb" ]; then r=PASS; else r=FAIL; fi
    echo "VERIFY|A.$board.image_size|flash $flash B, RAM $ram B|<= $fb B / $rb B|$r|full"
  done
}
