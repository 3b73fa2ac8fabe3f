#!/usr/bin/env python3
"""The hands' reach from the walking posture, per `mcid run` directory (docs/control.md, "The
hands' reach from the walking posture (issue 11.1)"): (a) the left wrist joint arm_left_7 against
its range, (b) the left knee and the torso pitch, (c) the left palm's distance from its target.
The reach is the plan's first phase (feet only; its end, from the log's plan_phase, dotted).
Prints, per run, the reach's extremes.

usage: /usr/bin/python3 app/plots/reach_wrist_limit.py OUT.png LABEL=RUN_DIR...
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt, read_log, run_log, write_figure  # noqa: E402

WRIST_RANGE = 0.6807  # rad, arm_left_7_joint in TALOS's URDF


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    fig, (wrist, body, palm) = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for item in argv[2:]:
        label, run = item.split("=", 1)
        _, c = read_log(run_log(run))
        t = c["time"]
        error = np.sqrt(sum((c["left_palm_pos_des_" + a] - c["true_left_palm_" + a]) ** 2
                            for a in "xyz"))
        reach = c["plan_phase"] < 0.5
        reach_end = t[reach][-1]
        print("%-24s reach: wrist max %+.3f rad, knee min %.3f rad, torso pitch max %.3f rad, "
              "palm error at %.1f s %.4f m" % (label, c["q_arm_left_7_joint"][reach].max(),
                                               c["q_leg_left_4_joint"][reach].min(),
                                               c["q_torso_2_joint"][reach].max(), reach_end,
                                               error[reach][-1]))
        line, = wrist.plot(t, c["q_arm_left_7_joint"], label=label)
        body.plot(t, c["q_leg_left_4_joint"], color=line.get_color(), label=label + ": left knee")
        body.plot(t, c["q_torso_2_joint"], color=line.get_color(), ls="--",
                  label=label + ": torso pitch")
        palm.plot(t, error, color=line.get_color(), label=label)
        for ax in (wrist, body, palm):
            ax.axvline(reach_end, color=line.get_color(), lw=0.8, ls=":")
    for bound in (-WRIST_RANGE, WRIST_RANGE):
        wrist.axhline(bound, color="r", lw=0.8)
    wrist.set_ylabel("arm_left_7 (rad)")
    wrist.set_title("(a) the left wrist against its range (red)")
    body.set_ylabel("joint (rad)")
    body.set_title("(b) left knee (solid) and torso pitch (dashed)")
    palm.set_ylabel("palm − target (m)")
    palm.set_title("(c) the left palm's distance from its target")
    palm.set_xlabel("time (s); each run's reach ends at its dotted line")
    wrist.legend(fontsize=8)
    body.legend(fontsize=7, ncol=2)
    return write_figure(fig, argv[1], dpi=110)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
