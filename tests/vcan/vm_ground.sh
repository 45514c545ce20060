# In-VM test (tests/vcan/build_vm.sh, binaries adcs_node adcs_ground cfp_check cangen):
# for CSP v1 and v2 on socketcan:vcan0: node + ground ping/ident/uptime, the candump
# capture decodes as valid CFP between adcs2 (5) and ground (10) on ports 0/1/6 (cfp_check),
# then malformed frames and a cangen flood aimed at the node, after which it still answers
# a ping; finally SIGTERM must stop the node with status 0.
fail() { echo "vm_ground: FAIL $*"; [ -n "${npid:-}" ] && kill "$npid" 2>/dev/null; exit 1; }

wait_ready() { # log
  i=0
  while [ "$i" -lt 200 ]; do
    grep -q "adcs_node: ready" "$1" 2>/dev/null && return 0
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}

for v in 1 2; do
  echo "== CSP v$v on vcan0"
  G="adcs_ground --bus socketcan:vcan0 --csp-version $v --json --timeout 5"
  candump -L vcan0 >/tmp/cap$v.log 2>&1 &
  cpid=$!
  adcs_node --board adcs2 --bus socketcan:vcan0 --csp-version "$v" >/tmp/node$v.log 2>&1 &
  npid=$!
  wait_ready /tmp/node$v.log || { cat /tmp/node$v.log; fail "v$v: node not ready"; }
  cat /tmp/node$v.log
  out=$($G ping adcs2) || fail "v$v ping: $out"
  echo "ping: $out"
  echo "$out" | grep -q '"rtt_ms":' || fail "v$v ping: no rtt_ms"
  out=$($G ident adcs2) || fail "v$v ident: $out"
  echo "ident: $out"
  echo "$out" | grep -q '"dictionary_match":true' || fail "v$v ident: dictionary hash mismatch"
  echo "$out" | grep -q '"firmware_version":"' || fail "v$v ident: no firmware version"
  out=$($G uptime adcs2) || fail "v$v uptime: $out"
  echo "uptime: $out"
  echo "$out" | grep -q '"uptime_s":' || fail "v$v uptime"
  sleep 0.2
  kill "$cpid"
  wait "$cpid" 2>/dev/null
  echo "capture: $(wc -l </tmp/cap$v.log) frames"
  cat /tmp/cap$v.log
  # 3 requests + 3 replies, all between 5 and 10 on the CMP (0), ping (1), uptime (6) ports.
  cfp_check "$v" 6 5 10 0,1,6 </tmp/cap$v.log || fail "v$v: capture is not valid CFP"

  echo "== v$v: malformed frames and flood aimed at the node"
  if [ "$v" = 1 ]; then
    # CFP v1 src 10 -> dst 5: BEGIN with length 0xFFFF, orphan MORE, BEGIN with DLC 2, std frame
    cansend vcan0 0A280C01#94500A01FFFF0000
    cansend vcan0 0A2C0402#0102030405060708
    cansend vcan0 0A280003#9450
    begin=0A280C01
  else
    # CFP2 prio 2 dst 5 sender 10: BEGIN+END with 2 bytes, fragment without BEGIN, BEGIN, gap
    cansend vcan0 1000A503#0102
    cansend vcan0 1000A508#0102030405060708
    cansend vcan0 1000A502#0102030405060708
    cansend vcan0 1000A50D#01020304
    begin=1000A502
  fi
  cansend vcan0 123#DEADBEEF
  cansend vcan0 123#R
  cangen vcan0 -e -g 0 -i -n 3000 -I "$begin" -L r -D r
  cangen vcan0 -e -g 0 -i -n 3000 -I r -L r -D r
  sleep 1.5  # reassembly slots free themselves after 1 s
  out=$($G ping adcs2) || fail "v$v ping after flood: $out"
  echo "ping after flood: $out"
  out=$($G ping --size 200 adcs2) || fail "v$v 200-byte ping after flood: $out"
  echo "ping 200 B after flood: $out"
  kill -TERM "$npid"
  wait "$npid"
  rc=$?
  cat /tmp/node$v.log
  [ "$rc" -eq 0 ] || fail "v$v: node exit status $rc after SIGTERM"
  npid=
done
echo "vm_ground: all checks passed"
