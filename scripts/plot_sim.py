#!/usr/bin/python3
"""Plots of one simulator run and its report.md.

usage: plot_sim.py OUT_DIR
Reads OUT_DIR/log.csv and OUT_DIR/summary.json (columns: docs/SCENARIOS.md), writes
rates.png, attitude.png, mode.png, power.png (and pointing.png for a run that points) and
report.md into OUT_DIR.
Needs Debian's python3-matplotlib and python3-numpy (run with /usr/bin/python3).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for key in rows[0].keys():
        vals = [r[key] for r in rows]
        try:
            cols[key] = np.array([float(v) for v in vals])
        except ValueError:
            cols[key] = np.array(vals)
    return cols


def time_axis(c, period):
    t = c["t_s"]
    if period > 0 and t[-1] > 2 * period:
        return t / period, "time [orbits]"
    return t, "time [s]"


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def plot_rates(c, t, xl, out):
    fig, ax = plt.subplots(figsize=(9, 4))
    for a, col in zip("xyz", ("tab:red", "tab:green", "tab:blue")):
        ax.plot(t, c["omega_BN_B_%s_deg_s" % a], lw=0.8, color=col, label="ω_%s" % a)
    ax.plot(t, c["rate_deg_s"], lw=1.2, color="k", label="|ω|")
    ax.set_xlabel(xl)
    ax.set_ylabel("body rate ω_BN_B [deg/s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", ncol=4)
    save(fig, out, "rates.png")


def plot_attitude(c, t, xl, out):
    """Attitude error if a firmware estimate is logged, else angle between body z and b."""
    fig, ax = plt.subplots(figsize=(9, 4))
    if np.isfinite(c.get("est_error_deg", np.array([np.nan]))).any():
        ax.plot(t, c["est_error_deg"], lw=0.8)
        ax.set_ylabel("attitude estimation error [deg]")
        ax.set_title("ADCS2 estimate against the truth (gaps: no valid estimate)")
    else:
        b = np.vstack([c["b_B_x_nT"], c["b_B_y_nT"], c["b_B_z_nT"]])
        nb = np.linalg.norm(b, axis=0)
        ang = np.degrees(np.arccos(np.clip(b[2] / np.where(nb > 0, nb, 1), -1, 1)))
        ax.plot(t, ang, lw=0.8, label="angle(z_B, b)")
        sun = np.degrees(np.arccos(np.clip(c["sun_B_z"], -1, 1)))
        ax.plot(t, sun, lw=0.6, alpha=0.7, label="angle(z_B, sun)")
        ax.set_ylabel("angle [deg]")
        ax.set_ylim(0, 180)
        ax.legend(loc="upper right")
    ax.set_xlabel(xl)
    ax.grid(alpha=0.3)
    save(fig, out, "attitude.png")


def has_pointing(c):
    return np.isfinite(c.get("point_error_deg", np.array([np.nan]))).any()


def plot_pointing(c, t, xl, out):
    """Pointing error (truth against the reference) with the §6.6.1 requirement lines."""
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(t, c["point_error_deg"], lw=0.8, label="pointing error (truth vs reference)")
    if "est_error_deg" in c:
        ax.plot(t, c["est_error_deg"], lw=0.6, alpha=0.7, label="knowledge error (estimate vs truth)")
    ax.axhline(10.0, color="tab:red", ls="--", lw=0.9, label="requirement sunlit 10°")
    ax.axhline(15.0, color="tab:purple", ls=":", lw=0.9, label="requirement eclipse 15°")
    top = 40.0
    ax.fill_between(t, 0, top, where=c["illumination"] < 0.5, color="0.85", step="post", label="eclipse")
    ax.set_ylim(0, top)
    ax.set_xlabel(xl)
    ax.set_ylabel("angle [deg]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    save(fig, out, "pointing.png")


def plot_mode(c, t, xl, out):
    modes = list(dict.fromkeys(c["mode"]))
    idx = np.array([modes.index(m) for m in c["mode"]])
    fig, ax = plt.subplots(figsize=(9, 2.6))
    ax.step(t, idx, where="post", lw=1.2)
    ax.fill_between(t, -0.5, -0.5 + 0.3 * (1 - c["illumination"]), step="post", color="0.5",
                    alpha=0.6, label="eclipse")
    ax.set_yticks(range(len(modes)))
    ax.set_yticklabels(modes)
    ax.set_ylim(-0.6, len(modes) - 0.4)
    ax.set_xlabel(xl)
    ax.set_title("firmware mode (grey band: eclipse)")
    ax.grid(alpha=0.3)
    save(fig, out, "mode.png")


def plot_power(c, t, xl, out):
    fig, ax = plt.subplots(figsize=(9, 3.5))
    p = c["coil_power_mW"]
    ax.plot(t, p, lw=0.5, alpha=0.5, label="coils + drivers")
    n = max(1, len(p) // 200)
    if n > 1:
        ax.plot(t[n - 1:], np.convolve(p, np.ones(n) / n, mode="valid"), lw=1.4, color="tab:blue",
                label="coils + drivers, running mean")
    ax.plot(t, c["board_power_mW"], lw=0.8, label="board electronics")
    ax.set_xlabel(xl)
    ax.set_ylabel("power [mW]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right")
    save(fig, out, "power.png")


def fmt(v):
    if isinstance(v, float):
        return "%.6g" % v
    if isinstance(v, list):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    return str(v)


def write_report(s, out, pointing):
    run = s.get("run", {})
    lines = ["# Simulation report: %s" % run.get("scenario", "?"), "",
             "Scenario `%s`, seed %s, boards %s." % (run.get("file", "?"), run.get("seed", "?"),
                                                     ", ".join(run.get("boards", [])) or "none"), "",
             "| metric | value |", "|---|---|"]
    for k, v in s.items():
        if k != "run":
            lines.append("| %s | %s |" % (k, fmt(v)))
    if run.get("dispersed"):
        lines += ["", "Dispersed values: " + ", ".join("`%s = %s`" % kv for kv in run["dispersed"].items())]
    lines += ["", "## Body rates", "", "![rates](rates.png)", "",
              "## Attitude", "", "![attitude](attitude.png)", "",
              "## Mode timeline", "", "![mode](mode.png)", ""]
    if pointing:
        lines += ["## Pointing", "", "![pointing](pointing.png)", ""]
    lines += ["## Power", "", "![power](power.png)", "",
              "Data: `log.csv` (columns in docs/SCENARIOS.md), `summary.json`.", ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    c = read_log(os.path.join(out, "log.csv"))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    t, xl = time_axis(c, s.get("orbit_period_s", 0.0))
    plot_rates(c, t, xl, out)
    plot_attitude(c, t, xl, out)
    plot_mode(c, t, xl, out)
    plot_power(c, t, xl, out)
    pointing = has_pointing(c)
    if pointing:
        plot_pointing(c, t, xl, out)
    write_report(s, out, pointing)
    print("report: %s" % os.path.join(out, "report.md"))


if __name__ == "__main__":
    main()
