# In-VM test (tests/vcan/build_vm.sh): can-utils round trip on vcan0. candump waits for one
# frame; cansend repeats until candump has it (candump needs a moment to bind), at most 50x.
echo "== cansend/candump round trip on vcan0"
candump -n 1 -T 10000 vcan0 >/tmp/dump.txt 2>&1 &
pid=$!
i=0
while kill -0 "$pid" 2>/dev/null && [ "$i" -lt 50 ]; do
  cansend vcan0 1ABCDE12#DEADBEEF
  sleep 0.1
  i=$((i + 1))
done
wait "$pid"
cat /tmp/dump.txt
grep -q '1ABCDE12 *\[4\] *DE AD BE EF' /tmp/dump.txt || { echo "round trip: no frame"; exit 1; }
echo "round trip: ok after $i send(s)"
