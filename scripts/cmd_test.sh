# ./adcs test — every CI test, ending with ctest's summary.
adcs_test() {
  [ $# -eq 0 ] || die "test takes no arguments (got: $*)" "run './adcs test'"
  # gcc: the tested build (ASan+UBSan); both boards; clang: a second compiler for -Werror
  # over all flight libraries (host-only code is compiled by gcc alone, to keep CI short).
  adcs_build host-debug adcs1 adcs2
  adcs_build_target host-clang adcs_flight
  step "board images (flash/RAM against the budgets; over budget fails the link)"
  cat build/adcs1/firmware/adcs1.elf.size.txt build/adcs2/firmware/adcs2.elf.size.txt
  step "ctest: host unit tests under ASan+UBSan, QEMU self-tests, flight-rule checks, lint"
  ctest --test-dir build/host-debug --output-on-failure -j "$JOBS" --timeout 1800
}
