#!/usr/bin/env python3
"""PNG plots of an `mcid run` output directory: base pose, F/T forces, joint torques, friction.

usage: /usr/bin/python3 app/plots/plot_run.py DIR     (reads DIR/log.h5 or DIR/log.csv, writes DIR/*.png)

The controller module adds its own figures (e.g. the paper's Figures 7 and 19) as functions
registered in FIGURES below.
"""
import csv
import json
import math
import os
import re
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_log(path):
    """The signal names in logged order and {name: numpy array}, from a log.h5 or a log.csv."""
    with open(path, "rb") as f:
        is_hdf5 = f.read(8) == b"\x89HDF\r\n\x1a\n"
    if is_hdf5:
        import h5py  # Debian: python3-h5py

        with h5py.File(path, "r") as f:
            header = [str(n) for n in f.attrs["columns"]]
            return header, {name: f[name][()].astype(np.float64) for name in header}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = np.array([[float(v) for v in row] for row in reader], dtype=np.float64)
    rows = rows.reshape(-1, len(header))
    return header, {name: rows[:, i] for i, name in enumerate(header)}


def run_log(out):
    """The log of an `mcid run` directory: the one run.json names, else log.h5, else log.csv."""
    candidates = []
    record = os.path.join(out, "run.json")
    if os.path.exists(record):
        with open(record) as f:
            candidates.append(json.load(f).get("log", "log.h5"))
    candidates += ["log.h5", "log.csv"]
    for name in candidates:
        if os.path.exists(os.path.join(out, name)):
            return os.path.join(out, name)
    return os.path.join(out, candidates[0])


# TALOS's soles (config/robots/talos.yaml), for a run directory that names no robot config.
DEFAULT_SOLE_EXTENTS = {"x": (-0.10, 0.10), "y": (-0.05, 0.05)}


def run_robot_config(out):
    """The robot config a run used: the `robot:` of the scenario run.json names (or a `--set
    robot=...` of the run), resolved against the scenario's directory; None if not recorded."""
    record = os.path.join(out, "run.json")
    if not os.path.exists(record):
        return None
    with open(record) as f:
        run = json.load(f)
    scenario = run.get("scenario_file", "")
    if not os.path.exists(scenario):
        return None
    robot = None
    for s in run.get("sets", []):
        key, _, value = s.partition("=")
        if key.strip() == "robot":
            robot = value.strip()
    if robot is None:
        m = re.search(r"^robot:\s*(\S+)", open(scenario).read(), re.M)
        robot = m.group(1).strip("'\"") if m else None
    if robot is None:
        return None
    path = os.path.normpath(os.path.join(os.path.dirname(scenario), robot))
    return path if os.path.exists(path) else None


def surface_vertices(robot_yaml, name):
    """The polygon [(x, y), ...] of the robot config's contact surface `name` (its `surfaces:`
    entry's `vertices:`, in the surface frame), or None."""
    text = open(robot_yaml).read()
    entry = re.search(r"^\s*-\s*name:\s*%s\b(.*?)(?=^\s*-\s*name:|^\S|\Z)" % re.escape(name), text,
                      re.M | re.S)
    if not entry:
        return None
    m = re.search(r"vertices:\s*\[(.*?)\]\s*$", entry.group(1), re.M | re.S)
    if not m:
        return None
    numbers = [float(v) for v in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", m.group(1))]
    return list(zip(numbers[0::2], numbers[1::2])) if len(numbers) >= 6 and len(numbers) % 2 == 0 else None


def sole_extents(out, sole="left_sole"):
    """{"x": (lo, hi), "y": (lo, hi)}: the sole polygon's extent in its frame, from the robot
    config the run in `out` used (JVRC-1's soles are 0.20 x 0.08 m, TALOS's 0.20 x 0.10 m); TALOS's
    when the run directory records none."""
    robot = run_robot_config(out)
    vertices = surface_vertices(robot, sole) if robot else None
    if not vertices:
        print("plot_run.py: %s: no robot config recorded, TALOS's soles drawn" % out, file=sys.stderr)
        return DEFAULT_SOLE_EXTENTS
    xs, ys = [v[0] for v in vertices], [v[1] for v in vertices]
    return {"x": (min(xs), max(xs)), "y": (min(ys), max(ys))}


def with_prefix(header, prefix):
    return [name for name in header if name.startswith(prefix)]


def plot_base(header, c, out):
    if "base_z" not in c:
        return None
    t = c["time"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for axis in ("x", "y"):
        axes[0].plot(t, c["base_" + axis], label="base " + axis)
    axes[0].set_ylabel("position (m)")
    axes[0].legend(loc="best")
    axes[1].plot(t, c["base_z"], label="base z")
    axes[1].set_ylabel("height (m)")
    axes[1].legend(loc="best")
    roll, pitch, yaw = [], [], []
    for qx, qy, qz, qw in zip(c["base_qx"], c["base_qy"], c["base_qz"], c["base_qw"]):
        roll.append(math.degrees(math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))))
        pitch.append(math.degrees(math.asin(max(-1.0, min(1.0, 2 * (qw * qy - qz * qx))))))
        yaw.append(math.degrees(math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))))
    for name, values in (("roll", roll), ("pitch", pitch), ("yaw", yaw)):
        axes[2].plot(t, values, label=name)
    axes[2].set_ylabel("orientation (deg)")
    axes[2].set_xlabel("time (s)")
    axes[2].legend(loc="best")
    fig.suptitle("base pose (ground truth)")
    return save(fig, out, "base_pose.png")


def plot_wrenches(header, c, out):
    sensors = sorted({name[: -len("_fz")] for name in header if name.endswith("_fz")})
    if not sensors:
        return None
    t = c["time"]
    fig, axes = plt.subplots(len(sensors), 1, figsize=(9, 2.4 * len(sensors)), sharex=True, squeeze=False)
    for ax, sensor in zip(axes[:, 0], sensors):
        for axis in ("fx", "fy", "fz"):
            ax.plot(t, c[sensor + "_" + axis], label=axis)
        ax.set_ylabel(sensor + " (N)")
        ax.legend(loc="best", ncol=3)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("F/T forces (sensor frames)")
    return save(fig, out, "ft_forces.png")


def plot_joint_series(header, c, out, prefix, title, unit, filename):
    names = with_prefix(header, prefix)
    if not names:
        return None
    t = c["time"]
    fig, ax = plt.subplots(figsize=(10, 6))
    for name in names:
        ax.plot(t, c[name], linewidth=0.8, label=name[len(prefix):].replace("_joint", ""))
    ax.set_xlabel("time (s)")
    ax.set_ylabel(unit)
    ax.set_title(title)
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=6, ncol=1)
    fig.tight_layout()
    return save(fig, out, filename)


def plot_torques(header, c, out):
    return plot_joint_series(header, c, out, "tau_", "applied joint torques", "N·m", "joint_torques.png") \
        if any(n.startswith("tau_") and not n.startswith("tau_friction_") for n in header) else None


def plot_friction(header, c, out):
    return plot_joint_series(header, c, out, "tau_friction_", "joint friction torques (eq. 50)", "N·m",
                             "friction_torques.png")


def write_figure(fig, path, dpi=100):
    """A diagnosis script's one figure: laid out, written to `path`, closed, its path printed."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    print(path)
    return 0


def save(fig, out, filename):
    path = os.path.join(out, filename)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# --- the whole-body controller's figures (present when the run logged its signals) ---------------

def contact_names(header):
    return [name[: -len("_ratio_des_z")] for name in header if name.endswith("_ratio_des_z")]


def plot_zmp_com(header, c, out):
    """Figure 7 (13 with palms): desired / reference / QP / estimated ZMP, desired / estimated (and
    true) CoM."""
    if "zmp_des_x" not in c:
        return None
    t = c["time"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    extents = {sole: sole_extents(out, sole) for sole in ("left_sole", "right_sole")}
    for ax, axis in zip(axes, ("x", "y")):
        for sole in ("left_sole", "right_sole"):  # support polygon edges (gray dotted), world axes
            key = "true_%s_%s" % (sole, axis)
            if key in c:
                lo, hi = extents[sole][axis]
                ax.plot(t, c[key] + hi, ":", color="0.6", linewidth=0.8)
                ax.plot(t, c[key] + lo, ":", color="0.6", linewidth=0.8)
        ax.plot(t, c["zmp_des_" + axis], label="ZMP des", linewidth=1.2)
        ax.plot(t, c["zmp_ref_" + axis], label="ZMP ref", linewidth=1.0)
        ax.plot(t, c["zmp_qp_" + axis], label="ZMP cal (QP)", linewidth=0.8)
        ax.plot(t, c["zmp_est_" + axis], label="ZMP est", linewidth=0.8)
        ax.plot(t, c["com_des_" + axis], "--", label="CoM des", linewidth=1.2)
        ax.plot(t, c["com_est_" + axis], "--", label="CoM est", linewidth=1.0)
        if "true_com_" + axis in c:
            ax.plot(t, c["true_com_" + axis], "k-", label="CoM true", linewidth=0.6)
        shade_unexpected_contacts(ax, c)
        ax.set_ylabel(axis + " (m)")
    axes[0].legend(loc="best", ncol=4, fontsize=8)
    axes[1].set_xlabel("time (s)")
    if len(contact_names(header)) > 2:  # soles and palms: section 5.2's walk
        title = "ZMP and CoM (Figure 13, multi-contact)"
    elif "unexpected_links" in c:
        title = ("ZMP and CoM (Figure 7; 8 in the scaffold, 9 on the uneven floor; "
                 "yellow: unexpected contacts)")
    else:
        title = "ZMP and CoM (Figure 7)"
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, out, "zmp_com.png")


def contact_intervals(c):
    """[t0, t1] intervals where the robot had unexpected contacts (the log's unexpected_links)."""
    if "unexpected_links" not in c:
        return []
    t, n = c["time"], c["unexpected_links"]
    intervals, start = [], None
    for ti, ni in zip(t, n):
        if ni > 0 and start is None:
            start = ti
        elif ni == 0 and start is not None:
            intervals.append((start, ti))
            start = None
    if start is not None:
        intervals.append((start, t[-1]))
    return intervals


def shade_unexpected_contacts(ax, c):
    for t0, t1 in contact_intervals(c):
        ax.axvspan(t0, max(t1, t0 + 0.01), color="gold", alpha=0.35, linewidth=0)


def plot_per_contact(header, c, out, draw, title, filename, ncol):
    """One row of axes per contact; draw(ax, t, name) fills each."""
    names = contact_names(header)
    if not names:
        return None
    t = c["time"]
    fig, axes = plt.subplots(len(names), 1, figsize=(10, 2.4 * len(names)), sharex=True, squeeze=False)
    for ax, n in zip(axes[:, 0], names):
        draw(ax, t, n)
    axes[0, 0].legend(loc="best", ncol=ncol, fontsize=8)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    return save(fig, out, filename)


def plot_ratios(header, c, out):
    """Figure 19: desired, QP reference and measured vertical force distribution ratios."""
    def draw(ax, t, n):
        ax.plot(t, c[n + "_enabled"], color="0.7", label="contact z")
        ax.plot(t, c[n + "_ratio_des_z"], label="ratio des z")
        ax.plot(t, c[n + "_ratio_ref_z"], label="ratio ref z")
        ax.plot(t, c[n + "_ratio_meas_z"], label="ratio hat z", linewidth=0.8)
        ax.set_ylabel(n)
        ax.set_ylim(-0.1, 1.1)
    return plot_per_contact(header, c, out, draw, "force distribution ratios (Figure 19)",
                            "ratios.png", 4)


def plot_contact_forces(header, c, out):
    """Figure 17: the QP's reference force and the measured one, per contact (z)."""
    def draw(ax, t, n):
        ax.plot(t, c[n + "_wrench_ref_fz"], label="force cal z")
        ax.plot(t, c[n + "_wrench_meas_fz"], label="force est z", linewidth=0.8)
        ax.set_ylabel(n + " (N)")
    return plot_per_contact(header, c, out, draw,
                            "contact forces: QP reference vs measured (Figure 17)",
                            "contact_forces.png", 2)


def plot_foot_tracking(header, c, out):
    """Figure 16: desired, estimated and true positions of the feet."""
    feet = [n for n in ("right_sole", "left_sole") if n + "_pos_des_x" in c]
    if not feet:
        return None
    t = c["time"]
    fig, axes = plt.subplots(3, len(feet), figsize=(11, 7), sharex=True, squeeze=False)
    for j, foot in enumerate(feet):
        for i, axis in enumerate(("x", "y", "z")):
            ax = axes[i, j]
            ax.plot(t, c["%s_pos_des_%s" % (foot, axis)], label="des")
            ax.plot(t, c["%s_pos_est_%s" % (foot, axis)], label="hat", linewidth=0.8)
            if "true_%s_%s" % (foot, axis) in c:
                ax.plot(t, c["true_%s_%s" % (foot, axis)], "k-", label="true", linewidth=0.5)
            ax.set_ylabel("%s %s (m)" % (foot, axis))
    axes[0, 0].legend(loc="best", fontsize=8)
    for j in range(len(feet)):
        axes[-1, j].set_xlabel("time (s)")
    fig.suptitle("foot positions (Figure 16)")
    fig.tight_layout()
    return save(fig, out, "foot_tracking.png")


def plot_integral(header, c, out):
    """Figures 14-15: the integral term on the joints and on the base, and the anti-windup."""
    if "integral_joint_norm" not in c:
        return None
    t = c["time"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
    axes[0].plot(t, c["integral_joint_norm"])
    axes[0].set_ylabel("|u_c| joints (N·m)")
    axes[1].plot(t, c["integral_base_norm"])
    axes[1].set_ylabel("|u_c| base")
    axes[2].plot(t, c["antiwindup_factor"])
    axes[2].set_ylabel("anti-windup ε")
    axes[2].set_xlabel("time (s)")
    fig.suptitle("integral term (eqs. 23-29)")
    fig.tight_layout()
    return save(fig, out, "integral_term.png")


def joint_names(header):
    """The joints in model order, from the log's q_ columns."""
    return [n[2:] for n in header if n.startswith("q_")]


def plot_integral_rows(header, c, out):
    """Figures 14 and 15: the integral term u_c = L s of every joint (N·m) and of the floating
    base (the virtual extra wrench on the waist, eq. 26), with the anti-windup factor ε."""
    if "integral_term_0" not in c or "q_" + (joint_names(header) or [""])[0] not in c:
        return None
    t, joints = c["time"], joint_names(header)
    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2, 1]})
    for k, name in enumerate(joints):
        key = "integral_term_%d" % (6 + k)
        if key in c:
            axes[0].plot(t, c[key], linewidth=0.7, label=name.replace("_joint", ""))
    axes[0].set_ylabel("u_c joints (N·m)")
    axes[0].legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=5)
    for k, label in enumerate(("fx (N)", "fy (N)", "fz (N)", "nx (N·m)", "ny (N·m)", "nz (N·m)")):
        axes[1].plot(t, c["integral_term_%d" % k], linewidth=0.8, label=label)
    axes[1].set_ylabel("u_c base")
    axes[1].legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=7)
    axes[2].plot(t, c["antiwindup_factor"], linewidth=0.8)
    axes[2].set_ylabel("ε (eq. 28)")
    axes[2].set_xlabel("time (s)")
    for ax in axes:
        shade_unexpected_contacts(ax, c)
    fig.suptitle("integral term per joint (Figure 14) and on the base (Figure 15)")
    fig.tight_layout()
    return save(fig, out, "integral_rows.png")


def plot_unexpected_contacts(header, c, out):
    """The unexpected contacts the plant reported (summed |f| and which link), as the paper's
    Figures 4-6 mark them."""
    if "unexpected_force" not in c or not any(v > 0 for v in c["unexpected_links"]):
        return None
    t = c["time"]
    fig, axes = plt.subplots(2, 1, figsize=(10, 5), sharex=True)
    axes[0].plot(t, c["unexpected_force"], linewidth=0.8)
    axes[0].set_ylabel("Σ|f| (N)")
    axes[0].set_yscale("symlog", linthresh=10.0)
    axes[1].plot(t, c["unexpected_point_y"], ".", markersize=1.5)
    axes[1].set_ylabel("contact point y (m)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        shade_unexpected_contacts(ax, c)
    fig.suptitle("unexpected contacts (links touching the world off the plan's surfaces)")
    fig.tight_layout()
    return save(fig, out, "unexpected_contacts.png")


FIGURES = [plot_base, plot_wrenches, plot_torques, plot_friction, plot_zmp_com, plot_ratios,
           plot_contact_forces, plot_foot_tracking, plot_integral, plot_integral_rows,
           plot_unexpected_contacts]


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out = argv[1]
    log = run_log(out)
    if not os.path.exists(log):
        print("plot_run.py: %s: no such file" % log, file=sys.stderr)
        return 2
    header, columns = read_log(log)
    if len(columns.get("time", [])) == 0:
        print("plot_run.py: %s: no rows" % log, file=sys.stderr)
        return 2
    # tau_ also matches tau_friction_: keep the applied torques apart.
    torque_header = [n for n in header if not n.startswith("tau_friction_")]
    written = []
    for figure in FIGURES:
        path = figure(torque_header if figure is plot_torques else header, columns, out)
        if path:
            written.append(path)
    for path in written:
        print(path)
    return 0


def labelled_runs(args):
    """RUN_DIR[=label] arguments -> [(label, header, columns)], for the comparison figures."""
    out = []
    for a in args:
        path, _, label = a.partition("=")
        header, c = read_log(run_log(path))
        out.append((label or os.path.basename(os.path.normpath(path)), header, c))
    return out


if __name__ == "__main__":
    sys.exit(main(sys.argv))

