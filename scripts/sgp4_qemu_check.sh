#!/usr/bin/env bash
# SGP4 on the ADCS2 board (QEMU mps2-an386) must agree with the host build to <= 1e-6 km.
# Usage: sgp4_qemu_check.sh SGP4_CHECK_ELF HOST_BINARY
# Both run tests/target/models/sgp4_cases.cpp (AAUSAT-II + the 9 near-Earth TLEs of Vallado's
# verification set, 11 points each) and print r in 1e-10 km, v in 1e-13 km/s and the double
# bits. Lines are compared in order: catalogue, step, tsince and SGP4 error code exactly,
# r and v numerically. Prints the VERIFY row for ./adcs verify (tests/support/verify.hpp).
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/lib.sh"
elf=$1 host=$2
[ -x "$host" ] || { echo "FAIL: no host binary $host"; exit 1; }
[ -f "$elf" ] || { echo "FAIL: no board image $elf (./adcs build adcs2)"; exit 1; }

target_out=$(adcs_qemu adcs2 "$elf" "") ; trc=$?
host_out=$("$host") ; hrc=$?
[ "$trc" = 0 ] || { echo "$target_out"; echo "FAIL: board image exit status $trc"; exit 1; }
[ "$hrc" = 0 ] || { echo "$host_out"; echo "FAIL: host binary exit status $hrc"; exit 1; }
grep -q '^SGP4_DONE' <<<"$target_out" || { echo "$target_out"; echo "FAIL: board image did not finish"; exit 1; }

# The differences are taken from the exact double bits (fields 12..17), decoded in awk:
# (2^52 + mantissa) * 2^(exponent - 1075) is exact in awk's double arithmetic.
paste -d'|' <(grep '^SGP4 ' <<<"$host_out") <(grep '^SGP4 ' <<<"$target_out") | awk -F'|' '
  function hexval(s, i, v) { v = 0; for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1; return v }
  function hex2dbl(s, hi, e, m, sg) {
    hi = hexval(substr(s, 1, 3)); sg = hi >= 2048 ? -1 : 1; e = hi % 2048
    m = hexval(substr(s, 4, 13))
    if (e == 0) return sg * m * 2 ^ (-1074)
    return sg * (4503599627370496 + m) * 2 ^ (e - 1075)
  }
  { n++
    nh = split($1, h, " "); nt = split($2, t, " ")
    if (nh != nt) { printf "FAIL: line %d differs in shape:\n  host  %s\n  board %s\n", n, $1, $2; bad++; next }
    for (i = 1; i <= 5 && i <= nh; i++) if (h[i] != t[i]) {
      printf "FAIL: line %d field %d: host %s board %s\n", n, i, h[i], t[i]; bad++; next }
    if (h[3] == "init") { next }
    same = 1
    for (i = 6; i <= 11; i++) {  # the scaled integers must agree to within 1e-6 km too
      d = h[i] - t[i]; if (d < 0) d = -d
      if (d * (i <= 8 ? 1e-10 : 1e-13) > 1e-6) { printf "FAIL: line %d field %d: host %s board %s\n", n, i, h[i], t[i]; bad++ }
    }
    for (i = 12; i <= 14; i++) { d = hex2dbl(h[i]) - hex2dbl(t[i]); if (d < 0) d = -d; if (d > dr) dr = d }
    for (i = 15; i <= 17; i++) { d = hex2dbl(h[i]) - hex2dbl(t[i]); if (d < 0) d = -d; if (d > dv) dv = d }
    for (i = 12; i <= 14; i++) { d = hex2dbl(h[i]) - h[i - 6] * 1e-10; if (d < 0) d = -d; if (d > 1e-10) { printf "FAIL: line %d: hex %s does not decode to %s\n", n, h[i], h[i - 6]; bad++ } }
    for (i = 12; i <= 17; i++) if (h[i] != t[i]) same = 0
    if (same) ident++
  }
  END {
    printf "compared %d points: max |dr| %.3g km, max |dv| %.3g km/s, %d bit-identical\n", n, dr, dv, ident
    pass = (bad == 0 && n >= 100 && dr <= 1e-6)
    printf "VERIFY|B.sgp4.qemu_vs_host_km|%.3g km|<= 1e-6 km|%s|full\n", dr, pass ? "PASS" : "FAIL"
    exit pass ? 0 : 1
  }'
rc=$?
nh=$(grep -c '^SGP4 ' <<<"$host_out"); nt=$(grep -c '^SGP4 ' <<<"$target_out")
[ "$nh" = "$nt" ] || { echo "FAIL: host printed $nh lines, board $nt"; exit 1; }
exit $rc
