#!/usr/bin/env python3
"""The centroidal re-plan (issue 10.5) on TALOS's level multi-contact walk (docs/control.md, "The
centroidal reference under the plan clock", "The multi-contact walk"). RUNS holds `mcid run
config/scenarios/multi_contact_walk_level.yaml` directories named MODE_sSEED (`--seed SEED`), MODE
one of (K = controller.params.transitions):
  replan      the shipped multi-contact preset: the re-plan, planned anchors, 50 N touchdowns
  plan        the paper's plan-time reference (the preset before issue 10.5's switch):
              --set K.centroidal_replan.enabled=false
  replan_td   the re-plan anchored at touchdown: --set controller.params.estimator.anchor=touchdown
  replan_10n  the re-plan at 10 N: --set K.contact_force_threshold=10
  plan_10n    the plan-time reference at 10 N: ... and --set K.centroidal_replan.enabled=false
Panels: (a) seed 1, the plan's lag behind wall time (t − τ) with the plan clock's holds;
(b) seed 1, the CoM estimate's error (est − true, x) and the controller's tracking of its
reference (|c_d − ĉ|, xy); (c) the earliest fall of the plan-time reference: the QP's ZMP, the
measured one and the plan's, and the DCM error (y); (d) every seed's final CoM error, falls on top.
Prints, per run: outcome, final errors, the clock's holds (duration, landing contact, its largest
F/T normal force during the hold), and the share of the QP's ZMP modification that the
measured ZMP realises (realised_fraction).

usage: /usr/bin/python3 app/plots/replan_multi_contact.py OUT.png RUNS
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt, read_log, run_log, write_figure  # noqa: E402

MODES = [("plan", "plan-time reference, 50 N (before)"), ("replan", "re-plan, 50 N (the preset)"),
         ("replan_td", "re-plan, touchdown anchors, 50 N"), ("plan_10n", "plan-time reference, 10 N"),
         ("replan_10n", "re-plan, 10 N")]
CONTACTS = ["left_sole", "right_sole", "left_palm", "right_palm"]


def holds(c):
    """(start, end, landing contact, its largest F/T normal force in the hold) per clock hold."""
    t, rate = c["time"], c["plan_clock_rate"]
    held = rate < 1e-9
    out = []
    i = 0
    while i < len(t):
        if not held[i]:
            i += 1
            continue
        j = i
        while j < len(t) and held[j]:
            j += 1
        before = max(0, np.searchsorted(t, t[i] - 0.1))
        landing = [n for n in CONTACTS if c[n + "_enabled"][i] > 0.5 and c[n + "_enabled"][before] < 0.5]
        name = landing[0] if landing else "?"
        force = c[name + "_wrench_meas_fz"][i:j].max() if landing else float("nan")
        out.append((t[i], t[min(j, len(t) - 1)], name, force))
        i = j
    return out


def realised_fraction(c):
    """Median share of the QP's ZMP modification (zmp_qp − zmp_des, where over 3 cm) that the
    measured ZMP shows: ((zmp_meas − zmp_des) · (zmp_qp − zmp_des)) / |zmp_qp − zmp_des|²."""
    mx, my = c["zmp_qp_x"] - c["zmp_des_x"], c["zmp_qp_y"] - c["zmp_des_y"]
    rx, ry = c["zmp_est_x"] - c["zmp_des_x"], c["zmp_est_y"] - c["zmp_des_y"]
    m2 = mx * mx + my * my
    sel = (m2 > 0.03 ** 2) & (c["time"] > 1.0)
    return float(np.median((rx * mx + ry * my)[sel] / m2[sel])) if sel.any() else float("nan")


def summary(run):
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f)


def describe(name, run, c):
    s = summary(run)
    m = s["metrics"]
    e = -1
    est_true = np.hypot(c["com_est_x"][e] - c["true_com_x"][e], c["com_est_y"][e] - c["true_com_y"][e])
    des_est = np.hypot(c["com_des_x"][e] - c["com_est_x"][e], c["com_des_y"][e] - c["com_est_y"][e])
    outcome = "fell at %.2f s" % s["fall_time"] if s["fell"] else (
        "finished" if s["success"] else "missed: " + s["criteria_failure"])
    h = holds(c)
    palm = [x for x in h if "palm" in x[2]]
    print("%-15s %-34s final CoM %.2f cm  est-true %.2f  des-est %.2f  holds %d (palm %d, %.3f-%.3f s,"
          " palm F/T <= %.0f N)  ZMP modification realised %.2f" %
          (name, outcome, 100 * m["final_com_error_xy"], 100 * est_true, 100 * des_est, len(h), len(palm),
           min((b - a for a, b, _, _ in palm), default=0), max((b - a for a, b, _, _ in palm), default=0),
           max((f for _, _, _, f in palm), default=0), realised_fraction(c)))
    return s


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    out, root = argv[1], argv[2]
    runs = {}
    for mode, _ in MODES:
        for seed in range(1, 100):
            d = os.path.join(root, "%s_s%d" % (mode, seed))
            if os.path.isdir(d):
                runs[(mode, seed)] = d
    logs = {}
    for key in sorted(runs, key=lambda k: (k[0], k[1])):
        _, c = read_log(run_log(runs[key]))
        logs[key] = c
        describe("%s_s%d" % key, runs[key], c)
    fig, ax = plt.subplots(2, 2, figsize=(13, 8))
    for mode, label in MODES:
        if (mode, 1) not in logs:
            continue
        c = logs[(mode, 1)]
        t = c["time"]
        ax[0, 0].plot(t, t - c["plan_time"], label=label)
        if mode not in ("plan", "replan", "replan_td"):
            continue
        ax[0, 1].plot(t, 100 * (c["com_est_x"] - c["true_com_x"]), label=label + ": est − true (x)")
        ax[0, 1].plot(t, 100 * np.hypot(c["com_des_x"] - c["com_est_x"], c["com_des_y"] - c["com_est_y"]),
                      lw=0.6, ls="--", label=label + ": |c_d − ĉ|")
    if ("replan", 1) in logs:
        for a, b, name, _ in holds(logs[("replan", 1)]):
            ax[0, 0].axvspan(a, b, color="C0" if "palm" in name else "C3", alpha=0.15, lw=0)
    ax[0, 0].set_title("(a) seed 1: plan lag t − τ (shaded: the holds of the re-plan at 50 N, blue: a palm lands)",
                       fontsize=9)
    ax[0, 0].set_ylabel("t − τ (s)")
    ax[0, 0].legend(fontsize=7)
    ax[0, 1].set_title("(b) seed 1: the CoM estimate's error and the tracking of the reference", fontsize=9)
    ax[0, 1].set_ylabel("cm")
    ax[0, 1].legend(fontsize=6)
    falling = [k for k in sorted(runs) if k[0] == "plan" and summary(runs[k])["fell"]]
    if falling:
        key = min(falling, key=lambda k: summary(runs[k])["fall_time"])
        c = logs[key]
        fall = summary(runs[key])["fall_time"]
        m = (c["time"] > fall - 5.0) & (c["time"] < fall)
        t = c["time"][m]
        for sig, lab in [("zmp_qp_y", "QP's ZMP"), ("zmp_est_y", "measured ZMP"), ("zmp_des_y", "plan's ZMP")]:
            ax[1, 0].plot(t, c[sig][m], label=lab)
        ax[1, 0].plot(t, c["dcm_des_y"][m] - c["dcm_est_y"][m], "k", lw=0.8, label="DCM error ξ_d − ξ̂")
        ph = c["plan_phase"][m]
        for i in np.where(np.diff(ph) != 0)[0]:
            ax[1, 0].axvline(t[i + 1], color="0.6", lw=0.5)
        ax[1, 0].set_title("(c) %s_s%d (falls at %.1f s): y, plan phases" % (key[0], key[1], fall), fontsize=9)
        ax[1, 0].set_ylabel("m")
        ax[1, 0].set_ylim(-0.35, 0.35)
        ax[1, 0].legend(fontsize=7)
    for k, (mode, label) in enumerate(MODES):
        seeds = sorted(s for (md, s) in runs if md == mode)
        ok = [(s, 100 * summary(runs[(mode, s)])["metrics"]["final_com_error_xy"]) for s in seeds
              if not summary(runs[(mode, s)])["fell"]]
        fell = [s for s in seeds if summary(runs[(mode, s)])["fell"]]
        dx = 0.15 * (k - 2)
        ax[1, 1].plot([s + dx for s, _ in ok], [e for _, e in ok], "o", color="C%d" % k,
                      label="%s: %d of %d within 3 cm" % (label, sum(e <= 3.0 for _, e in ok), len(seeds)))
        ax[1, 1].plot([s + dx for s in fell], [4.0] * len(fell), "x", color="C%d" % k, ms=9)
    ax[1, 1].axhline(3.0, color="k", lw=0.5)
    ax[1, 1].text(0.8, 4.15, "fell", fontsize=8)
    ax[1, 1].set_ylim(0, 6.0)
    ax[1, 1].set_xlabel("seed (sensor noise)")
    ax[1, 1].set_ylabel("final CoM error (cm)")
    ax[1, 1].set_title("(d) every seed: final CoM from the plan (criterion 3 cm), falls as ×", fontsize=9)
    ax[1, 1].legend(fontsize=7, loc="upper right")
    for a in ax.flat[:3]:
        a.set_xlabel("time (s)")
    fig.suptitle("TALOS, level multi-contact walk: plan-time reference against the re-plan (issue 10.5)")
    return write_figure(fig, out, dpi=100)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
