"""mcid.run, mcid.read_log and mcid.bench_tick: the same closed loop as `mcid run` (the log
Python gets is the log.h5 the CLI writes, bit for bit at double precision), bad input as the
CLI's messages."""
import os

import numpy as np
import pytest

import mcid
from conftest import cli, cli_error, source

STAND_HOLD = source("config", "scenarios", "stand_hold.yaml")


@pytest.fixture(scope="module")
def short_stand():
    return mcid.run(STAND_HOLD, {"controller.kp_per_effort": 8}, duration=0.5, seed=4)


def test_a_run_returns_its_summary_and_its_log(short_stand):
    r = short_stand
    assert r.success and r.summary["scenario"] == "stand_hold"
    assert r.summary["sim_time"] == pytest.approx(0.5)
    t = r.log["time"]
    assert isinstance(t, np.ndarray) and len(r.log) == len(t) == 500
    np.testing.assert_allclose(np.diff(t), 1e-3, atol=1e-9)  # one row per 1 kHz control tick
    assert "base_z" in r.log and r.log["base_z"].min() > 0.6
    df = r.log.to_pandas()
    assert list(df.columns) == r.log.names and len(df) == 500


def test_the_log_is_what_mcid_run_writes(short_stand, tmp_path):
    out = tmp_path / "run"
    rc, _, err = cli("run", STAND_HOLD, "--set", "controller.kp_per_effort=8", "--duration", 0.5,
                     "--seed", 4, "--out", out, "--log-precision", "double")
    assert rc == 0, err
    logged = mcid.read_log(out)
    assert logged.names == short_stand.log.names
    assert logged.attributes["scenario"] == "stand_hold"
    assert logged.attributes["control_hz"] == 1000.0
    np.testing.assert_array_equal(logged.values, short_stand.log.values)
    # The default file (float32 signals) reads back within float32 precision.
    default = tmp_path / "default"
    rc, _, err = cli("run", STAND_HOLD, "--set", "controller.kp_per_effort=8", "--duration", 0.5,
                     "--seed", 4, "--out", default)
    assert rc == 0, err
    single = mcid.read_log(os.path.join(default, "log.h5"))
    np.testing.assert_allclose(single.values, short_stand.log.values, rtol=1e-6, atol=1e-30)


def test_log_stride_and_pushes_reach_the_run():
    r = mcid.run(STAND_HOLD, ["controller.kp_per_effort=8"], duration=0.3, log_stride=10,
                 pushes=["torso_2_link,0.05,0.1,400,0,0"])
    np.testing.assert_allclose(np.diff(r.log["time"]), 1e-2, atol=1e-9)
    quiet = mcid.run(STAND_HOLD, ["controller.kp_per_effort=8"], duration=0.3, log_stride=10)
    assert r.log["base_x"][-1] - quiet.log["base_x"][-1] > 1e-4  # pushed forward


def test_bad_runs_raise_with_the_cli_messages(tmp_path):
    rc, message = cli_error("run", STAND_HOLD, "--set", "controller.kp_per_efort=8")
    assert rc == 2
    with pytest.raises(mcid.ConfigError) as e:
        mcid.run(STAND_HOLD, {"controller.kp_per_efort": 8})
    assert str(e.value) == message
    rc, message = cli_error("run", STAND_HOLD, "--push", "torso_9_link,0,1,1,1,1")
    with pytest.raises(mcid.InputError) as e:
        mcid.run(STAND_HOLD, pushes=["torso_9_link,0,1,1,1,1"])
    assert str(e.value) == message
    missing = tmp_path / "none.yaml"
    rc, message = cli_error("run", missing)
    with pytest.raises(mcid.Error) as e:
        mcid.run(missing)
    assert str(e.value) == message
    with pytest.raises(mcid.InputError, match="--duration: expected a positive number"):
        mcid.run(STAND_HOLD, duration=-1.0)
    with pytest.raises(mcid.InputError, match="no log.h5 or log.csv|cannot"):
        mcid.read_log(tmp_path / "nothing.h5")


def test_bench_tick_times_two_and_four_contacts():
    rows = mcid.bench_tick(ticks=30)
    assert [r["contacts"] for r in rows] == [2, 4]
    for r in rows:
        assert r["ticks"] == 30
        assert r["safety_events"] == 0, r["first_safety_reason"]
        assert r["variables"] > 0 and r["p99_us"] >= r["median_us"] > 0.0
        assert set(r["stages"]) == {"estimation", "model", "tasks", "qp", "torque"}
    assert rows[1]["variables"] > rows[0]["variables"]
    with pytest.raises(mcid.InputError, match="ticks must be > 0"):
        mcid.bench_tick(ticks=0)


def test_the_gain_sweep_example_runs(tmp_path):
    import subprocess
    import sys
    png = tmp_path / "sweep.png"
    p = subprocess.run([sys.executable, source("python", "examples", "sweep_gain.py"),
                        "--scenario", STAND_HOLD, "--key", "controller.kp_per_effort",
                        "--values", "6,12", "--duration", "0.4", "--push",
                        "torso_2_link,0.1,0.1,300,0,0", "--png", str(png)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert png.stat().st_size > 10000
    assert "controller.kp_per_effort" in p.stdout and "6" in p.stdout and "12" in p.stdout


def test_every_plot_script_reads_the_default_log():
    """app/plots/*.py read a run's log through plot_run.read_log/run_log (log.h5, the default,
    or log.csv), never a hard-wired log.csv."""
    import glob
    import re
    for path in glob.glob(source("app", "plots", "*.py")):
        text = open(path, encoding="utf-8").read()
        opened = re.findall(r"""["']log\.csv["']""", text)
        if os.path.basename(path) == "plot_run.py":
            assert "h5py" in text
            continue
        assert not opened, f"{path} opens log.csv by name"
