#!/usr/bin/env python3
"""Push-recovery curves of a campaign: the largest impulse survived against push direction.

usage: /usr/bin/python3 app/plots/plot_campaign.py DIR STUDY...
Reads DIR/runs.jsonl (written by `mcid campaign`), writes DIR/push_recovery_<STUDY>.png for each
study (one push per run) and DIR/push_recovery.png with every study's curve. Directions are
binned in 30° sectors (0° = +x, forward; 90° = +y, left); per sector the curve is the largest
impulse of a run that did not fall (sectors without one are left out), and the crosses are the
smallest impulse of a run that fell.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SECTOR_DEG = 30.0


def read_runs(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def sectors(runs, study):
    """Per sector centre (deg): (largest survived impulse, smallest fallen impulse)."""
    n = int(round(360.0 / SECTOR_DEG))
    survived = [None] * n  # None: no run survived a push in that sector
    fell = [math.inf] * n
    count = 0
    for r in runs:
        if r["study"] != study or not r.get("finished") or len(r["pushes"]) != 1:
            continue
        p = r["pushes"][0]
        k = int(((p["direction_deg"] % 360.0) + SECTOR_DEG / 2) // SECTOR_DEG) % n
        count += 1
        if r["summary"].get("fell"):
            fell[k] = min(fell[k], p["impulse"])
        else:
            survived[k] = p["impulse"] if survived[k] is None else max(survived[k], p["impulse"])
    return [k * SECTOR_DEG for k in range(n)], survived, fell, count


def draw(ax, centres, survived, fell, label, colour):
    # The curve joins the sectors that have a survived push (closed when all of them have one).
    points = [(math.radians(c), v) for c, v in zip(centres, survived) if v is not None]
    if len(points) == len(centres):
        points.append(points[0])
    if points:
        ax.plot([p[0] for p in points], [p[1] for p in points], "-o", color=colour,
                label=label + ": largest survived")
    xs = [math.radians(c) for c, f in zip(centres, fell) if math.isfinite(f)]
    ys = [f for f in fell if math.isfinite(f)]
    if xs:
        ax.plot(xs, ys, "x", color=colour, markersize=9, label=label + ": smallest fallen")


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, studies = argv[1], argv[2:]
    runs = read_runs(os.path.join(out, "runs.jsonl"))
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]
    combined = plt.figure(figsize=(7, 7))
    cax = combined.add_subplot(projection="polar")
    for i, study in enumerate(studies):
        centres, survived, fell, count = sectors(runs, study)
        colour = colours[i % len(colours)]
        fig = plt.figure(figsize=(6, 6))
        ax = fig.add_subplot(projection="polar")
        draw(ax, centres, survived, fell, study, colour)
        ax.set_title(f"push recovery: {study} ({count} runs)\nimpulse N·s, 0° = forward, 90° = left")
        ax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.15), fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"push_recovery_{study}.png"), dpi=110)
        plt.close(fig)
        draw(cax, centres, survived, fell, study, colour)
    cax.set_title("push recovery: largest survived impulse (N·s) against direction")
    cax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.2), fontsize=8)
    combined.tight_layout()
    combined.savefig(os.path.join(out, "push_recovery.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
