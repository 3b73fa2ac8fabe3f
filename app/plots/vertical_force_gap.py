#!/usr/bin/env python3
"""The QP's total vertical contact force against the measured one, per `mcid run` directory
(docs/control.md, "The QP's vertical force against the measured one"): top, Σf_ref,z − Σf_meas,z;
bottom, its part m c̈_z that is the CoM acceleration the QP plans (from the log's com_acc_qp).
Prints, per run, the means over t ≥ T0: the two forces, the gap, m c̈_z, and the integral term's
base z share u_c,z (Σf_ref,z = m (g + c̈_z) + u_c,z, eq. 26).

usage: /usr/bin/python3 app/plots/vertical_force_gap.py OUT.png MASS T0 LABEL=RUN_DIR...
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plt, read_log, run_log, write_figure  # noqa: E402


def main(argv):
    if len(argv) < 5:
        print(__doc__)
        return 2
    out, mass, t0 = argv[1], float(argv[2]), float(argv[3])
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for item in argv[4:]:
        label, run = item.split("=", 1)
        _, c = read_log(run_log(run))
        t = c["time"]
        gap = c["force_qp_z"] - c["force_meas_z"]
        planned = mass * c["com_acc_qp_z"]
        m = t >= t0
        print("%-28s qp %7.1f N  measured %7.1f N  gap %+6.1f N  m*cdd_z %+6.1f N (cdd_z %+.3f m/s^2)"
              "  u_c,z %+5.1f N" % (label, c["force_qp_z"][m].mean(), c["force_meas_z"][m].mean(),
                                   gap[m].mean(), planned[m].mean(), c["com_acc_qp_z"][m].mean(),
                                   c["integral_term_2"][m].mean()))
        k = max(1, int(round(0.02 / np.median(np.diff(t)))))  # 20 ms means: the noise off
        n = len(t) // k * k
        tm = t[:n].reshape(-1, k).mean(axis=1)
        top.plot(tm, gap[:n].reshape(-1, k).mean(axis=1), label=label)
        bottom.plot(tm, planned[:n].reshape(-1, k).mean(axis=1), label=label)
    top.axhline(0.0, color="k", lw=0.5)
    bottom.axhline(0.0, color="k", lw=0.5)
    top.set_ylabel("QP − measured Σf_z (N)")
    bottom.set_ylabel("m · planned c̈_z (N)")
    bottom.set_xlabel("time (s)")
    top.legend(fontsize=8)
    top.set_title("TALOS standing: the QP's vertical force against the soles'")
    return write_figure(fig, out, dpi=110)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
