#!/usr/bin/env python3
"""Diagnosis figures of the walks (docs/control.md, "Where plan, QP reference and measurement
part"), one column per `mcid run` output directory:

- OUT_swing.png: the right sole's height (planned, estimated, true), its pitch (true, and the
  plan's = the estimated pitch plus the pose task's error), the swing-foot pose task's residual
  |A x - b| (how far the QP's reference is from what the task asked) and the anti-windup factor
  epsilon of eq. 28 with the largest base-angular |u_c| over its bound;
- OUT_estimator.png: the floating-base estimate's error (true - estimated base position, x and
  y), the base yaw, and the unexpected contact force;
- OUT_dcm.png: the sideways DCM (planned, desired, estimated, and true: the simulator's CoM plus
  its velocity over omega = sqrt(g / c_z,des)), the ZMP (planned, the DCM balance's reference,
  measured), and the unexpected contact force.

usage: /usr/bin/python3 app/plots/plot_diagnosis.py OUT DIR[=LABEL] DIR[=LABEL] ...
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import labelled_runs as runs, shade_unexpected_contacts  # noqa: E402


def yaw_deg(c):
    qx, qy, qz, qw = (np.asarray(c["base_q" + k]) for k in ("x", "y", "z", "w"))
    return np.degrees(np.arctan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))


def swing_figure(rs, path, foot="right_sole"):
    fig, axes = plt.subplots(4, len(rs), figsize=(5 * len(rs), 9), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        ax = axes[0, j]
        ax.plot(t, c[foot + "_pos_des_z"], label="planned")
        ax.plot(t, c[foot + "_pos_est_z"], label="estimated", linewidth=0.8)
        ax.plot(t, c["true_" + foot + "_z"], "k-", label="true", linewidth=0.5)
        ax.set_ylabel("sole z (m)")
        ax.set_title(label, fontsize=9)
        ax = axes[1, j]
        pitch = np.asarray(c["true_" + foot + "_pitch"])
        ax.plot(t, pitch + np.asarray(c[foot + "_pose_err_ry"]), label="planned")
        ax.plot(t, pitch, "k-", label="true", linewidth=0.6)
        ax.set_ylabel("sole pitch (rad)")
        ax = axes[2, j]
        ax.plot(t, c["residual_" + foot + "_pose"], linewidth=0.6)
        ax.set_ylabel("|A x - b| sole pose")
        ax = axes[3, j]
        ax.plot(t, c["antiwindup_factor"], linewidth=0.6, label="epsilon (eq. 28)")
        ang = np.max(np.abs([np.asarray(c["integral_term_%d" % k]) for k in (3, 4, 5)]), axis=0)
        ax.plot(t, ang, linewidth=0.6, label="max |u_c| base angular (N·m)")
        ax.set_xlabel("time (s)")
        for a in axes[:, j]:
            shade_unexpected_contacts(a, c)
    axes[0, 0].legend(loc="best", fontsize=7)
    axes[1, 0].legend(loc="best", fontsize=7)
    axes[3, 0].legend(loc="best", fontsize=7)
    return save(fig, path)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def unexpected_force_panel(column, c):
    """The column's last panel: the unexpected contact force; every panel shaded where a link
    touches an obstacle."""
    column[-1].plot(np.asarray(c["time"]), c["unexpected_force"], linewidth=0.6)
    column[-1].set_ylabel("unexpected |f| (N)")
    column[-1].set_xlabel("time (s)")
    for a in column:
        shade_unexpected_contacts(a, c)


def estimator_figure(rs, path):
    fig, axes = plt.subplots(3, len(rs), figsize=(5 * len(rs), 7), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        ax = axes[0, j]
        for a in "xy":
            ax.plot(t, np.asarray(c["base_" + a]) - np.asarray(c["base_est_" + a]), label=a)
        ax.set_ylabel("base true - est (m)")
        ax.set_title(label, fontsize=9)
        axes[1, j].plot(t, yaw_deg(c))
        axes[1, j].set_ylabel("base yaw (deg)")
        unexpected_force_panel(axes[:, j], c)
    axes[0, 0].legend(loc="best", fontsize=7)
    return save(fig, path)


def true_dcm_y(c, gravity=9.81):
    t = np.asarray(c["time"])
    com = np.asarray(c["true_com_y"])
    velocity = np.convolve(np.gradient(com, t), np.ones(11) / 11, "same")  # 10 ms mean
    return com + velocity / np.sqrt(gravity / np.asarray(c["com_des_z"]))


def dcm_figure(rs, path):
    fig, axes = plt.subplots(3, len(rs), figsize=(5 * len(rs), 7), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        ax = axes[0, j]
        ax.plot(t, c["dcm_plan_y"], "--", label="planned")
        ax.plot(t, c["dcm_des_y"], label="desired")
        ax.plot(t, c["dcm_est_y"], linewidth=0.7, label="estimated")
        ax.plot(t, true_dcm_y(c), "k-", linewidth=0.5, label="true")
        ax.set_ylabel("DCM y (m)")
        ax.set_title(label, fontsize=9)
        ax = axes[1, j]
        ax.plot(t, c["zmp_plan_y"], "--", label="planned")
        ax.plot(t, c["zmp_ref_y"], label="reference (DCM balance)")
        ax.plot(t, c["zmp_est_y"], linewidth=0.6, label="measured")
        ax.set_ylabel("ZMP y (m)")
        unexpected_force_panel(axes[:, j], c)
    axes[0, 0].legend(loc="best", fontsize=7)
    axes[1, 0].legend(loc="best", fontsize=7)
    return save(fig, path)


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    rs = runs(argv[2:])
    print(swing_figure(rs, argv[1] + "_swing.png"))
    print(estimator_figure(rs, argv[1] + "_estimator.png"))
    print(dcm_figure(rs, argv[1] + "_dcm.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
