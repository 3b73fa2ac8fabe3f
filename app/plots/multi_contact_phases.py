#!/usr/bin/env python3
"""Per-phase table of a section 5.2 run: where the plan, the QP's reference and the measurement part
(docs/control.md, "Section 5.2 on the 45° plates").

For every plan phase of an `mcid run` output directory (log.h5 or log.csv), averaged over the phase:
- each palm's vertical ratio: desired (plan), QP reference, measured (F/T);
- each palm's normal force along its surface normal (the palm's true orientation where it first
  supports), QP
  reference and measured, and the friction use |f_t| / (mu f_n) (median), QP and measured; a
  vertical palm force on a plate slanted by b uses tan(b) / mu of the pyramid;
- the sum over the contacts of the force along x, QP against measured (m times the true CoM's
  acceleration): what the QP plans and the closed chain does not realise;
- the true CoM's error to the plan in x and the DCM's ZMP modification in x;
- with --robot: the joints with the highest p90 |tau| / rating (the URDF's effort limits).

usage: /usr/bin/python3 app/plots/multi_contact_phases.py DIR [--mu 0.7] [--robot ROBOT.yaml] [--joints N]
"""
import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import read_log, run_log  # noqa: E402

CONTACTS = ("left_sole", "right_sole", "left_palm", "right_palm")
PALMS = ("left_palm", "right_palm")


def rotation(roll, pitch, yaw):
    """The rotation matrix of roll, pitch, yaw (z-y-x; scalars or arrays of one element)."""
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch),
                              np.cos(yaw), np.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def effort_limits(robot_yaml):
    """{joint: effort} from the URDF the robot config names."""
    text = open(robot_yaml).read()
    urdf = re.search(r"^urdf:\s*(\S+)", text, re.M).group(1)
    urdf = os.path.normpath(os.path.join(os.path.dirname(robot_yaml), urdf))
    out = {}
    for m in re.finditer(r'<joint name="([^"]+)"[^>]*>(.*?)</joint>', open(urdf).read(), re.S):
        e = re.search(r'<limit[^>]*effort="([^"]+)"', m.group(2))
        if e:
            out[m.group(1)] = float(e.group(1))
    return out


def surface_normal(c, palm):
    """The palm's normal where it first supports (enabled, fully ramped in): a run that starts
    from the walking posture has the hand pointing forward at t = 0, not on its plate."""
    support = np.flatnonzero((c[f"{palm}_enabled"] > 0.5) & (c[f"{palm}_activation"] >= 0.999))
    k = support[0] if support.size else 0
    return rotation(c[f"true_{palm}_roll"][k], c[f"true_{palm}_pitch"][k],
                    c[f"true_{palm}_yaw"][k])[:, 2]


def main(argv):
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("run")
    a.add_argument("--mu", type=float, default=0.7, help="the palms' friction coefficient")
    a.add_argument("--robot", help="robot config: adds the joints' torque use")
    a.add_argument("--joints", type=int, default=3, help="how many joints to list")
    o = a.parse_args(argv[1:])
    _, c = read_log(run_log(o.run))
    t, phase = c["time"], c["plan_phase"]
    normal = {p: surface_normal(c, p) for p in PALMS}
    limits = effort_limits(o.robot) if o.robot else {}
    print("phase  t0-t1 s | palm: sigma_z des/ref/meas, f_n ref/meas N, friction use ref/meas | "
          "sum f_x ref/meas N | CoM err x, ZMP mod x m" + (" | p90 |tau|/rating" if limits else ""))
    for p in np.unique(phase):
        m = phase == p
        if m.sum() < 50:
            continue
        row = f"{int(p):5d} {t[m][0]:5.1f}-{t[m][-1]:4.1f} |"
        for palm in PALMS:
            on = m & (c[f"{palm}_enabled"] > 0)
            if on.sum() < 50:
                continue
            parts = []
            for kind in ("ref", "meas"):
                f = np.stack([c[f"{palm}_wrench_{kind}_f{x}"][on] for x in "xyz"], 1)
                fn = f @ normal[palm]
                ft = np.linalg.norm(f - np.outer(fn, normal[palm]), axis=1)
                use = ft / np.maximum(o.mu * fn, 1e-9)
                parts.append((fn.mean(), np.median(use)))
            r = [c[f"{palm}_ratio_{k}_z"][on].mean() for k in ("des", "ref", "meas")]
            row += (f" {palm[0].upper()}H {r[0]:.2f}/{r[1]:.2f}/{r[2]:.2f} {parts[0][0]:4.0f}/{parts[1][0]:4.0f}"
                    f" {parts[0][1]:.2f}/{parts[1][1]:.2f} |")
        sums = [sum(c[f"{k}_wrench_{kind}_fx"][m].mean() for k in CONTACTS) for kind in ("ref", "meas")]
        row += f" {sums[0]:+4.0f}/{sums[1]:+4.0f} |"
        row += (f" {(c['true_com_x'] - c['com_des_x'])[m].mean():+.3f}"
                f" {(c['zmp_ref_x'] - c['zmp_des_x'])[m].mean():+.3f}")
        if limits:
            use = sorted(((np.percentile(np.abs(c["tau_" + j][m]), 90) / e, j)
                          for j, e in limits.items() if "tau_" + j in c), reverse=True)
            row += " | " + " ".join(f"{j.replace('_joint', '')} {u:.2f}" for u, j in use[:o.joints])
        print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
