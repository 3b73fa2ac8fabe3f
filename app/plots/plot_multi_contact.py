#!/usr/bin/env python3
"""Section 5.2 figures (docs/control.md, "Section 5.2 in closed loop"), from `mcid run` output
directories of config/scenarios/multi_contact_walk_level.yaml:

- diagnosis OUT.png DIR=LABEL ...: one column per run. The swinging left sole's true roll and
  pitch with the left ankle's joint angles (Table 1's stiction holds a swinging ankle still when
  the integral gain K has no rotor inertia); the right palm's lateral force, the QP's against the
  measured (F/T); the sum over the contacts of the lateral force, the QP's against the measured;
  the true CoM's lateral error to the plan and the DCM's ZMP modification.
- forces OUT.png DIR=LABEL ...: one column per run (the null-space admittance of eq. 45 and the
  original of eq. 42): the right sole's and the right palm's vertical force, QP reference against
  measured (the paper's Figures 17 and 18), and the palms' vertical ratio, desired, QP reference
  and measured (Figures 19 and 20).
- lean OUT.png DIR=LABEL ...: one column per run of a 45° plate walk (JVRC-1, docs/control.md,
  "JVRC-1 on the 45° plates: the closed chain's CoM mobility"): the true CoM's x against the
  plan's lean onto the hands; the sum over the contacts of the force along x, QP against
  measured; each palm's rotation about its plate normal (true); each palm's vertical ratio,
  desired against measured.

- palms OUT.png DIR=LABEL ...: one column per run of a 45° plate walk (JVRC-1, docs/control.md,
  "JVRC-1 on the 45° plates: what turns the palms"), 0-4 s: each palm's torsion about its normal,
  the QP's against the F/T's and against minus the wrist yaw joint's friction torque (the plant's
  eq. 50); each palm's CoP across the palm (its local y), QP against F/T, with the polygon's
  edges; each palm's true rotation about its normal and roll about its along-slope axis.
- walk OUT.png DIR=LABEL ...: one column per run of a 45° plate walk, the whole run (JVRC-1,
  docs/control.md, "JVRC-1 on the 45° plates (session 8)"): each palm's F/T CoP distance from the
  palm's centre (the QP plans 0); each palm's true rotation about its normal; each palm's true
  height (a palm sliding down its plate); the CoM estimate's error in y (eq. 13's anchors).

usage: /usr/bin/python3 app/plots/plot_multi_contact.py diagnosis|forces|lean|palms|walk OUT.png DIR[=LABEL] ...
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from multi_contact_phases import rotation  # noqa: E402
from plot_run import labelled_runs  # noqa: E402

CONTACTS = ("left_sole", "right_sole", "left_palm", "right_palm")


def finish(fig, axes, title, path, ncol=1):
    """Legends in the first column, the title, and the PNG written."""
    for ax in axes[:, 0]:
        ax.legend(loc="best", fontsize=7, ncol=ncol)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def diagnosis(rs, path):
    fig, axes = plt.subplots(4, len(rs), figsize=(5.5 * len(rs), 10), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        ax = axes[0, j]
        ax.plot(t, np.degrees(c["true_left_sole_roll"]), label="left sole roll (true)")
        ax.plot(t, np.degrees(c["true_left_sole_pitch"]), label="left sole pitch (true)")
        ax.plot(t, np.degrees(c["q_leg_left_5_joint"] - c["q_leg_left_5_joint"][0]), "--",
                label="ankle pitch joint − start")
        ax.plot(t, np.degrees(c["q_leg_left_6_joint"] - c["q_leg_left_6_joint"][0]), "--",
                label="ankle roll joint − start")
        ax.set_ylabel("deg")
        ax.set_title(label)
        ax = axes[1, j]
        ax.plot(t, c["right_palm_wrench_ref_fy"], label="right palm f_y, QP")
        ax.plot(t, c["right_palm_wrench_meas_fy"], label="right palm f_y, F/T", linewidth=0.8)
        ax.set_ylabel("N")
        ax = axes[2, j]
        ref = sum(np.asarray(c[n + "_wrench_ref_fy"]) for n in CONTACTS)
        meas = sum(np.asarray(c[n + "_wrench_meas_fy"]) for n in CONTACTS)
        ax.plot(t, ref, label="Σ f_y, QP")
        ax.plot(t, meas, label="Σ f_y, measured", linewidth=0.8)
        ax.set_ylabel("N")
        ax = axes[3, j]
        ax.plot(t, 100 * (c["true_com_y"] - c["com_des_y"]), label="CoM y − plan (true)")
        ax.plot(t, 100 * (c["zmp_ref_y"] - c["zmp_des_y"]), label="ZMP modification y")
        ax.set_ylabel("cm")
        ax.set_xlabel("time (s)")
        ax.set_xlim(0, min(t[-1], 8.0))
    finish(fig, axes, "Section 5.2 on TALOS: where the swing, the QP's wrenches and the measurement part", path)


def forces(rs, path):
    fig, axes = plt.subplots(4, len(rs), figsize=(6 * len(rs), 10), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        for i, n in enumerate(("right_sole", "right_palm")):
            ax = axes[i, j]
            ax.plot(t, c[n + "_wrench_ref_fz"], label="force cal z")
            ax.plot(t, c[n + "_wrench_meas_fz"], label="force est z", linewidth=0.8)
            ax.set_ylabel(n + " f_z (N)")
        for i, n in enumerate(("left_palm", "right_palm")):
            ax = axes[2 + i, j]
            ax.plot(t, c[n + "_enabled"], color="0.7", label="contact z")
            ax.plot(t, c[n + "_ratio_des_z"], label="ratio des z")
            ax.plot(t, c[n + "_ratio_ref_z"], label="ratio ref z")
            ax.plot(t, c[n + "_ratio_meas_z"], label="ratio hat z", linewidth=0.8)
            ax.set_ylim(-0.05, 0.6)
            ax.set_ylabel(n + " ratio z")
        axes[0, j].set_title(label)
        axes[-1, j].set_xlabel("time (s)")
    finish(fig, axes, "Figures 17-20: forces and ratios, null-space admittance (eq. 45) and eq. 42", path, ncol=2)


def rotations_since_start(c, palm):
    """The palm's rotation since t = 0 in its own frame, per sample, from its true roll/pitch/yaw."""
    angles = [np.asarray(c[f"true_{palm}_{a}"]) for a in ("roll", "pitch", "yaw")]
    r0 = rotation(*(a[0] for a in angles))
    return [r0.T @ rotation(*(a[k] for a in angles)) for k in range(len(angles[0]))]


def twist_about_normal(c, palm):
    """The palm's rotation about its own normal since t = 0 (rad)."""
    return np.array([np.arctan2(r[1, 0], r[0, 0]) for r in rotations_since_start(c, palm)])


def lean(rs, path):
    fig, axes = plt.subplots(4, len(rs), figsize=(5.5 * len(rs), 10), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        ax = axes[0, j]
        ax.plot(t, 100 * np.asarray(c["com_des_x"]), label="CoM x, plan")
        ax.plot(t, 100 * np.asarray(c["true_com_x"]), label="CoM x, true")
        ax.set_ylabel("cm")
        ax.set_title(label)
        ax = axes[1, j]
        ref = sum(np.asarray(c[n + "_wrench_ref_fx"]) for n in CONTACTS)
        meas = sum(np.asarray(c[n + "_wrench_meas_fx"]) for n in CONTACTS)
        ax.plot(t, ref, label="Σ f_x, QP")
        ax.plot(t, meas, label="Σ f_x, measured (m ẍ_G)", linewidth=0.8)
        ax.set_ylabel("N")
        ax = axes[2, j]
        for n in ("left_palm", "right_palm"):
            ax.plot(t, np.degrees(twist_about_normal(c, n)), label=n + " about its normal")
        ax.set_ylabel("deg")
        ax = axes[3, j]
        for n in ("left_palm", "right_palm"):
            on = np.asarray(c[n + "_enabled"]) > 0.5
            ax.plot(t, np.where(on, c[n + "_ratio_des_z"], np.nan), label=n + " σ_z des")
            ax.plot(t, np.where(on, c[n + "_ratio_meas_z"], np.nan), linewidth=0.8,
                    label=n + " σ_z measured")
        ax.set_ylim(-0.05, 0.45)
        ax.set_ylabel("ratio z")
        ax.set_xlabel("time (s)")
        ax.set_xlim(0, min(t[-1], 12.0))
    finish(fig, axes, "JVRC-1 on the 45° plates: the lean onto the hands, the QP's net force, the palms", path)


# The joint whose axis is the palm's normal (JVRC-1: the fingertip palm lies on the wrist yaw axis,
# 8.5 mm off it): its friction torque reaches the palm as torsion.
WRIST_YAW = {"left_palm": "L_WRIST_Y", "right_palm": "R_WRIST_Y"}
PALM_HALF_WIDTH = 0.0245  # m, the palm polygon's half-width across the plate (config/robots/jvrc1.yaml)


def palm_frame_wrenches(c, palm, kind):
    """Force and moment of `kind` (ref, meas) in the palm's own frame (its true orientation)."""
    prefix = f"{palm}_wrench_{kind}_"
    angles = [np.asarray(c[f"true_{palm}_{a}"]) for a in ("roll", "pitch", "yaw")]
    f = np.stack([np.asarray(c[prefix + "f" + a]) for a in "xyz"], 1)
    n = np.stack([np.asarray(c[prefix + "n" + a]) for a in "xyz"], 1)
    rot = np.array([rotation(*(a[k] for a in angles)) for k in range(len(f))])
    return np.einsum("kji,kj->ki", rot, f), np.einsum("kji,kj->ki", rot, n)


def roll_about_slope(c, palm):
    """The palm's rotation about its own x axis (along the slope) since t = 0 (rad)."""
    return np.array([np.arctan2(r[2, 1], r[2, 2]) for r in rotations_since_start(c, palm)])


def palms(rs, path):
    fig, axes = plt.subplots(4, len(rs), figsize=(5.5 * len(rs), 11), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        for row, palm in enumerate(("left_palm", "right_palm")):
            on = (np.asarray(c[palm + "_enabled"]) > 0.5) & (t > 0.05)
            ax = axes[row, j]
            for kind, name, width in (("ref", "QP", 1.5), ("meas", "F/T", 0.8)):
                _, n = palm_frame_wrenches(c, palm, kind)
                ax.plot(t, np.where(on, n[:, 2], np.nan), linewidth=width, label=f"torsion, {name}")
            joint = "tau_friction_" + WRIST_YAW[palm]
            if joint in c:
                ax.plot(t, np.where(on, -np.asarray(c[joint]), np.nan), "--", linewidth=0.8,
                        label=f"− friction of {WRIST_YAW[palm]} (plant)")
            ax.set_ylim(-3.0, 3.0)
            ax.set_ylabel(f"{palm} N·m")
            if row == 0:
                ax.set_title(label)
        ax = axes[2, j]
        for palm in ("left_palm", "right_palm"):
            on = (np.asarray(c[palm + "_enabled"]) > 0.5) & (t > 0.05)
            for kind, name, style in (("ref", "QP", "-"), ("meas", "F/T", ":")):
                f, n = palm_frame_wrenches(c, palm, kind)
                cop_y = n[:, 0] / np.maximum(f[:, 2], 1e-6)
                ax.plot(t, np.where(on & (f[:, 2] > 5), 100 * cop_y, np.nan), style,
                        label=f"{palm} CoP y, {name}")
        for edge in (-PALM_HALF_WIDTH, PALM_HALF_WIDTH):
            ax.axhline(100 * edge, color="k", linewidth=0.6, linestyle="--")
        ax.set_ylim(-3.5, 3.5)
        ax.set_ylabel("cm across the palm")
        ax = axes[3, j]
        for palm in ("left_palm", "right_palm"):
            ax.plot(t, np.degrees(twist_about_normal(c, palm)), label=palm + " about its normal")
            ax.plot(t, np.degrees(roll_about_slope(c, palm)), "--", label=palm + " roll (along-slope axis)")
        ax.set_ylim(-10.0, 30.0)
        ax.set_ylabel("deg (true)")
        ax.set_xlabel("time (s)")
        ax.set_xlim(0, min(t[-1], 4.0))
    finish(fig, axes, "JVRC-1 on the 45° plates: what turns the fingertip palms (first cycle)", path)


def walk(rs, path):
    fig, axes = plt.subplots(4, len(rs), figsize=(5.5 * len(rs), 11), sharex="col", squeeze=False)
    for j, (label, _, c) in enumerate(rs):
        t = np.asarray(c["time"])
        for palm in ("left_palm", "right_palm"):
            on = (np.asarray(c[palm + "_enabled"]) > 0.5) & (np.asarray(c[palm + "_activation"]) > 0.999)
            f, n = palm_frame_wrenches(c, palm, "meas")
            cop = np.hypot(n[:, 1], n[:, 0]) / np.maximum(f[:, 2], 1e-6)
            axes[0, j].plot(t, np.where(on & (f[:, 2] > 10), 100 * cop, np.nan), linewidth=0.6,
                            label=f"{palm}: |CoP| (F/T)")
            axes[1, j].plot(t, np.degrees(twist_about_normal(c, palm)), label=palm + " about its normal")
            axes[2, j].plot(t, 100 * np.asarray(c[f"true_{palm}_z"]), label=palm + " z (true)")
        axes[0, j].set_ylim(0, 5)
        axes[0, j].set_ylabel("cm from the palm centre")
        axes[0, j].set_title(label)
        axes[1, j].set_ylim(-120, 120)
        axes[1, j].set_ylabel("deg (true)")
        axes[2, j].set_ylim(75, 100)
        axes[2, j].set_ylabel("cm")
        ax = axes[3, j]
        ax.plot(t, 100 * (np.asarray(c["com_est_y"]) - np.asarray(c["true_com_y"])), label="CoM y, est − true")
        ax.plot(t, 100 * (np.asarray(c["true_com_y"]) - np.asarray(c["com_des_y"])), linewidth=0.8,
                label="CoM y, true − plan")
        ax.set_ylim(-10, 10)
        ax.set_ylabel("cm")
        ax.set_xlabel("time (s)")
        ax.set_xlim(0, 36.0)
    finish(fig, axes, "JVRC-1 on the 45° plates: the palms' support, turn and slide; the CoM estimate", path)


MODES = {"diagnosis": diagnosis, "forces": forces, "lean": lean, "palms": palms, "walk": walk}


def main(argv):
    if len(argv) < 4 or argv[1] not in MODES:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    rs = labelled_runs(argv[3:])
    MODES[argv[1]](rs, argv[2])
    print(argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
