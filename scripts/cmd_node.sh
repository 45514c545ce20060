# ./adcs node --board adcs1|adcs2 [--bus BUS] [--csp-version 1|2] [--address N] [--on-reboot exit|restart]
# Runs the host build of a board application as a bare CSP node (no physics) on a CAN bus:
# the udp:PORT loopback bus (default udp:47000) or socketcan:IFACE. Stops cleanly on
# Ctrl-C / SIGTERM. Talk to it with ./adcs ground. Builds host-release first.
adcs_node() {
  local bin="$ROOT/build/host-release/host_sim/node/adcs_node"
  adcs_build host-release >&2
  [ -x "$bin" ] || die "no $bin after the build" "run ./adcs build host-release and look for errors"
  exec "$bin" "$@"
}
