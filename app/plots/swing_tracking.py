#!/usr/bin/env python3
"""Swing-foot tracking of a walk, and where its error comes from (issue 12.7; docs/control.md,
"Swing-foot tracking on the flat walk").

Per swing of a sole (its contact disabled until the plan enables it again), from an
`mcid run --out DIR` log:
- trail: the largest |planned - estimated| sole position (and |planned - true|);
- touchdown pitch error: the sole pose task's pitch error (planned - estimated) at the first tick,
  50 or more into the swing, with >= 50 N measured on the sole;
- the split of the vertical error e = z_planned - z_estimated into the QP's part and the plant's.
  With the pose task's acceleration a_asked = Kp e + Kd e' + a_plan (eqs. 17-18, logged as
  `<sole>_pose_acc_des_*`), the QP's planned one a_qp = J alpha_dot + J_dot alpha
  (`<sole>_pose_acc_qp_*`) and the sole's actual one a (the estimated position differentiated
  twice), the error obeys e'' + Kd e' + Kp e = (a_asked - a_qp) + (a_qp - a): the QP not planning
  what the task asks, plus the plant not doing what the QP planned. Filtering each part through
  that second-order system gives its share of the error (the two add up to the error).

usage: /usr/bin/python3 app/plots/swing_tracking.py [--kp KP --kd KD] [--figure OUT.png]
           DIR[=LABEL] ...
--kp/--kd: the feet's pose-task gains of the runs (default 500, 50: Table 2's bipedal column;
flat_walk.yaml uses 1000, 100); one pair for all the runs, or LABEL@KP,KD per run.
"""
import argparse
import sys

import h5py
import numpy as np

FEET = ("left_sole", "right_sole")


def load(run_dir):
    with h5py.File(run_dir + "/log.h5", "r") as f:
        return {k: np.asarray(f[k], dtype=float) for k in f.keys()}


def swings(c, foot):
    """(first, end) tick of each swing that ends inside the log."""
    en = c[foot + "_enabled"] > 0.5
    out, i, n = [], 1, len(en)
    while i < n:
        if en[i - 1] and not en[i]:
            j = i
            while j < n and not en[j]:
                j += 1
            if j < n:
                out.append((i, j))
            i = j
        else:
            i += 1
    return out


def second_order_response(d, dt, kp, kd):
    """e of e'' + kd e' + kp e = d from rest (semi-implicit Euler at the log's dt)."""
    e = np.zeros_like(d)
    x = v = 0.0
    for k in range(len(d)):
        v += dt * (d[k] - kd * v - kp * x)
        x += dt * v
        e[k] = x
    return e


def smooth(x, n):
    return np.convolve(x, np.ones(n) / n, mode="same")


def swing_rows(c, kp, kd):
    t = c["time"]
    dt = t[1] - t[0]
    rows = []
    for foot in FEET:
        z_est = c[foot + "_pos_est_z"]
        a_z = smooth(np.gradient(np.gradient(smooth(z_est, 9), dt), dt), 15)
        for i, j in swings(c, foot):
            sl = slice(i, j)
            des = np.stack([c[foot + "_pos_des_" + a][sl] for a in "xyz"], 1)
            est = np.stack([c[foot + "_pos_est_" + a][sl] for a in "xyz"], 1)
            tru = np.stack([c["true_" + foot + "_" + a][sl] for a in "xyz"], 1)
            k = i + 50
            while k < len(t) and c[foot + "_wrench_meas_fz"][k] < 50.0:
                k += 1
            if k >= len(t):
                continue
            row = dict(foot=foot, start=t[i], end=t[j], touchdown=t[k],
                       trail=np.linalg.norm(des - est, axis=1).max(),
                       trail_true=np.linalg.norm(des - tru, axis=1).max(),
                       pitch_error=abs(c[foot + "_pose_err_ry"][k]),
                       touchdown_height=c["true_" + foot + "_z"][k],
                       residual=np.median(c["residual_" + foot + "_pose"][sl]))
            key = foot + "_pose_acc_"
            if key + "des_z" in c:
                asked, planned = c[key + "des_z"][sl], c[key + "qp_z"][sl]
                e = (c[foot + "_pos_des_z"] - z_est)[sl]
                m = np.argmax(np.abs(e))
                qp_part = second_order_response(asked - planned, dt, kp, kd)
                plant_part = second_order_response(planned - a_z[sl], dt, kp, kd)
                sign = np.sign(e[m]) if e[m] != 0 else 1.0
                row.update(z_error=abs(e[m]), z_qp=sign * qp_part[m], z_plant=sign * plant_part[m],
                           asked_rms=np.sqrt(np.mean(asked ** 2)),
                           planned_rms=np.sqrt(np.mean(planned ** 2)))
            rows.append(row)
    rows.sort(key=lambda r: r["start"])
    return rows


def summary(label, c, rows):
    later = rows[1:]  # the first swing starts from the standing posture
    rng = lambda key, s=100.0: "%.1f-%.1f" % (s * min(r[key] for r in later), s * max(r[key] for r in later))
    text = ("%s: swings %d; trail %s cm (true %s); touchdown pitch error max %.3f rad (median %.3f)"
            % (label, len(rows), rng("trail"), rng("trail_true"),
               max(r["pitch_error"] for r in later), np.median([r["pitch_error"] for r in later])))
    if "z_qp" in later[0]:
        text += ("; vertical error %s cm = QP %s + plant %s; asked %.1f m/s² rms, QP planned %.1f"
                 % (rng("z_error"), rng("z_qp"), rng("z_plant"),
                    np.median([r["asked_rms"] for r in later]),
                    np.median([r["planned_rms"] for r in later])))
    text += "; swing residual median %.1f m/s²" % np.median([r["residual"] for r in later])
    return text


def figure(runs, path, foot="left_sole", swing_index=2):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(4, len(runs), figsize=(4.2 * len(runs), 9), sharex="col", squeeze=False)
    for col, (label, c, kp, kd) in enumerate(runs):
        t = c["time"]
        dt = t[1] - t[0]
        i, j = swings(c, foot)[swing_index]
        sl = slice(max(0, i - 100), min(len(t), j + 150))
        ts = t[sl]
        ax = axes[0, col]
        ax.plot(ts, 100 * c[foot + "_pos_des_z"][sl], label="planned")
        ax.plot(ts, 100 * c[foot + "_pos_est_z"][sl], label="estimated")
        ax.plot(ts, 100 * c["true_" + foot + "_z"][sl], "k-", linewidth=0.6, label="true")
        ax.set_title(label, fontsize=9)
        ax.set_ylabel("sole z (cm)")
        ax = axes[1, col]
        pitch = c["true_" + foot + "_pitch"][sl]
        ax.plot(ts, pitch + c[foot + "_pose_err_ry"][sl], label="planned")
        ax.plot(ts, pitch, "k-", linewidth=0.6, label="true")
        fz = c[foot + "_wrench_meas_fz"][sl]
        on = np.nonzero((fz >= 50.0) & (ts > t[i] + 0.05))[0]
        if len(on):
            ax.axvline(ts[on[0]], color="r", linewidth=0.6, label="first 50 N")
        ax.set_ylabel("sole pitch (rad)")
        ax = axes[2, col]
        z_est = c[foot + "_pos_est_z"]
        a_z = smooth(np.gradient(np.gradient(smooth(z_est, 9), dt), dt), 15)
        ax.plot(ts, c[foot + "_pose_acc_des_z"][sl], label="asked (task)")
        ax.plot(ts, c[foot + "_pose_acc_qp_z"][sl], label="planned (QP)")
        ax.plot(ts, a_z[sl], "k-", linewidth=0.6, label="actual")
        ax.set_ylabel("sole z acc. (m/s²)")
        ax = axes[3, col]
        asked, planned = c[foot + "_pose_acc_des_z"][sl], c[foot + "_pose_acc_qp_z"][sl]
        ax.plot(ts, 100 * (c[foot + "_pos_des_z"] - z_est)[sl], "k-", label="error")
        ax.plot(ts, 100 * second_order_response(asked - planned, dt, kp, kd), label="QP part")
        ax.plot(ts, 100 * second_order_response(planned - a_z[sl], dt, kp, kd), label="plant part")
        ax.set_ylabel("z error (cm)")
        ax.set_xlabel("time (s)")
    for r in range(4):
        axes[r, 0].legend(loc="best", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)
    return path


def main(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--kp", type=float, default=500.0)
    p.add_argument("--kd", type=float, default=50.0)
    p.add_argument("--figure")
    p.add_argument("runs", nargs="+")
    a = p.parse_args(argv)
    runs = []
    for spec in a.runs:
        run_dir, _, label = spec.partition("=")
        kp, kd = a.kp, a.kd
        if "@" in label:
            label, _, gains = label.partition("@")
            kp, kd = (float(g) for g in gains.split(","))
        c = load(run_dir)
        rows = swing_rows(c, kp, kd)
        print(summary(label or run_dir, c, rows))
        runs.append((label or run_dir, c, kp, kd))
    if a.figure:
        print(figure(runs, a.figure))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
