# ./adcs ground [--bus BUS] [--csp-version 1|2] [--json] [--timeout S] VERB NODE [ARGS...]
# The ground tool (ground/adcs_ground): ping, ident, uptime, memfree, buf-free, ps, reboot,
# list, send, get, set, watch, dump, time-sync, tle-upload. Default bus udp:47000, CSP v2.
# Exit status: 0 ok, 1 timeout / NACK / bus failure, 2 usage error. `./adcs ground --help`.
adcs_ground() {
  local bin="$ROOT/build/host-release/ground/adcs_ground"
  # Build output would mix with the JSON on stdout: send it to stderr.
  adcs_build host-release >&2
  [ -x "$bin" ] || die "no $bin after the build" "run ./adcs build host-release and look for errors"
  exec "$bin" "$@"
}
