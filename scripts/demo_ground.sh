# demo_ground_session: a short ground session over the udp loopback bus (issues E, F), called
# at the end of ./adcs demo: the simulator runs host_sim/scenarios/pointing_nadir.toml (ADCS2
# app with physics: AAUSAT3-like spacecraft, estimator, bench start in DETUMBLE) at 20x real
# time with its board on the bus (./adcs sim --bus), and the ground tool pings it, changes the
# mode (STANDBY, back to DETUMBLE), sets a parameter, takes a 2 s SAMPLE capture and downloads
# it and the ring log with plots (out/demo/dump/), and commands POINTING nadir. Needs the host-release build (builds it).
# Output also goes to out/demo/ground-session.txt.
# The session ends in POINTING with the nadir reference (issue H): POINT_REF 3, then POINTING,
# re-sent once a second while the DETUMBLE -> POINTING guard refuses it (rate above omega_hys1),
# until the housekeeping shows the mode. Acquisition takes about 3.4 orbits (docs/POINTING.md),
# longer than the demo: the satellite is left pointing, not yet on target.
demo_point_nadir() {
  local ground=$1 bus=$2 key=$3 i
  "$ground" --bus "$bus" --key "$key" send adcs2 POINT_REF 3 || return 1
  for i in $(seq 1 60); do
    "$ground" --bus "$bus" --key "$key" send adcs2 POINTING 2>&1 | tail -1
    if "$ground" --bus "$bus" watch --count 1 adcs2 | grep -q "(POINTING)"; then
      "$ground" --bus "$bus" watch --count 1 adcs2 | tail -n +2
      return 0
    fi
    sleep 1
  done
  echo "demo: adcs2 did not enter POINTING within 60 tries"
  return 1
}

demo_ground_session() {
  adcs_build host-release
  local sim="$ROOT/build/host-release/host_sim/app/adcs_sim"
  local ground="$ROOT/build/host-release/ground/adcs_ground"
  local bus="udp:${ADCS_DEMO_BUS_PORT:-27400}"
  local out="$ROOT/out/demo/ground-session.txt"
  mkdir -p "$(dirname "$out")"
  step "ground session on $bus: simulated adcs2 (pointing_nadir.toml, 20x), ping, ident, STANDBY, DETUMBLE, set, SAMPLE, dump, POINTING nadir, stop"
  local dump="$ROOT/out/demo/dump"
  rm -rf "$dump"
  # Telecommands are authenticated (docs/MODES.md "Key provisioning"): a fresh demo key,
  # provisioned into the simulated board's EEPROM at start, signs the ground's mutating commands.
  local key="$ROOT/out/demo/demo.key"
  rm -f "$key" "$key.seq"
  "$ground" keygen "$key" --id 1 >/dev/null || return 1
  "$sim" "$ROOT/host_sim/scenarios/pointing_nadir.toml" --bus "$bus" --key "$key" --realtime 20 \
    --out "$ROOT/out/demo/bus-sim" --no-log --no-plots --quiet >"$out.node" 2>&1 &
  local npid=$! i=0 rc=0
  while ! grep -q "adcs_sim: ready" "$out.node" 2>/dev/null && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
  {
    cat "$out.node"
    "$ground" --bus "$bus" ping --count 3 adcs2 &&
    "$ground" --bus "$bus" ident adcs2 &&
    "$ground" --bus "$bus" uptime adcs2 &&
    "$ground" --bus "$bus" watch --count 1 adcs2 | tail -n +2 &&
    "$ground" --bus "$bus" --key "$key" send adcs2 STANDBY &&
    "$ground" --bus "$bus" --key "$key" send adcs2 DETUMBLE &&
    "$ground" --bus "$bus" --key "$key" set adcs2 test_gain 2.5 &&
    "$ground" --bus "$bus" get adcs2 test_gain &&
    "$ground" --bus "$bus" --key "$key" send adcs2 SAMPLE 2 &&
    sleep 2.2 &&
    "$ground" --bus "$bus" sample adcs2 --out "$dump" &&
    "$ground" --bus "$bus" dump adcs2 log --out "$dump" &&
    demo_point_nadir "$ground" "$bus" "$key"
  } 2>&1 | tee "$out" || rc=1
  kill -TERM "$npid" 2>/dev/null
  wait "$npid" 2>/dev/null  # the simulator ends by the signal (its summary is not needed)
  tail -2 "$out.node" | tee -a "$out"
  rm -f "$out.node"
  return $rc
}
