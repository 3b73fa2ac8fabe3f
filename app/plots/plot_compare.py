#!/usr/bin/env python3
"""Side-by-side figures of several `mcid run` output directories (e.g. the anti-windup ablation of
section 5.3): the paper's Figures 14 and 15 (integral terms of the joints and of the waist) and
Figure 16 (the right foot's desired and estimated position), one column per run.

usage: /usr/bin/python3 app/plots/plot_compare.py OUT.png DIR[=LABEL] DIR[=LABEL] ...
  writes OUT.png (Figures 14-15) and OUT with suffix _foot.png (Figure 16)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import joint_names, labelled_runs as runs, shade_unexpected_contacts  # noqa: E402


def integral_figure(rs, path):
    fig, axes = plt.subplots(2, len(rs), figsize=(5 * len(rs), 7), sharex="col", squeeze=False)
    for j, (label, header, c) in enumerate(rs):
        t = c["time"]
        for k, name in enumerate(joint_names(header)):
            axes[0, j].plot(t, c["integral_term_%d" % (6 + k)], linewidth=0.6)
        for k, name in enumerate(("fx", "fy", "fz", "nx", "ny", "nz")):
            axes[1, j].plot(t, c["integral_term_%d" % k], linewidth=0.7, label=name)
        for ax in axes[:, j]:
            shade_unexpected_contacts(ax, c)
        axes[0, j].set_title(label, fontsize=9)
        axes[1, j].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("u_c joints (N·m): Figure 14")
    axes[1, 0].set_ylabel("u_c waist (N, N·m): Figure 15")
    axes[1, 0].legend(loc="best", fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def foot_figure(rs, path, foot="right_sole"):
    fig, axes = plt.subplots(3, len(rs), figsize=(5 * len(rs), 7), sharex="col", squeeze=False)
    for j, (label, header, c) in enumerate(rs):
        t = c["time"]
        for i, axis in enumerate("xyz"):
            ax = axes[i, j]
            ax.plot(t, c["%s_pos_des_%s" % (foot, axis)], label="RF des")
            ax.plot(t, c["%s_pos_est_%s" % (foot, axis)], label="RF hat", linewidth=0.8)
            ax.plot(t, c["true_%s_%s" % (foot, axis)], "k-", label="RF true", linewidth=0.5)
            ax.set_ylabel(axis + " (m)")
        axes[0, j].set_title(label, fontsize=9)
        axes[2, j].set_xlabel("time (s)")
    axes[0, 0].legend(loc="best", fontsize=7)
    fig.suptitle("right foot position (Figure 16)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    rs = runs(argv[2:])
    print(integral_figure(rs, argv[1]))
    print(foot_figure(rs, os.path.splitext(argv[1])[0] + "_foot.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
