#!/usr/bin/env python3
"""JVRC-1's reach for the 45° plates from its default posture, per `mcid run` directory
(docs/control.md, "JVRC-1's 45° walk, shipped", "The start from the walking posture on JVRC-1"):
(a) the left palm's path (plan dashed, true solid) in the plates' vertical section, with the
plate (config/worlds/jvrc1/guardrail_padded_high.yaml); (b) the left palm pose task's residual
(|QP acceleration - desired|, the rows' norm) and the left knee; (c) the QP's reference torque at
WAIST_P split per task, (d) at L_SHOULDER_P with the applied torque and Table 1's friction, for
the runs that log `diagnostics.task_shares` (control/task_shares.hpp). Dotted: a palm's first
contact. Prints, per run, the first palm contact and the palm's place then, and (with the built
Python module, build/python) the left arm's palm Jacobian at t = 0: its singular values and how
much of a unit upward palm velocity the arm's seven joints alone can make (least squares).

usage: /usr/bin/python3 app/plots/jvrc1_reach_diagnosis.py OUT.png LABEL=RUN_DIR...
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt, read_log, run_log, write_figure  # noqa: E402

# The plates' surface through (x, z) = (0.40, 0.90) m, slanted 45° towards the robot, 0.30 m wide
# along the slope, 0.02 m thick (guardrail_padded_high.yaml; bullet_sim/src/world_builders.cpp).
PLATE_POINT = np.array([0.40, 0.90])
NORMAL = np.array([-1.0, 1.0]) / np.sqrt(2.0)  # (x, z), towards the robot
UP_SLOPE = np.array([1.0, 1.0]) / np.sqrt(2.0)
PLATE_WIDTH, PLATE_THICKNESS = 0.30, 0.02
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
LEFT_ARM = ("L_SHOULDER_P", "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P", "L_ELBOW_Y", "L_WRIST_R",
            "L_WRIST_Y")
SHARES = ("left_palm_pose", "right_palm_pose", "posture", "chest", "base", "com", "constraints")


def draw_plate(ax):
    lo = PLATE_POINT - 0.5 * PLATE_WIDTH * UP_SLOPE
    hi = PLATE_POINT + 0.5 * PLATE_WIDTH * UP_SLOPE
    back = -PLATE_THICKNESS * NORMAL
    corners = np.array([lo, hi, hi + back, lo + back, lo])
    ax.fill(corners[:, 0], corners[:, 1], color="0.6", label="plate (section)")


def print_arm_jacobian(label, c):
    """The left arm's palm Jacobian at the run's first tick (eq. 4's J, arm columns only)."""
    sys.path.insert(0, os.path.join(ROOT, "build", "python"))
    try:
        import mcid  # noqa: E402
    except ImportError:
        return
    model = mcid.Model(os.path.join(ROOT, "data", "robots", "jvrc1", "urdf", "jvrc1_wbc.urdf"))
    q = np.zeros(model.nq)
    q[:7] = [c["base_" + k][0] for k in ("x", "y", "z", "qx", "qy", "qz", "qw")]
    for i, joint in enumerate(model.joint_names):
        q[7 + i] = c["q_" + joint][0]
    J = model.dynamics(q, np.zeros(model.nv), ["l_palm"])["frames"]["l_palm"]["J"]
    arm = J[:, [6 + model.joint_index(j) for j in LEFT_ARM]]
    up = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
    made = arm @ np.linalg.lstsq(arm, up, rcond=1e-6)[0]
    print("%-28s t = 0, left arm's palm Jacobian: singular values %s; of a unit upward palm "
          "velocity the arm alone makes %.2f" % (label, np.round(
              np.linalg.svd(arm, compute_uv=False), 3), made[2]))


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    fig, ((path, residual), (waist, shoulder)) = plt.subplots(2, 2, figsize=(13, 9))
    draw_plate(path)
    knee = residual.twinx()
    for item in argv[2:]:
        label, run = item.split("=", 1)
        header, c = read_log(run_log(run))
        t = c["time"]
        print_arm_jacobian(label, c)
        touch = (c["contact_left_palm"] > 0.5) | (c["contact_right_palm"] > 0.5)
        t_touch = t[touch][0] if touch.any() else None
        line, = path.plot(c["true_left_palm_x"], c["true_left_palm_z"], label=label + ": true")
        colour = line.get_color()
        path.plot(c["left_palm_pos_des_x"], c["left_palm_pos_des_z"], "--", color=colour,
                  label=label + ": plan")
        residual.plot(t, c["residual_left_palm_pose"], color=colour, label=label)
        knee.plot(t, c["q_L_KNEE"], ":", color=colour)
        if t_touch is not None:
            i = int(np.argmax(touch))
            p = np.array([c["true_left_palm_x"][i], c["true_left_palm_z"][i]])
            path.plot(*p, "x", color=colour, markersize=10)
            residual.axvline(t_touch, color=colour, linestyle=":")
            print("%-28s first palm contact %.3f s: palm %+.1f cm off the plate's plane, "
                  "%+.1f cm along it from the centre (lower edge %.1f)"
                  % (label, t_touch, 100 * NORMAL @ (p - PLATE_POINT),
                     100 * UP_SLOPE @ (p - PLATE_POINT), -50 * PLATE_WIDTH))
        else:
            print("%-28s no palm contact" % label)
        if "share_WAIST_P_tau_ref" not in header:
            continue
        for ax, joint in ((waist, "WAIST_P"), (shoulder, "L_SHOULDER_P")):
            ax.plot(t, c["tau_" + joint], "k", linewidth=2, label="applied torque")
            for name in SHARES:
                ax.plot(t, c["share_%s_%s" % (joint, name)], label="share: " + name)
            ax.plot(t, c["share_%s_h" % joint], label="share: h")
            if joint == "L_SHOULDER_P":
                ax.plot(t, c["tau_friction_" + joint], color="0.5", label="Table 1 friction")
            if t_touch is not None:
                ax.axvline(t_touch, color="k", linestyle=":")
            ax.set_title("%s (%s): the QP's reference torque per task" % (joint, label))
            ax.set_ylabel("N·m")
            ax.set_xlabel("time (s)")
            ax.set_ylim(-120, 120)
            ax.legend(fontsize=7, ncol=2)
    path.set_aspect("equal")
    path.set_xlabel("x (m)")
    path.set_ylabel("z (m)")
    path.set_title("left palm's path (x: first palm contact)")
    path.legend(fontsize=8)
    residual.set_title("left palm pose task: |QP − desired| acceleration (solid), left knee (dotted)")
    residual.set_ylabel("m/s², rad/s² (rows' norm)")
    residual.set_xlabel("time (s)")
    residual.set_ylim(0, 300)
    residual.set_xlim(0, 3)
    knee.set_ylabel("q_L_KNEE (rad)")
    residual.legend(fontsize=8)
    return write_figure(fig, argv[1])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
