#!/usr/bin/python3
"""Plot a node log download (./adcs ground dump NODE [log|sample] --out DIR).

usage: /usr/bin/python3 scripts/plot_dump.py CSV PNG

CSV columns (ground/verbs_log.cpp): seq, uptime_s, unix_s, mode, mode_name, omega_dps,
rate_valid, time_valid, control_cycles, commands_accepted, boot_count.
Three panels against uptime: mode (step), |omega| (where valid), counters.
Exit 0 ok, 2 bad input, 3 matplotlib missing (Debian: python3-matplotlib).
"""
import csv
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_dump: matplotlib not available", file=sys.stderr)
        return 3
    with open(argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("plot_dump: no rows in " + argv[1], file=sys.stderr)
        return 2
    t = [float(r["uptime_s"]) for r in rows]
    names = {}
    for r in rows:
        names[int(r["mode"])] = r["mode_name"]
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
    ax[0].step(t, [int(r["mode"]) for r in rows], where="post")
    ax[0].set_yticks(sorted(names))
    ax[0].set_yticklabels([names[k] for k in sorted(names)])
    ax[0].set_ylabel("mode")
    valid = [(x, float(r["omega_dps"])) for x, r in zip(t, rows) if r["rate_valid"] == "1"]
    if valid:
        ax[1].plot([v[0] for v in valid], [v[1] for v in valid], ".-")
    ax[1].set_ylabel("|omega| [deg/s]")
    ax[2].plot(t, [int(r["control_cycles"]) for r in rows], label="control cycles")
    ax[2].plot(t, [int(r["commands_accepted"]) for r in rows], label="commands accepted")
    ax[2].set_ylabel("count")
    ax[2].set_xlabel("uptime [s]")
    ax[2].legend(loc="upper left")
    ax[0].set_title("%s: %d records, seq %s..%s, boot %s" % (
        argv[1].rsplit("/", 1)[-1], len(rows), rows[0]["seq"], rows[-1]["seq"], rows[-1]["boot_count"]))
    fig.tight_layout()
    fig.savefig(argv[2], dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
