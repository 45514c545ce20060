# demo_ground_session: a short ground session over the udp loopback bus (issue E), called at
# the end of ./adcs demo: start an adcs2 node, ping, ident, uptime, a mode change, a parameter
# set, a 2 s SAMPLE capture, the ring-log and SAMPLE downloads with plots (out/demo/dump/), stop.
# Needs the host-release build (builds it). Output also goes to out/demo/ground-session.txt.
demo_ground_session() {
  adcs_build host-release
  local node="$ROOT/build/host-release/host_sim/node/adcs_node"
  local ground="$ROOT/build/host-release/ground/adcs_ground"
  local bus="udp:${ADCS_DEMO_BUS_PORT:-27400}"
  local out="$ROOT/out/demo/ground-session.txt"
  mkdir -p "$(dirname "$out")"
  step "ground session on $bus: adcs2 node, ping, ident, uptime, DETUMBLE, set, SAMPLE, dump, stop"
  local dump="$ROOT/out/demo/dump"
  rm -rf "$dump"
  # Telecommands are authenticated (docs/MODES.md "Key provisioning"): a fresh demo key,
  # provisioned into the node's (RAM) EEPROM at start, signs the ground's mutating commands.
  local key="$ROOT/out/demo/demo.key"
  rm -f "$key" "$key.seq"
  "$ground" keygen "$key" --id 1 >/dev/null || return 1
  "$node" --board adcs2 --bus "$bus" --provision-key "$key" >"$out.node" 2>&1 &
  local npid=$! i=0 rc=0
  while ! grep -q "adcs_node: ready" "$out.node" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
  {
    cat "$out.node"
    "$ground" --bus "$bus" ping --count 3 adcs2 &&
    "$ground" --bus "$bus" ident adcs2 &&
    "$ground" --bus "$bus" uptime adcs2 &&
    "$ground" --bus "$bus" --key "$key" send adcs2 DETUMBLE &&
    "$ground" --bus "$bus" --key "$key" set adcs2 test_gain 2.5 &&
    "$ground" --bus "$bus" get adcs2 test_gain &&
    "$ground" --bus "$bus" --key "$key" send adcs2 SAMPLE 2 &&
    sleep 2.2 &&
    "$ground" --bus "$bus" sample adcs2 --out "$dump" &&
    "$ground" --bus "$bus" dump adcs2 log --out "$dump" &&
    "$ground" --bus "$bus" watch --count 1 adcs2 | tail -n +2
  } 2>&1 | tee "$out" || rc=1
  kill -TERM "$npid" 2>/dev/null
  wait "$npid" || rc=1
  tail -1 "$out.node" | tee -a "$out"
  rm -f "$out.node"
  return $rc
}
