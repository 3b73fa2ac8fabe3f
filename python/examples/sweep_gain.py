#!/usr/bin/env python3
"""Sweep one gain of a scenario and plot how the robot responds: mcid from Python.

By default: TALOS standing with the paper's whole-body controller, pushed sideways at the waist
after 1 s, for several values of the torque law's λ (K = λ diag(M), section 5). For each value
it runs the closed loop in Bullet (mcid.run), reads the base's sideways motion from the log
and plots it, with the summary's peak drift per value.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/sweep_gain.py --png sweep.png
    ... --scenario config/scenarios/stand_hold.yaml --key controller.kp_per_effort --values 5,10,20
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import mcid  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=os.path.join(mcid.data_root(), "config", "scenarios",
                                                           "stand.yaml"))
    parser.add_argument("--key", default="controller.params.torque_law.lambda",
                        help="the scalar to sweep, as for `mcid run --set KEY=VALUE`")
    parser.add_argument("--values", default="0.5,2,8", help="comma-separated values")
    parser.add_argument("--duration", type=float, default=3.0, help="simulated seconds per run")
    parser.add_argument("--push", default="base_link,1.0,0.1,0,150,0",
                        help="LINK,T0,DT,FX,FY,FZ (as `mcid run --push`); '' for none")
    parser.add_argument("--png", default="sweep_gain.png")
    args = parser.parse_args()

    values = [float(v) for v in args.values.split(",")]
    pushes = [args.push] if args.push else []
    fig, (ax_y, ax_peak) = plt.subplots(1, 2, figsize=(11, 4))
    peaks = []
    print(f"{args.key:>40}  success  max base drift (m)  real-time factor")
    for value in values:
        r = mcid.run(args.scenario, {args.key: value}, duration=args.duration, pushes=pushes)
        t, y = r.log["time"], r.log["base_y"]
        peak = r.summary["metrics"].get("max_base_drift", float("nan"))
        peaks.append(peak)
        rtf = r.summary["metrics"].get("real_time_factor", float("nan"))
        print(f"{value:>40g}  {str(r.success):>7}  {peak:>18.4f}  {rtf:>16.2f}")
        ax_y.plot(t, y - y[0], label=f"{value:g}" + ("" if r.success else " (failed)"))
    ax_y.set_xlabel("time (s)")
    ax_y.set_ylabel("base y − start (m)")
    ax_y.set_title(os.path.basename(args.scenario) + (f", push {args.push}" if pushes else ""))
    ax_y.legend(title=args.key.split(".")[-1])
    ax_peak.plot(values, peaks, "o-")
    ax_peak.set_xlabel(args.key)
    ax_peak.set_ylabel("max base drift (m)")
    ax_peak.set_xscale("log")
    for ax in (ax_y, ax_peak):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
