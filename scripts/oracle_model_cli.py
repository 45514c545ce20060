#!/usr/bin/python3
"""Reference values for the `./adcs model sgp4` command-line test (tests/cli), run once and
checked in. Uses Debian's python3-sgp4 (Vallado's SGP4, WGS-72): the AAUSAT-II TLE of seed 001
(/work/shared/design/VERIFIED-RECIPES.md) and two cases of Vallado's verification set
(data/sgp4/SGP4-VER.TLE) that end in errors: 22312 (code 1, mean eccentricity, from 494.2 min;
python3-sgp4 returns NaN r/v there, the tool prints null) and 28872 (code 6, decayed, r/v still
given).
Usage:
    /usr/bin/python3 scripts/oracle_model_cli.py > tests/cli/model_cli_sgp4_expected.json
"""
import importlib.metadata
import json
import math

from sgp4.api import Satrec, WGS72

CASES = [
    ("aausat2",
     "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779",
     "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983",
     [-1440.0, -100.0, 0.0, 1.0, 45.0, 97.0, 360.0, 1440.0, 10080.0]),
    ("ver22312_error1",
     "1 22312U 93002D   06094.46235912  .99999999  81888-5  49949-3 0  3953",
     "2 22312  62.1486  77.4698 0308723 267.9229  88.7392 15.95744531 98783",
     [0.0, 474.2, 494.2, 500.0]),
    ("ver28872_decayed",
     "1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534",
     "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708",
     [0.0, 50.0, 55.0, 60.0]),
]


def vec(v):
    return None if any(math.isnan(x) for x in v) else list(v)


out = {"generator": "scripts/oracle_model_cli.py, python3-sgp4 %s, WGS72"
                    % importlib.metadata.version("sgp4"),
       "cases": []}
for name, l1, l2, ts in CASES:
    sat = Satrec.twoline2rv(l1, l2, WGS72)
    rows = []
    for t in ts:
        e, r, v = sat.sgp4_tsince(t)
        rows.append({"tsince_min": t, "error": e, "r_km": vec(r), "v_km_s": vec(v)})
    out["cases"].append({"name": name, "line1": l1, "line2": l2, "results": rows})
print(json.dumps(out, indent=1))
