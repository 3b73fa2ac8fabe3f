#!/usr/bin/env python3
"""The anti-windup's two modes side by side (issue 10.9, docs/control.md "The anti-windup").

usage: /usr/bin/python3 app/plots/antiwindup_comparison.py [--mcid build/app/mcid]
                        [--out docs/figures] [--runs runs/antiwindup] [--set K=V]...
                        [--only NAME]...

Runs each scenario below with `anti_windup.rescale_velocity_error` = true ("s_rescaling": u_c and
s scaled by 1/eps, alpha_r <- alpha + s/eps) and = false ("paper": u_c/eps only, eqs. 27-29 as
written), prints a Markdown
table of the outcomes and of the anti-windup's activity (from each summary.json), and writes
OUT/antiwindup_<scenario>.png: eps, the integral term's joint norm |u_c| and the velocity error
|s| over time, both modes.
"""
import argparse
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import read_log, run_log  # noqa: E402  (log.h5, the default, or log.csv)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODES = {"s_rescaling": "true", "paper": "false"}  # label: rescale_velocity_error
# name, scenario file, extra arguments, figure
SCENARIOS = (
    ("walk", "flat_walk.yaml", [], True),
    ("walk_push_60N", "flat_walk.yaml", ["--push", "base_link,6,0.1,0,60,0"], False),
    ("stand_push_300N", "stand.yaml", ["--duration", "10", "--push", "base_link,5,0.1,0,300,0"],
     False),
    ("stand_push_325N_fwd", "stand.yaml",
     ["--duration", "10", "--push", "base_link,5,0.1,325,0,0"], False),
    ("quadruple", "stand_multi_contact.yaml", [], True),
    ("quadruple_push_400N", "stand_multi_contact.yaml",
     ["--duration", "8", "--push", "base_link,4,0.1,0,400,0"], False),
)
METRICS = ("final_com_error_xy", "max_base_drift", "antiwindup_fraction",
           "antiwindup_epsilon_mean", "antiwindup_epsilon_max")


def read_columns(run_dir, names):
    """The signals `names` (those the log has) of a run directory's log (log.h5 or log.csv)."""
    _, columns = read_log(run_log(run_dir))
    return {n: columns[n] for n in names if n in columns}


def run(mcid, runs, name, scenario, extra, mode, sets):
    out = os.path.join(runs, name + "_" + mode)
    cmd = [mcid, "run", os.path.join(ROOT, "config", "scenarios", scenario), "--out", out,
           "--set", "controller.params.anti_windup.rescale_velocity_error=" + MODES[mode]] + extra
    for kv in sets:
        cmd += ["--set", kv]
    print(" ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return out, json.load(f)


def figure(name, dirs, out):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for mode, d in dirs.items():
        c = read_columns(d,
                         ("time", "antiwindup_factor", "integral_joint_norm",
                          "velocity_error_norm"))
        t = c["time"]
        axes[0].plot(t, c["antiwindup_factor"], linewidth=0.6, label=mode)
        axes[1].plot(t, c["integral_joint_norm"], linewidth=0.6, label=mode)
        if "velocity_error_norm" in c:
            axes[2].plot(t, c["velocity_error_norm"], linewidth=0.6, label=mode)
    axes[0].set_ylabel("eps (eq. 28)")
    axes[0].set_yscale("log")
    axes[1].set_ylabel("|u_c| joints (N m)")
    axes[2].set_ylabel("|s| joints (rad/s)")
    axes[2].set_yscale("log")
    axes[2].set_xlabel("time (s)")
    for ax in axes:
        ax.legend(loc="best")
    fig.suptitle("anti-windup: " + name)
    fig.tight_layout()
    path = os.path.join(out, "antiwindup_" + name + ".png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mcid", default=os.path.join(ROOT, "build", "app", "mcid"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "figures"))
    parser.add_argument("--runs", default=os.path.join("runs", "antiwindup"))
    parser.add_argument("--set", action="append", default=[], metavar="K=V",
                        help="passed to every mcid run (e.g. a scenario or preset key)")
    parser.add_argument("--only", action="append", default=[], metavar="NAME",
                        help="run only these scenarios of the table (e.g. quadruple)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    print("| scenario | mode | outcome | final CoM xy (cm) | max drift (cm) | active ticks | "
          "mean eps | max eps |")
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for name, scenario, extra, plot in SCENARIOS:
        if args.only and name not in args.only:
            continue
        dirs = {}
        for mode in MODES:
            d, s = run(args.mcid, args.runs, name, scenario, extra, mode, args.set)
            dirs[mode] = d
            m = s["metrics"]
            outcome = ("fell at %.2f s" % s["fall_time"]) if s["fell"] else (
                "success" if s["success"] else "missed: " + s["criteria_failure"])
            print("| %s | %s | %s | %.2f | %.2f | %.1f %% | %.2f | %.1f |" % (
                name, mode, outcome, 100 * m.get("final_com_error_xy", float("nan")),
                100 * m.get("max_base_drift", float("nan")),
                100 * m.get("antiwindup_fraction", float("nan")),
                m.get("antiwindup_epsilon_mean", float("nan")),
                m.get("antiwindup_epsilon_max", float("nan"))))
            sys.stdout.flush()
        if plot:
            print("  figure: " + figure(name, dirs, args.out), file=sys.stderr)


if __name__ == "__main__":
    main()
