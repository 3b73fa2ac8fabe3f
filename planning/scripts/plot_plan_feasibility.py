#!/usr/bin/env python3
"""Per-phase feasibility of section 5.2's plans (docs/control.md, "Section 5.2: per-phase feasibility").

Reads `mcid cfr --plan PLAN --robot ROBOT --limit-margin 0.1 --json` outputs and draws, per phase
(at the phase end), the worst joint-torque ratio |tau_j| / tau_max_j at the plan's own wrenches and at
the best wrenches that keep its vertical ratios (the minimax LP), the worst wrist ratio, and the
planned CoM's margin inside the torque-limited CoM feasible region.

  python3 planning/scripts/plot_plan_feasibility.py OUT.png LABEL=FILE.json [LABEL=FILE.json ...]
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def is_wrist(name):
    # TALOS's arm_*_5/6/7 and JVRC-1's *_WRIST_*: the joints between forearm and palm.
    return any(name.startswith(f"arm_{s}_{k}") for s in ("left", "right") for k in (5, 6, 7)) or "WRIST" in name


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for arg in sys.argv[2:]:
        label, path = arg.split("=", 1)
        doc = json.load(open(path))
        names = doc["joint_names"]
        wrists = [j for j, n in enumerate(names) if is_wrist(n)]
        t, best, planned, wrist_best, margin = [], [], [], [], []
        for p in doc["phases"]:
            r = p["robot"]
            t.append(p["start"] + p["duration"])
            best.append(r["best"]["worst_ratio"] if r["best"]["valid"] else float("nan"))
            planned.append(r["planned"]["worst_ratio"])
            wrist_best.append(max(r["best"]["ratios"][j] for j in wrists) if r["best"]["valid"] else float("nan"))
            margin.append(r["com_margin"])
        line, = axes[0].step(t, best, where="pre", label=f"{label}: best wrenches (LP)")
        axes[0].step(t, planned, where="pre", ls="--", color=line.get_color(), label=f"{label}: plan's wrenches")
        axes[1].step(t, wrist_best, where="pre", color=line.get_color(), label=label)
        axes[2].step(t, [100 * m for m in margin], where="pre", color=line.get_color(), label=label)
    for ax in axes[:2]:
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_yscale("log")
    axes[0].set_ylabel("worst |τ| / τ_max")
    axes[0].set_title("Joint torques at each phase's end posture (stance IK)")
    axes[1].set_ylabel("worst wrist |τ| / τ_max\n(best wrenches)")
    axes[2].set_ylabel("planned CoM margin\nin the torque-limited CFR (cm)")
    axes[2].set_xlabel("plan time (s), phase ends")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main()
