#!/usr/bin/python3
"""Histograms and report.md of a Monte Carlo campaign.

usage: plot_montecarlo.py CAMPAIGN_DIR
Reads CAMPAIGN_DIR/stats.json (written by adcs_montecarlo) and writes histograms.png and
report.md there. Needs Debian's python3-matplotlib (run with /usr/bin/python3).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    with open(os.path.join(out, "stats.json")) as f:
        st = json.load(f)
    hists = {k: v for k, v in st["histograms"].items()
             if st["stats"][k]["max"] > st["stats"][k]["min"] and not k.endswith(".n")}
    names = sorted(hists)
    if names:
        cols = 3
        rows = math.ceil(len(names) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 2.8 * rows), squeeze=False)
        for ax, k in zip(axes.flat, names):
            e, c = hists[k]["edges"], hists[k]["counts"]
            ax.bar(e[:-1], c, width=[b - a for a, b in zip(e[:-1], e[1:])], align="edge",
                   edgecolor="k", lw=0.4)
            ax.set_title(k, fontsize=9)
            ax.tick_params(labelsize=7)
        for ax in list(axes.flat)[len(names):]:
            ax.axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "histograms.png"), dpi=100)
        plt.close(fig)
    lines = ["# Monte Carlo campaign", "", "%d runs." % st["runs"], "",
             "| metric | n | mean | std | min | p50 | p95 | max |", "|---|---|---|---|---|---|---|---|"]
    for block in ("stats", "timing"):
        for k, v in st[block].items():
            lines.append("| %s | %d | %.6g | %.6g | %.6g | %.6g | %.6g | %.6g |" % (
                k, v["n"], v["mean"], v["std"], v["min"], v["p50"], v["p95"], v["max"]))
    if names:
        lines += ["", "Metrics that vary between runs:", "", "![histograms](histograms.png)"]
    lines += ["", "Per-run summaries: `runs/run_NNNNN/summary.json`; table: `stats.csv`.", ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("report: %s" % os.path.join(out, "report.md"))


if __name__ == "__main__":
    main()
