# ./adcs sim SCENARIO.toml [OPTIONS] — one simulator run (physics + firmware nodes in lockstep):
# log.csv, summary.json, plots and report.md in the output folder. Options: docs/SCENARIOS.md
# or `./adcs sim --help`. Builds host-release, then runs host_sim/app/adcs_sim.
adcs_sim() {
  local bin="$ROOT/build/host-release/host_sim/app/adcs_sim"
  # build output would mix with --json on stdout: send it to stderr
  adcs_build host-release >&2
  [ -x "$bin" ] || die "no $bin after the build" "run ./adcs build host-release and look for errors"
  [ $# -gt 0 ] || die "usage: ./adcs sim SCENARIO.toml [--set k=v] [--seed N] [--duration S] [--out DIR] [--json] [--realtime [F]]" \
    "scenarios: $(ls "$ROOT"/host_sim/scenarios/*.toml | xargs -n1 basename | tr '\n' ' ')"
  "$bin" "$@"
}
