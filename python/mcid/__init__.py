"""mcid from Python: inverse-dynamics whole-body control without joint torque feedback.

    import mcid
    model = mcid.Model(mcid.data_root() + "/data/robots/talos/talos_wbc.urdf")
    terms = model.dynamics(q, v, frames=["left_sole_link"])   # M, h, g, C, J_com, ... (numpy)
    result = mcid.solve_qp(H, g, A=A, lb_A=lb_A, ub_A=ub_A)    # the dense QP of `mcid qp solve`
    region = mcid.feasible_region("config/stances/flat_two_feet.yaml")   # `mcid cfr`
    r = mcid.run("config/scenarios/stand_hold.yaml", {"controller.kp": 800}, duration=2.0)
    r.summary["success"], r.log["time"], r.log["com_x"]        # summary.json, the log (numpy)
    mcid.bench_tick(ticks=500)                                 # `mcid bench tick --json`

Errors are mcid.Error (a RuntimeError) and its subclasses mcid.ModelError, mcid.InputError and
mcid.ConfigError, with the messages `mcid` prints.
"""

import json as _json

from ._mcid import (  # noqa: F401  (the public API)
    ConfigError,
    Error,
    InputError,
    Model,
    ModelError,
    __version__,
    bench_tick,
    data_root,
    feasible_region,
    solve_qp,
)
from . import _mcid

__all__ = [
    "ConfigError", "Error", "InputError", "Log", "Model", "ModelError", "RunResult",
    "bench_tick", "data_root", "feasible_region", "read_log", "run", "solve_qp",
]


class Log:
    """A run's log: one numpy array per signal (the columns of log.h5 / log.csv), by name.

    log["time"], log.names (in logged order), log.values (rows × signals, each column one
    signal), log.to_pandas() for a DataFrame, log.attributes (the HDF5 file's attributes).
    """

    def __init__(self, names, values, attributes=None):
        self.names = list(names)
        self.values = values
        self.attributes = dict(attributes or {})
        self._index = {name: k for k, name in enumerate(self.names)}

    def __getitem__(self, name):
        try:
            return self.values[:, self._index[name]]
        except KeyError:
            raise KeyError(f"log: no signal '{name}'") from None

    def __contains__(self, name):
        return name in self._index

    def __len__(self):
        return self.values.shape[0]

    def keys(self):
        return list(self.names)

    def to_pandas(self):
        import pandas  # Debian: python3-pandas
        return pandas.DataFrame(self.values, columns=self.names)

    def __repr__(self):
        return f"<mcid.Log: {len(self)} rows × {len(self.names)} signals>"


class RunResult:
    """What mcid.run() returns: summary (the dict of summary.json), log (an mcid.Log), success."""

    def __init__(self, summary, log):
        self.summary = summary
        self.log = log

    @property
    def success(self):
        return bool(self.summary["success"])

    def __repr__(self):
        return (f"<mcid.RunResult '{self.summary['scenario']}': "
                f"{'success' if self.success else 'FAILED'}, {self.log!r}>")


def _override_text(key, value):
    if isinstance(value, bool):
        value = "true" if value else "false"
    return f"{key}={value}"


def run(scenario, overrides=None, *, duration=None, seed=None, pushes=(), log_stride=1):
    """Runs a closed-loop scenario in Bullet exactly as `mcid run SCENARIO.yaml` does.

    scenario: a scenario file (e.g. mcid.data_root() + "/config/scenarios/flat_walk.yaml").
    overrides: {"controller.kp_per_effort": 8, ...} (the CLI's --set key.path=value), or a list
      of "key.path=value" strings.
    duration (s), seed, pushes ("LINK,T0,DT,FX,FY,FZ" strings, the CLI's --push),
    log_stride: keep every n-th control tick of the log.
    Returns an mcid.RunResult; a run that falls or misses its criteria is a result
    (summary["success"] False), bad input raises mcid.ConfigError / mcid.InputError.
    """
    if overrides is None:
        sets = []
    elif isinstance(overrides, dict):
        sets = [_override_text(k, v) for k, v in overrides.items()]
    else:
        sets = [str(s) for s in overrides]
    summary_text, (names, values) = _mcid._run(
        str(scenario), sets, [str(p) for p in pushes], duration, seed, int(log_stride))
    return RunResult(_json.loads(summary_text), Log(names, values))


def read_log(path):
    """A log.h5 or log.csv written by `mcid run`, as an mcid.Log (or a run directory's log)."""
    import os
    path = str(path)
    if os.path.isdir(path):
        for name in ("log.h5", "log.csv"):
            if os.path.exists(os.path.join(path, name)):
                path = os.path.join(path, name)
                break
    (names, values), attributes = _mcid._read_log(path)
    return Log(names, values, attributes)
