# ./adcs model — command-line access to the onboard environment models (SGP4, IGRF-14, Sun,
# eclipse), JSON on stdout. Builds host-release, then runs host_sim/cli/adcs_model.
# `./adcs model --help` lists the subcommands, output shapes and exit statuses.
adcs_model() {
  local bin="$ROOT/build/host-release/host_sim/cli/adcs_model"
  # Build output would mix with the JSON on stdout: send it to stderr.
  adcs_build host-release >&2
  [ -x "$bin" ] || die "no $bin after the build" "run ./adcs build host-release and look for errors"
  exec "$bin" "$@"
}
