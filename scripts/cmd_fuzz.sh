# shellcheck shell=bash
# ./adcs fuzz [--runs N | --seconds S] [HARNESS...] — libFuzzer harnesses of tests/fuzz/
# (CFP reassembly, CSP headers, decoders) under ASan+UBSan, 1e7 executions each by default.
# Harnesses: cfp_reassembly csp_header decoders. Details: scripts/fuzz.sh --help.
adcs_fuzz() {
  "$ROOT/scripts/fuzz.sh" "$@"
}
