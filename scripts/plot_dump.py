#!/usr/bin/python3
"""Plot a node log download (./adcs ground dump NODE [log|sample] --out DIR).

usage: /usr/bin/python3 scripts/plot_dump.py CSV PNG

CSV columns (ground/verbs_log.cpp, one row per sample): seq, sample, uptime_s, unix_s, mode,
mode_name, faults, rate_valid, time_valid, est_valid, mag0_valid, mag0_x..z, mag1_valid,
mag1_x..z [LSB], q_w..q_z, omega_x..z_dps, dipole_x..z_Am2.
Five panels against uptime: raw field of both magnetometer units, estimated rates,
quaternion (where the estimate is valid), dipole command, mode (step) with fault bits.
Exit 0 ok, 2 bad input, 3 matplotlib missing (Debian: python3-matplotlib).
"""
import csv
import sys


def series(t, rows, cols, valid_col=None):
    """(t, [column values]) of the rows where valid_col is 1 (all rows without one)."""
    keep = [(x, r) for x, r in zip(t, rows) if valid_col is None or r[valid_col] == "1"]
    return [x for x, _ in keep], [[float(r[c]) for _, r in keep] for c in cols]


def panel(ax, t, rows, cols, label, valid_col=None, fmt="-"):
    tx, ys = series(t, rows, cols, valid_col)
    for c, y in zip(cols, ys):
        ax.plot(tx, y, fmt, label=c, markersize=2)
    ax.set_ylabel(label)
    if tx:
        ax.legend(loc="upper left", fontsize=6, ncol=len(cols))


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
    if not rows or "mag0_x" not in rows[0]:
        print("plot_dump: no log rows in " + argv[1], file=sys.stderr)
        return 2
    t = [float(r["uptime_s"]) for r in rows]
    fig, ax = plt.subplots(6, 1, sharex=True, figsize=(9, 12))
    panel(ax[0], t, rows, ["mag0_x", "mag0_y", "mag0_z"], "unit 0 [LSB]", "mag0_valid", ".-")
    panel(ax[1], t, rows, ["mag1_x", "mag1_y", "mag1_z"], "unit 1 [LSB]", "mag1_valid", ".-")
    panel(ax[2], t, rows, ["omega_x_dps", "omega_y_dps", "omega_z_dps"], "omega_BN_B [deg/s]", "est_valid")
    panel(ax[3], t, rows, ["q_w", "q_x", "q_y", "q_z"], "q_BN", "est_valid")
    panel(ax[4], t, rows, ["dipole_x_Am2", "dipole_y_Am2", "dipole_z_Am2"], "dipole [A m^2]")
    names = {int(r["mode"]): r["mode_name"] for r in rows}
    ax[5].step(t, [int(r["mode"]) for r in rows], where="post", label="mode")
    ax[5].step(t, [int(r["faults"]) for r in rows], where="post", label="fault bits")
    ax[5].set_yticks(sorted(names))
    ax[5].set_yticklabels([names[k] for k in sorted(names)])
    ax[5].legend(loc="upper left", fontsize=6)
    ax[5].set_xlabel("uptime [s]")
    ax[0].set_title("%s: %d samples, seq %s..%s" % (
        argv[1].rsplit("/", 1)[-1], len(rows), rows[0]["seq"], rows[-1]["seq"]))
    fig.tight_layout()
    fig.savefig(argv[2], dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
