# demo_ground_session: a short ground session over the udp loopback bus (issues E, F), called
# at the end of ./adcs demo: the simulator runs host_sim/scenarios/pointing_nadir.toml (ADCS2
# app with physics: AAUSAT3-like spacecraft, estimator, bench start in DETUMBLE) at 20x real
# time with its board on the bus (./adcs sim --bus), and the ground tool pings it, changes the
# mode (STANDBY, back to DETUMBLE), sets a parameter, takes a 2 s SAMPLE capture and downloads
# it and the ring log with plots (out/demo/dump/). Needs the host-release build (builds it).
# Output also goes to out/demo/ground-session.txt.
demo_ground_session() {
  adcs_build host-release
  local sim="$ROOT/build/host-release/host_sim/app/adcs_sim"
  local ground="$ROOT/build/host-release/ground/adcs_ground"
  local bus="udp:${ADCS_DEMO_BUS_PORT:-27400}"
  local out="$ROOT/out/demo/ground-session.txt"
  mkdir -p "$(dirname "$out")"
  step "ground session on $bus: simulated adcs2 (pointing_nadir.toml, 20x), ping, ident, STANDBY, DETUMBLE, set, SAMPLE, dump, stop"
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
    "$ground" --bus "$bus" watch --count 1 adcs2 | tail -n +2
    # POINTING (issue H): the end of the session would be `send adcs2 POINT_REF 3` + `send adcs2
    # POINTING` + a SAMPLE dump once pointing_nadir.toml acquires nadir with the estimator in
    # the loop (not yet: docs/POINTING.md); left out until then.
  } 2>&1 | tee "$out" || rc=1
  kill -TERM "$npid" 2>/dev/null
  wait "$npid" 2>/dev/null  # the simulator ends by the signal (its summary is not needed)
  tail -2 "$out.node" | tee -a "$out"
  rm -f "$out.node"
  return $rc
}
