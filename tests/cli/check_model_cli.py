#!/usr/bin/python3
"""ctest checks of `adcs_model` (./adcs model). Usage: check_model_cli.py BINARY CASE.

Each case runs the binary, parses its JSON (stdlib json) and asserts against a named
reference with an explicit tolerance; exit 0 = pass. References:
  * SGP4: python3-sgp4 2.15 values in model_cli_sgp4_expected.json (scripts/oracle_model_cli.py);
    1e-7 km / 2e-9 km/s per component, as tests/unit/sgp4.
  * IGRF: BGS IGRF-14 check value 2020.0, colat 15 deg, lon 90 deg, r 6700 km
    -> X 3734.07, Y 1294.17, Z 50833.13 nT (docs/IGRF.md), 0.02 nT per component.
  * Sun: unit norm; 2026 June solstice (2026-06-21T08:24Z, USNO) declination = obliquity
    23.436 deg within 0.02 deg; distance 1.0163 AU (aphelion season) within 0.001 AU.
  * Eclipse: a point 7000 km opposite the Sun is in umbra (fraction 0), towards it sunlit.
"""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
AAUSAT_L1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779"
AAUSAT_L2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983"
AU_KM = 149597870.7


class Fail(Exception):
    pass


def run(binary, *args):
    p = subprocess.run([binary, *args], capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def run_json(binary, *args):
    rc, out, err = run(binary, *args)
    if rc != 0:
        raise Fail("exit %d for %s: %s" % (rc, args, err.strip()))
    return json.loads(out)


def expect(cond, msg):
    if not cond:
        raise Fail(msg)


def expect_exit2(binary, args, must_contain):
    rc, out, err = run(binary, *args)
    expect(rc == 2, "expected exit 2, got %d (stderr: %s)" % (rc, err.strip()))
    expect(out == "", "nothing expected on stdout, got %r" % out)
    for s in must_contain:
        expect(s in err, "stderr %r does not name %r" % (err.strip(), s))
    print("ok: exit 2, stderr: %s" % err.strip())


def with_checksum(line68):
    s = sum(int(c) if c.isdigit() else (1 if c == "-" else 0) for c in line68)
    return line68 + str(s % 10)


def case_sgp4(binary):
    with open(os.path.join(HERE, "model_cli_sgp4_expected.json")) as f:
        ref = json.load(f)
    worst_r = worst_v = 0.0
    for c in ref["cases"]:
        ts = ",".join(repr(r["tsince_min"]) for r in c["results"])
        got = run_json(binary, "sgp4", "--line1", c["line1"], "--line2", c["line2"],
                       "--tsince=" + ts)["results"]
        expect(len(got) == len(c["results"]), "%s: %d results" % (c["name"], len(got)))
        for g, e in zip(got, c["results"]):
            expect(g["tsince_min"] == e["tsince_min"], "%s: tsince %r" % (c["name"], g))
            expect(g["error"] == e["error"], "%s t=%g: error %d, python3-sgp4 %d"
                   % (c["name"], e["tsince_min"], g["error"], e["error"]))
            if e["r_km"] is None:
                expect(g["r_km"] is None and g["v_km_s"] is None,
                       "%s t=%g: r/v must be null for error %d" % (c["name"], e["tsince_min"], e["error"]))
                continue
            dr = max(abs(a - b) for a, b in zip(g["r_km"], e["r_km"]))
            dv = max(abs(a - b) for a, b in zip(g["v_km_s"], e["v_km_s"]))
            worst_r, worst_v = max(worst_r, dr), max(worst_v, dv)
            expect(dr <= 1e-7 and dv <= 2e-9, "%s t=%g: |dr| %.3g km |dv| %.3g km/s"
                   % (c["name"], e["tsince_min"], dr, dv))
    print("ok: sgp4 vs python3-sgp4: max |dr| %.3g km, max |dv| %.3g km/s" % (worst_r, worst_v))


def case_igrf_bgs(binary):
    b = run_json(binary, "igrf", "--year", "2020", "--colat-deg", "15", "--lon-deg", "90",
                 "--radius-km", "6700")
    ref = (3734.07, 1294.17, 50833.13)
    got = (b["x_nT"], b["y_nT"], b["z_nT"])
    d = max(abs(a - r) for a, r in zip(got, ref))
    print("igrf 2020 colat15 lon90 r6700: %s, max diff %.4f nT vs BGS" % (got, d))
    expect(d <= 0.02, "IGRF differs from the BGS check value by %.4f nT" % d)
    expect(b["frame"] == "geocentric_ned", "frame %s" % b["frame"])
    # Truncation and float: degree 10 float must differ from degree 13 but stay close.
    b10 = run_json(binary, "igrf", "--year", "2020", "--colat-deg", "15", "--lon-deg", "90",
                   "--radius-km", "6700", "--max-degree", "10", "--precision", "float")
    d10 = max(abs(b10[k] - b[k]) for k in ("x_nT", "y_nT", "z_nT"))
    print("degree 10 float vs degree 13 double: %.3f nT" % d10)
    expect(b10["max_degree"] == 10 and 0.01 < d10 < 200.0, "degree 10 differs by %.3f nT" % d10)
    # Geodetic input at the equator, 0 km: geodetic and geocentric coincide (r = a).
    g = run_json(binary, "igrf", "--year", "2020", "--lat-deg", "0", "--lon-deg", "90",
                 "--alt-km", "0")
    c = run_json(binary, "igrf", "--year", "2020", "--colat-deg", "90", "--lon-deg", "90",
                 "--radius-km", "6378.137")
    dg = max(abs(g[k] - c[k]) for k in ("x_nT", "y_nT", "z_nT"))
    expect(g["frame"] == "geodetic_ned" and dg < 1e-6, "geodetic vs geocentric at the equator %.3g" % dg)
    print("ok")


def sun(binary, utc):
    s = run_json(binary, "sun", "--utc", utc)
    expect(s["frame"] == "TEME", "frame %s" % s["frame"])
    return s


def case_sun(binary):
    s = sun(binary, "2026-06-21T08:24:00Z")
    v = s["sHat_N"]
    n = math.sqrt(sum(x * x for x in v))
    dec = math.degrees(math.asin(v[2] / n))
    print("sun 2026-06-21T08:24Z: sHat %s, |sHat| - 1 = %.2g, declination %.4f deg, %.6f AU"
          % (v, n - 1, dec, s["distance_km"] / AU_KM))
    expect(abs(n - 1) < 1e-12, "not a unit vector")
    expect(abs(dec - 23.436) < 0.02, "solstice declination %.4f deg" % dec)
    expect(abs(s["distance_km"] / AU_KM - 1.0163) < 0.001, "distance %.6f AU" % (s["distance_km"] / AU_KM))
    print("ok")


def case_eclipse(binary):
    utc = "2026-03-20T12:00:00Z"
    v = sun(binary, utc)["sHat_N"]
    behind = ",".join("%.9f" % (-7000.0 * x) for x in v)
    e = run_json(binary, "eclipse", "--utc", utc, "--r-km=" + behind)
    print("behind the Earth:", e)
    expect(e["umbra"] is True and e["illuminated_fraction"] == 0.0 and e["penumbra"] is False
           and e["cylindrical_shadow"] is True, "point behind the Earth not in umbra")
    front = ",".join("%.9f" % (7000.0 * x) for x in v)
    e = run_json(binary, "eclipse", "--utc", utc, "--r-km=" + front)
    print("towards the Sun:", e)
    expect(e["umbra"] is False and e["illuminated_fraction"] == 1.0 and e["state"] == "sunlit"
           and e["cylindrical_shadow"] is False, "point towards the Sun not sunlit")
    expect_exit2(binary, ["eclipse", "--utc", utc, "--r-km", "1000,0,0"], ["outside the Earth"])
    expect_exit2(binary, ["eclipse", "--utc", utc, "--r-km", "7000,0"], ["three"])
    print("ok")


def case_bad_tle(binary):
    # B* field 'X9418-4' is not sMMMMMsE; checksum recomputed so the field check is what fails.
    l1 = with_checksum(AAUSAT_L1[:53] + "X9418-4" + AAUSAT_L1[60:68])
    expect(len(l1) == 69, "test TLE length")
    expect_exit2(binary, ["sgp4", "--line1", l1, "--line2", AAUSAT_L2, "--tsince", "0"],
                 ["line1.bstar"])
    bad_n = with_checksum(AAUSAT_L2[:52] + "24.81792083" + AAUSAT_L2[63:68])
    expect_exit2(binary, ["sgp4", "--line1", AAUSAT_L1, "--line2", bad_n, "--tsince", "0"],
                 ["line2.mean_motion"])
    expect_exit2(binary, ["sgp4", "--line1", AAUSAT_L1[:-1] + "0", "--line2", AAUSAT_L2,
                          "--tsince", "0"], ["line1.checksum"])


def case_unknown_option(binary):
    expect_exit2(binary, ["sun", "--utc", "2026-03-20T12:00:00Z", "--frobnicate"], ["--frobnicate"])
    expect_exit2(binary, ["moon"], ["moon"])
    expect_exit2(binary, [], ["subcommand"])


def case_year_range(binary):
    base = ["--colat-deg", "15", "--lon-deg", "90", "--radius-km", "6700"]
    expect_exit2(binary, ["igrf", "--year", "2031"] + base, ["--year", "out of range"])
    expect_exit2(binary, ["igrf", "--year", "1899.5"] + base, ["--year", "out of range"])
    expect_exit2(binary, ["sun", "--utc", "2031-01-01T00:00:00Z"], ["--utc", "out of range"])
    expect_exit2(binary, ["igrf", "--year", "2020", "--max-degree", "14"] + base, ["--max-degree"])


def case_bad_number(binary):
    base = ["--colat-deg", "15", "--lon-deg", "90"]
    expect_exit2(binary, ["igrf", "--year", "2020", "--radius-km", "67x0"] + base, ["--radius-km"])
    expect_exit2(binary, ["igrf", "--year", "nan", "--radius-km", "6700"] + base, ["--year"])
    expect_exit2(binary, ["sgp4", "--line1", AAUSAT_L1, "--line2", AAUSAT_L2, "--tsince", "1,zz"],
                 ["--tsince"])
    expect_exit2(binary, ["sun", "--utc", "2026-03-20 12:00:00"], ["--utc"])


def case_help(binary):
    rc, out, _ = run(binary, "--help")
    expect(rc == 0 and "Exit status" in out and "JSON" in out, "--help: rc %d" % rc)
    for sub in ("sgp4", "igrf", "sun", "eclipse"):
        rc, out, _ = run(binary, sub, "--help")
        expect(rc == 0 and "Output:" in out, "%s --help: rc %d" % (sub, rc))
    print("ok")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[2] not in CASES:
        sys.exit("usage: check_model_cli.py BINARY {%s}" % "|".join(sorted(CASES)))
    try:
        CASES[sys.argv[2]](sys.argv[1])
    except Fail as ex:
        print("FAIL:", ex)
        sys.exit(1)
