#!/usr/bin/env python3
"""Why a waist push felled the flat walk (docs/campaigns.md, "The walk's falls after a push"):
one column per `mcid run` output directory (run with the log), all in the TRUE world frame,
lateral (y) only:

- the true DCM (c + c'/w from the plant's CoM), the plan's desired DCM as the controller aimed
  it (its estimate-frame value moved by the estimate's offset est - true), the two soles' true
  centres and the left sole's inner edge (the sole is 0.10 m wide);
- the base estimate's lateral offset, estimated - true CoM (what eq. 13's anchors do to it);
- the soles' measured normal forces (F/T) and the plan's left-sole ratio: when the plan clock
  saw the touchdown and when the weight actually came.

usage: /usr/bin/python3 app/plots/push_fall_diagnosis.py OUT.png BEFORE AFTER DIR@PUSH_T[=LABEL] ...
(each column from BEFORE s before its push, PUSH_T, to AFTER s after it)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import labelled_runs as runs  # noqa: E402

HALF_WIDTH = 0.05  # m: half the sole's width (config/plans/bipedal_walk.yaml's vertices)


def true_dcm(c):
    t = np.asarray(c["time"])
    y = np.asarray(c["true_com_y"])
    z = np.asarray(c["true_com_z"])
    dy = np.gradient(y, t)
    dy = np.convolve(dy, np.ones(11) / 11, mode="same")  # 10 ms: the plant's contact ripple
    omega = np.sqrt(9.81 / np.maximum(z, 0.5))
    return y + dy / omega


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    out, before, after = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    pushes, args = [], []
    for a in sys.argv[4:]:
        path, _, label = a.partition("=")
        path, _, push = path.partition("@")
        pushes.append(float(push))
        args.append(path + ("=" + label if label else ""))
    rs = runs(args)
    fig, axes = plt.subplots(3, len(rs), figsize=(6 * len(rs), 9), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        push_t = pushes[j]
        m = (t >= push_t - before) & (t <= push_t + after)
        offset = np.asarray(c["com_est_y"]) - np.asarray(c["true_com_y"])
        xi = true_dcm(c)
        xi_d = np.asarray(c["dcm_des_y"]) - offset
        left = np.asarray(c["true_left_sole_y"])
        right = np.asarray(c["true_right_sole_y"])
        ax = axes[0, j]
        ax.plot(t[m], xi[m], "k-", label="DCM (true)")
        ax.plot(t[m], xi_d[m], "C3--", label="desired DCM, as aimed")
        ax.plot(t[m], left[m], "C0-", linewidth=0.8, label="left sole centre")
        ax.plot(t[m], left[m] - HALF_WIDTH, "C0:", label="left sole inner edge")
        ax.plot(t[m], right[m], "C1-", linewidth=0.8, label="right sole centre")
        ax.set_ylabel("y, true world frame (m)")
        ax.set_title(label, fontsize=9)
        ax = axes[1, j]
        ax.plot(t[m], offset[m] * 100, "C2-")
        ax.set_ylabel("estimated - true CoM y (cm)")
        ax = axes[2, j]
        ax.plot(t[m], np.asarray(c["left_sole_wrench_meas_fz"])[m], "C0-", label="left sole F/T fz")
        ax.plot(t[m], np.asarray(c["right_sole_wrench_meas_fz"])[m], "C1-", label="right sole F/T fz")
        ax.set_ylabel("normal force (N)")
        ax.set_xlabel("time (s)")
        twin = ax.twinx()
        twin.plot(t[m], np.asarray(c["left_sole_ratio_des_z"])[m], "C0--", linewidth=0.8,
                  label="plan's left ratio")
        twin.set_ylim(-0.05, 1.05)
        twin.set_ylabel("plan's left-sole ratio")
        for ax in axes[:, j]:
            ax.axvspan(push_t, push_t + 0.1, color="0.85")
            ax.grid(True, linewidth=0.3)
        if j == 0:
            axes[0, j].legend(fontsize=7, loc="lower left")
            axes[2, j].legend(fontsize=7, loc="upper left")
            twin.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
