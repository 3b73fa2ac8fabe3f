#!/usr/bin/env python3
"""The entrance walk and JVRC-1's flat walk under the four centroidal references (issue 10.5;
docs/control.md, "The entrance walk under the re-plan", "JVRC-1's walk under the re-plan"). RUNS
holds `mcid run` directories (K = controller.params.transitions.centroidal_replan):
  entrance_follow_yawY   config/scenarios/entrance_walk.yaml --set initial_state.yaw_deg=Y (as shipped:
                         the re-plan with the DCM following the clock)
  entrance_plan_yawY     ... --set K.enabled=false (the plan-time reference)
  entrance_replan_yawY   ... --set K.dcm_follows_clock=false (the re-plan, the pendulum alone)
  entrance_support_yawY  ... --set K.dcm_follows_clock=false --set K.support_bound=true
  jvrc1_follow, jvrc1_plan, jvrc1_replan   config/scenarios/jvrc1/flat_walk.yaml on the ideal plant,
                         as shipped (the DCM following the clock), --set K.enabled=false,
                         --set K.dcm_follows_clock=false
Panels: (a) entrance, yaw 0: how far the reference's DCM leads the plan's at the clock's time (x),
the shipped run's clock holds shaded, the first post hit marked; (b) entrance, yaw 0: the left sole's
lateral placement error (true − plan) around the post hits; (c) every yaw: the first left landing after
the right post's hit, inward error, finished (o) or fell (x); (d) JVRC-1: the CoM estimate's error (y)
with the clock's catch-ups marked by the landing sole's height.
Prints, per run: outcome, the first post hit, the right post's (time, plan phase), the landing's error, the time and depth of
the reference's ZMP outside the loaded sole, the DCM lead, and the catch-ups.

usage: /usr/bin/python3 app/plots/replan_entrance.py OUT.png RUNS
"""
import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt, read_log, run_log, write_figure  # noqa: E402

MODES = [("follow", "re-plan, the DCM following the clock (shipped)", "C1"),
         ("plan", "plan-time reference", "C0"), ("replan", "re-plan, the pendulum alone", "C3"),
         ("support", "re-plan, the pendulum alone, ZMP bounded by the support", "C2")]
ORDER = {m: i for i, (m, _, _) in enumerate(MODES)}


def summary(run):
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f)


def post_hit(s, post="entrance_post"):
    """When a link first meets `post` (any post by default; the right one: entrance_post_right)."""
    times = [u["first_time"] for u in s["unexpected_contacts"] if any(post in o for o in u["obstacles"])]
    return min(times) if times else float("nan")


def measures(s, c, half_width):
    """The figures the slow tests hold (WbcBulletSlow.OnTheEntranceTheReplanWithTheDcmHeld...)."""
    t = c["time"]
    hit = post_hit(s, "entrance_post_right")
    k = np.searchsorted(t, hit) if np.isfinite(hit) else len(t)
    phase = int(c["plan_phase"][k]) if k < len(t) else -1
    en = c["left_sole_enabled"] > 0.5
    rises = np.where(en[1:] & ~en[:-1])[0] + 1
    rises = rises[t[rises] > hit] if np.isfinite(hit) else rises[:0]
    landing, error = float("nan"), float("nan")
    if len(rises):
        landing = t[rises[0]]
        j = min(len(t) - 1, np.searchsorted(t, landing + 0.2))
        error = c["true_left_sole_y"][j] - c["left_sole_pos_des_y"][j]
    aL, aR = c["left_sole_activation"], c["right_sole_activation"]
    left, right = (aL >= 0.99) & (aR <= 0.0), (aR >= 0.99) & (aL <= 0.0)
    fx = np.where(left, c["left_sole_pos_des_x"], c["right_sole_pos_des_x"])
    fy = np.where(left, c["left_sole_pos_des_y"], c["right_sole_pos_des_y"])
    out = np.maximum(np.abs(c["zmp_des_x"] - fx) - 0.10, np.abs(c["zmp_des_y"] - fy) - half_width)
    alone = left | right
    dt = np.median(np.diff(t))
    standing = t < (s["fall_time"] - 0.5 if s["fell"] else np.inf)  # the lead of a falling body means nothing
    return dict(first_hit=post_hit(s), hit=hit, phase=phase, landing=landing, error=error,
                outside=float(((out > 0) & alone).sum() * dt),
                max_outside=float(out[alone].max()) if alone.any() else float("nan"),
                lead=float((c["dcm_des_x"] - c["dcm_plan_x"])[standing].max()))


def holds(c):
    t, held = c["time"], c["plan_clock_rate"] < 1e-9
    edges = np.flatnonzero(np.diff(np.r_[0, held.astype(int), 0]))
    return [(t[a], t[min(b, len(t) - 1)]) for a, b in zip(edges[::2], edges[1::2])]


def catch_ups(c, until=np.inf):
    """(time, rate, the higher sole frame's height) at each catch-up's start."""
    t, r = c["time"], c["plan_clock_rate"]
    on = np.where((r[1:] > 1 + 1e-6) & (r[:-1] <= 1 + 1e-6))[0] + 1
    return [(t[k], r[k], max(c["true_left_sole_z"][k], c["true_right_sole_z"][k]))
            for k in on if t[k] < until]


def outcome(s):
    return "fell at %.2f s" % s["fall_time"] if s["fell"] else (
        "finished %.2f cm" % (100 * s["metrics"]["final_com_error_xy"]) if s["success"]
        else "missed: " + s["criteria_failure"])


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    out, root = argv[1], argv[2]
    entrance = {}
    for d in glob.glob(os.path.join(root, "entrance_*_yaw*")):
        m = re.match(r"entrance_(\w+?)_yaw(-?[0-9.]+)$", os.path.basename(d))
        if m and os.path.exists(os.path.join(d, "summary.json")):
            entrance[(m.group(1), float(m.group(2)))] = d
    fig, ax = plt.subplots(2, 2, figsize=(13, 8))
    results = {}
    for key in sorted(entrance, key=lambda k: (ORDER.get(k[0], 9), k[1])):
        s = summary(entrance[key])
        _, c = read_log(run_log(entrance[key]))
        r = measures(s, c, 0.05)
        r["fell"] = s["fell"]
        r["success"] = s["success"]
        results[key] = r
        print("entrance %-8s yaw %+.3f  %-20s first post hit %.2f s, right post %.2f s (phase %d), next left"
              " landing %+.1f cm, ZMP outside the loaded sole %.2f s (max %+.1f cm), DCM lead %.1f cm" %
              (key[0], key[1], outcome(s), r["first_hit"], r["hit"], r["phase"], 100 * r["error"], r["outside"],
               100 * r["max_outside"], 100 * r["lead"]))
        if key[1] != 0.0:
            continue
        t = c["time"]
        if key[0] != "plan":
            ax[0, 0].plot(t, 100 * (c["dcm_des_x"] - c["dcm_plan_x"]), color=dict(
                (m, col) for m, _, col in MODES)[key[0]], label=dict((m, lab) for m, lab, _ in MODES)[key[0]])
        if key[0] == "follow":
            for a, b in holds(c):
                ax[0, 0].axvspan(a, b, color="0.8", lw=0)
        col = dict((m, col) for m, _, col in MODES)[key[0]]
        sel = (t > 8.5) & (t < 12.0)
        ax[0, 1].plot(t[sel], 100 * (c["true_left_sole_y"] - c["left_sole_pos_des_y"])[sel], color=col,
                      label=dict((m, lab) for m, lab, _ in MODES)[key[0]])
        if np.isfinite(r["first_hit"]):
            ax[0, 1].axvline(r["first_hit"], color=col, ls=":", lw=1)
            ax[0, 0].axvline(r["first_hit"], color=col, ls=":", lw=1)
    ax[0, 0].set_title("(a) entrance, yaw 0: reference DCM − plan's DCM at τ, x\n(grey: the shipped run's clock holds; "
                       "dotted: first post hit)", fontsize=9)
    ax[0, 0].set_ylabel("ξ_d − ξ_plan(τ) (cm)")
    ax[0, 0].set_ylim(-5, 15)
    ax[0, 0].legend(fontsize=7)
    ax[0, 1].set_title("(b) entrance, yaw 0: left sole, true − planned y\n(dotted: first post hit)", fontsize=9)
    ax[0, 1].set_ylabel("cm")
    ax[0, 1].legend(fontsize=7)
    yaws = sorted(set(k[1] for k in results))
    for mode, label, col in MODES:
        keys = sorted(k for k in results if k[0] == mode)
        if not keys:
            continue
        err = np.array([100 * results[k]["error"] for k in keys])
        fell = np.array([results[k]["fell"] for k in keys])
        success = np.array([results[k]["success"] for k in keys])
        x = np.array([yaws.index(k[1]) for k in keys])
        ax[1, 0].plot(x[~fell], err[~fell], "o", color=col, label="%s: %d of %d finish" % (
            label, success.sum(), len(fell)))
        ax[1, 0].plot(x[fell], err[fell], "x", color=col, ms=8)
    ax[1, 0].set_xticks(np.arange(len(yaws)))
    ax[1, 0].set_xticklabels(["%g" % y for y in yaws], rotation=60, fontsize=7)
    ax[1, 0].set_title("(c) each initial yaw: the first left landing after the right post's hit,\ntrue − planned y "
                       "(o: finished, x: fell)", fontsize=9)
    ax[1, 0].set_xlabel("initial yaw (deg)")
    ax[1, 0].set_ylabel("cm")
    ax[1, 0].set_ylim(-5.6, 0.6)
    ax[1, 0].legend(fontsize=7, loc="lower center", ncol=2)
    for name, label, col in [("jvrc1_follow", "JVRC-1, re-plan, the DCM following the clock (shipped)", "C1"),
                             ("jvrc1_plan", "JVRC-1, plan-time reference", "C0"),
                             ("jvrc1_replan", "JVRC-1, re-plan, the pendulum alone", "C3")]:
        d = os.path.join(root, name)
        if not os.path.exists(os.path.join(d, "summary.json")):
            continue
        s = summary(d)
        _, c = read_log(run_log(d))
        t = c["time"]
        end = s["fall_time"] - 0.3 if s["fell"] else t[-1]
        sel = t < end
        err = np.hypot(c["com_est_x"] - c["true_com_x"], c["com_est_y"] - c["true_com_y"])
        ax[1, 1].plot(t[sel], 100 * err[sel], color=col, label=label + " (" + outcome(s) + ")")
        ups = catch_ups(c, end)
        for tc, rate, h in ups:
            ax[1, 1].annotate("%.1f cm up, ×%.1f" % (100 * h, rate), (tc, 100 * np.interp(tc, t, err)),
                              fontsize=7, color=col, xytext=(-40, 12), textcoords="offset points",
                              arrowprops=dict(arrowstyle="->", color=col, lw=0.6))
        print("%-13s %-20s catch-ups %s; largest |est − true CoM| before 10.9 s %.2f cm, holds %d" % (
            name, outcome(s), ", ".join("%.2f s ×%.2f, sole %.1f cm up" % (a, b, 100 * h) for a, b, h in ups)
            or "none", 100 * err[t < 10.9].max(), len(holds(c))))
    ax[1, 1].set_title("(d) JVRC-1 flat walk, ideal plant: |estimated − true CoM|\n(arrows: early "
                       "touchdowns: the landing sole's height, the clock's rate)", fontsize=9)
    ax[1, 1].set_xlabel("t (s)")
    ax[1, 1].set_ylabel("cm")
    ax[1, 1].legend(fontsize=7, loc="upper left")
    return write_figure(fig, out)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
