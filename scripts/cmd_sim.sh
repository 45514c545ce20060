# ./adcs sim SCENARIO.toml [OPTIONS] — one simulator run (physics + firmware nodes in lockstep):
# log.csv, summary.json, plots and report.md in the output folder. Options: docs/SCENARIOS.md
# or `./adcs sim --help`. Builds the adcs_sim target of host-release, then runs it.
# adcs_build_sim_target TARGET: configure host-release once, build only TARGET (and its deps).
adcs_build_sim_target() {
  if [ ! -f "$ROOT/build/host-release/build.ninja" ]; then
    cmake --preset host-release >&2 || die "configure of host-release failed"
  fi
  cmake --build "$ROOT/build/host-release" --target "$1" -j "$JOBS" >&2 || die "build of $1 failed"
}

adcs_sim() {
  local bin="$ROOT/build/host-release/host_sim/app/adcs_sim"
  # build output would mix with --json on stdout: send it to stderr
  adcs_build_sim_target adcs_sim
  [ -x "$bin" ] || die "no $bin after the build" "run ./adcs build host-release and look for errors"
  [ $# -gt 0 ] || die "usage: ./adcs sim SCENARIO.toml [--set k=v] [--seed N] [--duration S] [--out DIR] [--json] [--realtime [F]]" \
    "scenarios: $(ls "$ROOT"/host_sim/scenarios/*.toml | xargs -n1 basename | tr '\n' ' ')"
  "$bin" "$@"
}
