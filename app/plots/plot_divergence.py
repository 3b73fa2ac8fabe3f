#!/usr/bin/env python3
"""How far two `mcid run`s of the same scenario part: the horizontal distance between their true
CoMs over time, log scale, one curve per pair (e.g. a run and the same run with 0.001 deg more
initial yaw: docs/control.md, "The scaffold walk").

usage: /usr/bin/python3 app/plots/plot_divergence.py OUT.png LABEL=DIR_A,DIR_B ...
"""
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import read_log, run_log  # noqa: E402


def divergence(dir_a, dir_b):
    _, a = read_log(run_log(dir_a))
    _, b = read_log(run_log(dir_b))
    n = min(len(a["time"]), len(b["time"]))
    d = np.hypot(a["true_com_x"][:n] - b["true_com_x"][:n], a["true_com_y"][:n] - b["true_com_y"][:n])
    return a["time"][:n], d


def main(argv):
    if len(argv) < 3 or any("=" not in p or "," not in p for p in argv[2:]):
        print(__doc__, file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(7, 4))
    for pair in argv[2:]:
        label, _, dirs = pair.partition("=")
        dir_a, _, dir_b = dirs.partition(",")
        t, d = divergence(dir_a, dir_b)
        ax.semilogy(t, np.maximum(d, 1e-9), linewidth=0.9, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("|CoM_a − CoM_b| horizontal (m)")
    ax.grid(True, which="major", linewidth=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[1], dpi=100)
    plt.close(fig)
    print(argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
