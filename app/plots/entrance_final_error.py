#!/usr/bin/env python3
"""Where the entrance walk's final CoM error comes from, per reference mode (docs/control.md, "Where
the entrance walk's final error comes from": why the plan-time reference ends closer than the re-plan).
RUNS holds the `mcid run` directories of replan_entrance.py's loop (entrance_MODE_yawY).

The summary's final CoM error is |true CoM − com_des| at the last tick (bullet_sim/
run_evaluator.cpp). Split at that tick: true − estimate (the estimator), estimate − com_des (the
tracking the QP and the plant leave), com_des − the plan's final CoM (where the reference ends; the
plan's DCM is its CoM once the plan has stopped). Also, per run: the plan's lateness when it
finishes (wall time − plan time), the last clock hold, and the DCM error ξ̂ − ξ_d through the final
stance (the plan's last two phases, both feet down).

Panels: (a) the final error vectors (x along the walk, y lateral) per mode and the stance soles'
anchor errors; (b) per yaw, the final error and the sizes of its parts; (c) final error against the
plan's lateness at its end; (d) the CoM estimate's error (x) through the walk, every yaw.

usage: /usr/bin/python3 app/plots/entrance_final_error.py OUT.png RUNS [MODE ...]   (default: plan follow)
"""
import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt, read_log, run_log, write_figure  # noqa: E402

LABELS = {"plan": ("plan-time reference", "C0"),
          "follow": ("re-plan, DCM following the clock (shipped)", "C1"),
          "replan": ("re-plan, the pendulum alone", "C3"),
          "support": ("re-plan, ZMP bounded by the support", "C2")}


def holds(c):
    """[(start, end, plan phase)] of the clock's holds (rate 0)."""
    t, held = c["time"], c["plan_clock_rate"] < 1e-9
    edges = np.flatnonzero(np.diff(np.r_[0, held.astype(int), 0]))
    return [(t[a], t[min(b, len(t) - 1)], int(c["plan_phase"][a])) for a, b in zip(edges[::2], edges[1::2])]


def measure(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    _, c = read_log(run_log(d))
    t = c["time"]
    xy = lambda name: np.stack([c[name + "_x"], c[name + "_y"]], axis=1)  # noqa: E731
    true, est, des, plan = xy("true_com"), xy("com_est"), xy("com_des"), xy("dcm_plan")
    e = true[-1] - des[-1]
    done = np.flatnonzero(c["plan_time_left"] <= 1e-9)
    finish = t[done[0]] if done.size else float("nan")
    late = finish - c["plan_time"][done[0]] if done.size else float("nan")
    last_phase = int(c["plan_phase"].max())
    stance = c["plan_phase"] >= last_phase - 1  # "stop: transfer to both feet" and "stop: hold"
    dcm_err = np.hypot(c["dcm_est_x"] - c["dcm_des_x"], c["dcm_est_y"] - c["dcm_des_y"])
    h = holds(c)
    last = h[-1] if h else (float("nan"), float("nan"), -1)
    # eq. 13's anchors: the stance soles' true − estimated position at the end (touchdown anchors
    # carry the estimate's error at each touchdown into the next steps); the rest of the CoM
    # estimate's error is the kinematic chain's and the model's (model error, sole compliance).
    soles = np.mean([[c["true_%s_%s" % (f, a)][-1] - c["%s_pos_est_%s" % (f, a)][-1] for a in "xy"]
                     for f in ("left_sole", "right_sole")], axis=0)
    return dict(
        fell=s["fell"], success=s["success"], final=float(s["metrics"].get("final_com_error_xy", np.nan)),
        e=e, direction=float(np.degrees(np.arctan2(e[1], e[0]))),
        estimate=true[-1] - est[-1], anchors=soles, chain=true[-1] - est[-1] - soles,
        start_estimate=true[np.searchsorted(t, 1.0)] - est[np.searchsorted(t, 1.0)], tracking=est[-1] - des[-1], reference=des[-1] - plan[-1],
        true_to_plan=true[-1] - plan[-1], finish=finish, late=late, run_end=t[-1],
        all_holds=h, holds=len(h), held=float(sum(b - a for a, b, _ in h)), last_hold=last,
        stance_start=float(t[stance][0]) if stance.any() else float("nan"),
        dcm_err_mean=float(dcm_err[stance].mean()) if stance.any() else float("nan"),
        dcm_err_max=float(dcm_err[stance].max()) if stance.any() else float("nan"),
        dcm_err_end=float(dcm_err[-1]),
        series=(t, true - des, true - est, est - des, stance))


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    out, root = argv[1], argv[2]
    modes = argv[3:] or ["plan", "follow"]
    runs = {}
    for d in glob.glob(os.path.join(root, "entrance_*_yaw*")):
        m = re.match(r"entrance_(\w+?)_yaw(-?[0-9.]+)$", os.path.basename(d))
        if m and m.group(1) in modes and os.path.exists(os.path.join(d, "summary.json")):
            runs[(m.group(1), float(m.group(2)))] = measure(d)
    print("mode     yaw     final  dir   | true-est  est-des  des-plan (cm, along the error) | true-plan |"
          " finish  late  holds held | last hold (s, phase)  | DCM err final stance mean/max/end (cm) |"
          " true-est = soles' anchors + chain (x, y cm)")
    for (mode, yaw), r in sorted(runs.items()):
        u = r["e"] / max(np.linalg.norm(r["e"]), 1e-12)
        a, b, h = r["last_hold"]
        print("%-7s %+.3f %s %5.2f %+5.0f° | %+6.2f  %+6.2f  %+6.2f | %5.2f | %6.2f %5.2f %3d %5.2f | %5.2f–%5.2f (%2d)"
              " | %.2f / %.2f / %.2f | (%+.2f, %+.2f) + (%+.2f, %+.2f)" % (
                  mode, yaw, "x" if r["fell"] else " ", 100 * r["final"], r["direction"],
                  100 * r["estimate"] @ u, 100 * r["tracking"] @ u, 100 * r["reference"] @ u,
                  100 * np.linalg.norm(r["true_to_plan"]), r["finish"], r["late"], r["holds"], r["held"],
                  a, b, h, 100 * r["dcm_err_mean"], 100 * r["dcm_err_max"], 100 * r["dcm_err_end"],
                  *(100 * r["anchors"]), *(100 * r["chain"])))
    for mode in modes:
        ok = [r for (m, _), r in runs.items() if m == mode and not r["fell"]]
        if not ok:
            continue
        med = lambda f: np.median([f(r) for r in ok])  # noqa: E731
        print("%-7s median of %d standing: final %.2f cm; |true−est| %.2f, |est−des| %.2f, |des−plan| %.2f,"
              " |true−plan| %.2f cm; late %.2f s; held %.2f s; DCM err stance mean %.2f cm, end %.2f cm; "
              "final error x %+.2f, y %+.2f cm" % (
                  mode, len(ok), 100 * med(lambda r: r["final"]), 100 * med(lambda r: np.linalg.norm(r["estimate"])),
                  100 * med(lambda r: np.linalg.norm(r["tracking"])), 100 * med(lambda r: np.linalg.norm(r["reference"])),
                  100 * med(lambda r: np.linalg.norm(r["true_to_plan"])), med(lambda r: r["late"]),
                  med(lambda r: r["held"]), 100 * med(lambda r: r["dcm_err_mean"]),
                  100 * med(lambda r: r["dcm_err_end"]), 100 * med(lambda r: r["e"][0]),
                  100 * med(lambda r: r["e"][1])))
        print("%-7s median: soles' anchors at the end (%+.2f, %+.2f) cm, |.| %.2f; chain (%+.2f, %+.2f) cm; "
              "the estimate at 1 s (%+.2f, %+.2f) cm" % (
                  mode, 100 * med(lambda r: r["anchors"][0]), 100 * med(lambda r: r["anchors"][1]),
                  100 * med(lambda r: np.linalg.norm(r["anchors"])), 100 * med(lambda r: r["chain"][0]),
                  100 * med(lambda r: r["chain"][1]), 100 * med(lambda r: r["start_estimate"][0]),
                  100 * med(lambda r: r["start_estimate"][1])))
    if len(modes) == 2:
        a = [100 * r["final"] for (m, _), r in runs.items() if m == modes[0] and not r["fell"]]
        b = [100 * r["final"] for (m, _), r in runs.items() if m == modes[1] and not r["fell"]]
        print("final error, %s against %s: Mann-Whitney U %.1f of %d, two-sided p %.2f (permutations)" % (
            modes[0], modes[1], *rank_test(a, b)))

    fig, ax = plt.subplots(2, 2, figsize=(13, 9))
    yaws = sorted(set(k[1] for k in runs))
    for i, mode in enumerate(modes):
        label, col = LABELS.get(mode, (mode, "k"))
        ok = sorted(k for k in runs if k[0] == mode and not runs[k]["fell"])
        if not ok:
            continue
        e = np.array([100 * runs[k]["e"] for k in ok]).reshape(-1, 2)
        ax[0, 0].plot(e[:, 0], e[:, 1], "o", color=col, label="%s (%d standing; median %.2f cm)" % (
            label, len(ok), np.median(np.hypot(e[:, 0], e[:, 1]))))
        anchors = np.array([100 * runs[k]["anchors"] for k in ok])
        ax[0, 0].plot(anchors[:, 0], anchors[:, 1], "^", color=col, mfc="none",
                      label="%s: the soles' anchors, true − est" % mode)
        ax[1, 0].plot([runs[k]["late"] for k in ok], [100 * runs[k]["final"] for k in ok], "o", color=col,
                      label=label)
        x = np.array([yaws.index(k[1]) for k in ok]) + (i - (len(modes) - 1) / 2) * 0.3
        for name, marker, value in (("final error", "o", lambda r: r["final"]),
                                    ("|true − est|, the estimate", "^", lambda r: np.linalg.norm(r["estimate"])),
                                    ("|est − com_des|, the tracking", "v", lambda r: np.linalg.norm(r["tracking"])),
                                    ("|com_des − plan|, the reference", "s", lambda r: np.linalg.norm(r["reference"]))):
            ax[0, 1].plot(x, [100 * value(runs[k]) for k in ok], marker, color=col,
                          mfc=col if marker == "o" else "none", ms=5, label="%s: %s" % (mode, name))
        for k in ok:
            t, _, est_err, _, _ = runs[k]["series"]
            ax[1, 1].plot(t, 100 * est_err[:, 0], color=col, lw=0.5, alpha=0.5)
        grid = runs[ok[0]]["series"][0]
        ax[1, 1].plot(grid, 100 * np.median([np.interp(grid, runs[k]["series"][0], runs[k]["series"][2][:, 0])
                                             for k in ok], axis=0), color=col, lw=2, label=label + ": median")
    chain = 100 * np.median([np.linalg.norm(r["chain"]) for r in runs.values() if not r["fell"]])
    ax[0, 0].plot(*(100 * np.median([r["chain"] for r in runs.values() if not r["fell"]], axis=0)), "k*", ms=10,
                  label="the chain's part of true − est (every run)")
    ax[0, 0].axhline(0, color="0.7", lw=0.5)
    ax[0, 0].axvline(0, color="0.7", lw=0.5)
    ax[0, 0].set_aspect("equal", adjustable="datalim")
    ax[0, 0].set_title("(a) final CoM error, true − com_des at 18 s (o), and the soles' touchdown anchors'\n"
                       "error at 18 s (^); true − est = anchors + chain (*) (cm)", fontsize=9)
    ax[0, 0].set_xlabel("x, along the walk (cm)")
    ax[0, 0].set_ylabel("y, lateral (cm)")
    ax[0, 0].legend(fontsize=6)
    ax[0, 1].axhline(chain, color="0.5", lw=0.8, ls=":")
    ax[0, 1].set_xticks(np.arange(len(yaws)))
    ax[0, 1].set_xticklabels(["%g" % y for y in yaws], rotation=60, fontsize=7)
    ax[0, 1].set_title("(b) per initial yaw (standing runs): the final error and its parts at 18 s (cm;\n"
                       "dotted: the chain's part, %.2f cm in every run)" % chain, fontsize=9)
    ax[0, 1].set_xlabel("initial yaw (deg)")
    ax[0, 1].set_ylabel("cm")
    ax[0, 1].legend(fontsize=6, ncol=2)
    ax[1, 0].set_title("(c) final error against the plan's lateness when it finishes", fontsize=9)
    ax[1, 0].set_xlabel("wall time − plan time at the plan's end (s)")
    ax[1, 0].set_ylabel("final CoM error (cm)")
    ax[1, 0].legend(fontsize=7)
    ax[1, 1].set_title("(d) the CoM estimate's error, true − est, x (cm): every standing yaw (thin)\n"
                       "and the median (thick)", fontsize=9)
    ax[1, 1].set_xlabel("t (s)")
    ax[1, 1].set_ylabel("cm")
    ax[1, 1].axhline(0, color="0.7", lw=0.5)
    ax[1, 1].legend(fontsize=7)
    return write_figure(fig, out)


def rank_test(a, b, permutations=20000, seed=1):
    """Mann-Whitney U of a against b and its two-sided permutation p-value."""
    a, b = np.asarray(a), np.asarray(b)
    u = lambda x, y: float(sum((xi > y).sum() + 0.5 * (xi == y).sum() for xi in x))  # noqa: E731
    u0, n = u(a, b), len(a) * len(b)
    pooled, rng, hits = np.r_[a, b], np.random.default_rng(seed), 0
    for _ in range(permutations):
        p = rng.permutation(pooled)
        hits += abs(u(p[:len(a)], p[len(a):]) - n / 2) >= abs(u0 - n / 2) - 1e-9
    return u0, n, hits / permutations


if __name__ == "__main__":
    sys.exit(main(sys.argv))
