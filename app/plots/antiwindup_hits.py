#!/usr/bin/env python3
"""The anti-windup during unexpected contacts (issue 12.5), per contact episode of one `mcid run`:
its start, length and peak force, eq. 28's ε (max, mean) and the largest integral terms (base
angular and linear, joints) over it, then ε on the hit ticks against the other ticks
(docs/control.md, "The scaffold walk"). Episodes are the log's `unexpected_links` > 0, merged
over gaps shorter than 20 ms.

usage: /usr/bin/python3 app/plots/antiwindup_hits.py RUN_DIR
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import read_log, run_log  # noqa: E402

GAP_TICKS = 20


def episodes(hit):
    out, i, n = [], 0, len(hit)
    while i < n:
        if not hit[i]:
            i += 1
            continue
        j = i
        while j < n and (hit[j] or hit[j:j + GAP_TICKS].any()):
            j += 1
        out.append((i, j))
        i = j
    return out


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    _, log = read_log(run_log(argv[1]))
    t, eps = log["time"], log["antiwindup_factor"]
    hit = log["unexpected_links"] > 0
    term = lambda i: log[f"integral_term_{i}"]  # noqa: E731
    angular = np.sqrt(term(3) ** 2 + term(4) ** 2 + term(5) ** 2)
    linear = np.sqrt(term(0) ** 2 + term(1) ** 2 + term(2) ** 2)
    joints = np.abs(np.array([v for k, v in log.items() if k.startswith("integral_term_")
                              and int(k.rsplit("_", 1)[1]) >= 6]))
    print("from (s)  lasts (s)  peak (N)  eps max  eps mean  |u_B,ang| max (N.m)  |u_B,lin| max (N)  joint |u| max (N.m)")
    for i, j in episodes(hit):
        print(f"{t[i]:8.2f}  {t[j - 1] - t[i]:9.2f}  {log['unexpected_force'][i:j].max():8.0f}  "
              f"{eps[i:j].max():7.2f}  {eps[i:j].mean():8.3f}  {angular[i:j].max():20.1f}  "
              f"{linear[i:j].max():17.0f}  {joints[:, i:j].max():19.1f}")
    if hit.any():
        print(f"hit ticks {hit.sum()}: eps mean {eps[hit].mean():.3f}, max {eps[hit].max():.2f}; "
              f"other ticks {(~hit).sum()}: eps mean {eps[~hit].mean():.3f}, max {eps[~hit].max():.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
