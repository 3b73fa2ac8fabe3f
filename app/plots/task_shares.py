#!/usr/bin/env python3
"""Which QP rows ask for a joint's torque: the shares of the QP's reference torque per task, from
a run with `controller.params.diagnostics.task_shares: [JOINT, ...]` (control/task_shares.hpp;
docs/your_robot.md, "The collision walks on JVRC-1"). One column per run and logged joint: the
reference torque and its largest task shares (plus the constraints' share and h), and the
unexpected contact force; shaded where a link touches an obstacle.

usage: /usr/bin/python3 app/plots/task_shares.py OUT.png [--from T0] [--to T1] DIR[=LABEL] ...
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_diagnosis import save, unexpected_force_panel  # noqa: E402
from plot_run import labelled_runs  # noqa: E402

SHOWN = 5  # task shares drawn per joint, the largest over the window


def share_joints(header):
    return sorted({n[len("share_"): -len("_tau_ref")] for n in header
                   if n.startswith("share_") and n.endswith("_tau_ref")})


def shares_of(header, joint):
    prefix = "share_" + joint + "_"
    return [n[len(prefix):] for n in header if n.startswith(prefix)
            and n[len(prefix):] not in ("tau_ref", "residual", "h", "constraints")]


def main(argv):
    args = argv[1:]
    if not args:
        print(__doc__)
        return 2
    out, args = args[0], args[1:]
    t0, t1 = -np.inf, np.inf
    while args and args[0] in ("--from", "--to"):
        if args[0] == "--from":
            t0 = float(args[1])
        else:
            t1 = float(args[1])
        args = args[2:]
    columns = []
    for label, header, c in labelled_runs(args):
        joints = share_joints(header)
        if not joints:
            print(f"{label}: no share_<joint>_* signals (set diagnostics.task_shares)", file=sys.stderr)
            return 1
        columns += [(label, joint, header, c) for joint in joints]
    fig, axes = plt.subplots(2, len(columns), figsize=(5.5 * len(columns), 6.5), sharex="col",
                             squeeze=False, gridspec_kw={"height_ratios": [2.5, 1]})
    for j, (label, joint, header, c) in enumerate(columns):
        t = np.asarray(c["time"])
        sel = (t >= t0) & (t <= t1)
        ax = axes[0, j]
        prefix = "share_" + joint + "_"
        ax.plot(t[sel], np.asarray(c[prefix + "tau_ref"])[sel], color="k", linewidth=1.4,
                label="QP reference torque")
        tasks = shares_of(header, joint)
        peak = {n: np.nanmax(np.abs(np.asarray(c[prefix + n])[sel])) for n in tasks}
        for n in sorted(tasks, key=lambda n: -peak[n])[:SHOWN]:
            ax.plot(t[sel], np.asarray(c[prefix + n])[sel], linewidth=0.9, label=n)
        for n, style in (("constraints", ":"), ("h", "--")):
            ax.plot(t[sel], np.asarray(c[prefix + n])[sel], linestyle=style, linewidth=0.9,
                    label=n if n != "h" else "h (gravity, Coriolis)")
        ax.set_title(f"{label}: {joint}", fontsize=9)
        ax.set_ylabel("torque share (N·m)")
        ax.axhline(0.0, color="grey", linewidth=0.5)
        ax.legend(fontsize=7, loc="upper left")
        sub = {k: np.asarray(c[k])[sel] for k in ("time", "unexpected_force", "unexpected_links")
               if k in c}
        unexpected_force_panel(axes[:, j], sub)
    print(save(fig, out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
