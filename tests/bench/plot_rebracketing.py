#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Draws rebracketing.py's JSON as a PNG: seconds against n, one line per method, log scale.

Usage: plot_rebracketing.py IN.json OUT.png   (needs Debian's python3-matplotlib)
"""

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    rows = json.load(open(sys.argv[1]))
    fig, ax = plt.subplots(figsize=(7, 4))
    for method in ("expand always", "by cost"):
        points = [(r["n"], r["seconds"]) for r in rows if r["method"] == method]
        ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=method)
    ax.set_yscale("log")
    ax.set_xlabel("n, quaternions in A^B^...^N == A^(B^(...^N))")
    ax.set_ylabel("seconds (prove, whole process)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)


if __name__ == "__main__":
    main()
