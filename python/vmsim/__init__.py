"""vmsim from Python: run, step and sweep vehicle-manipulator experiments (docs/python.md).

    import vmsim
    r = vmsim.run("configs/default.yaml", set={"controller.gain": 4})
    r.status, r.summary["tracking"], r.log["pos_err"], r.log.columns

    sim = vmsim.Simulation("configs/default.yaml")
    while not sim.done:
        s = sim.state()
        sim.step(my_law(s))
    r = sim.result()

    rows = vmsim.sweep("configs/sweeps/tracking_gain.yaml", jobs=2)

The simulation is vmsim's C++ library, the one the CLI runs: the same config gives the same
log.csv and summary.json. The GIL is released while C++ runs; Ctrl-C stops a run or a sweep
cleanly (its outputs whole) and raises KeyboardInterrupt.
"""

import json
import math
import os

from . import _core
from ._core import ConfigError, LiveState, State

__version__ = _core.__version__
mujoco_version = _core.mujoco_version

__all__ = ["run", "Simulation", "sweep", "Result", "Log", "State", "LiveState", "ConfigError", "__version__"]


def _set_value(key, value):
    """The text of one override as `--set key=value` takes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, str)):
        if isinstance(value, float) and not math.isfinite(value):
            raise ConfigError(f"--set {key}: {value!r} is not a finite number")
        return value if isinstance(value, str) else repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_set_value(key, v) for v in value) + "]"
    if hasattr(value, "tolist"):  # a numpy array or scalar
        return _set_value(key, value.tolist())
    raise ConfigError(f"--set {key}: a {type(value).__name__} is not a config value "
                      "(numbers, strings, booleans and lists of them are)")


def _overrides(set):
    if set is None:
        return []
    if not isinstance(set, dict):
        raise ConfigError(f"set must be a dict of config keys to values, not a {type(set).__name__}")
    out = []
    for key, value in set.items():
        if not isinstance(key, str):
            raise ConfigError(f"set: the key {key!r} is not a string")
        out.append(f"{key}={_set_value(key, value)}")
    return out


def _json_value(value):
    """numpy arrays and scalars in a config dict, as lists and numbers."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"a {type(value).__name__} is not a config value")


def _config_input(config, set):
    """A config path or dict, with overrides, as the C++ layer takes it."""
    inp = _core.ConfigInput()
    inp.sets = _overrides(set)
    if isinstance(config, dict):
        try:  # JSON is YAML: the dict's structure, one key per line for the messages
            inp.text = json.dumps(config, indent=1, allow_nan=False, default=_json_value)
        except (TypeError, ValueError) as e:
            raise ConfigError(f"config dict: {e}") from None
        inp.base_dir = os.getcwd()
    elif isinstance(config, (str, os.PathLike)):
        inp.path = os.fspath(config)
        if not inp.path:
            raise ConfigError("config: an empty path")
    else:
        raise ConfigError(f"config must be a path or a dict, not a {type(config).__name__}")
    return inp


def _path(what, value):
    if not isinstance(value, (str, os.PathLike)):
        raise ConfigError(f"{what} must be a path, not a {type(value).__name__}")
    return os.fspath(value)


def _out_dir(out):
    if out is None:
        return ""
    out = _path("out", out)
    if not out:
        raise ConfigError("out: an empty path (None writes nothing)")
    return out


class Log:
    """log.csv's columns by name, each a numpy array over the logged ticks."""

    def __init__(self, columns, arrays):
        self.columns = list(columns)
        self._arrays = dict(zip(columns, arrays))

    def __getitem__(self, name):
        try:
            return self._arrays[name]
        except KeyError:
            raise KeyError(f"log.csv has no column {name!r}; its columns are: "
                           + ", ".join(self.columns)) from None

    def __contains__(self, name):
        return name in self._arrays

    def __len__(self):
        return len(next(iter(self._arrays.values()))) if self._arrays else 0

    def __repr__(self):
        return f"Log({len(self)} rows, columns={self.columns})"


class Result:
    """A run's outcome: status ("ok", "diverged", "cancelled"), reason, summary (summary.json
    as a dict), log (log.csv's columns), out (the output directory, or None)."""

    def __init__(self, raw, out):
        self.status = raw["status"]
        self.reason = raw["reason"]
        self.summary = json.loads(raw["summary_json"]) if raw["summary_json"] else {}
        self.log = Log(raw["columns"], raw["arrays"])
        self.out = out

    def __repr__(self):
        return f"Result(status={self.status!r}, rows={len(self.log)})"


def run(config, set=None, out=None, allow_large=False):
    """Runs an experiment (`vmsim run CONFIG --set ... --out OUT`). config: a YAML path or a
    dict of the YAML's structure (relative paths relative to the working directory); set:
    {key: value} overrides; out: the directory for log.csv, summary.json and
    config.effective.yaml (None: nothing is kept). Raises ConfigError for bad input."""
    raw = _core.run(_config_input(config, set), _out_dir(out), bool(allow_large))
    return Result(raw, None if out is None else _out_dir(out))


class Simulation(_core.Simulation):
    """A run stepped from Python, one control period per step() (docs/python.md).

    state(): the prepared tick (t, q, zeta, jacobian, error, target_velocity, ee and target
    frames, the vehicle's pose where one moves, builtin_zeta); step(zeta): applies zeta (the
    quasi-velocities [nu; q_dot], nzeta values) over one control period, as given, in the
    config's mode (kinematic integration, or dynamic physics with the low-level loop);
    step() with no argument applies the built-in law's command. live: the state's fields as
    read-only views that follow the simulation (no copies per tick). result(): the outputs."""

    def __init__(self, config, set=None, out=None, allow_large=False):
        super().__init__(_config_input(config, set), _out_dir(out), bool(allow_large))
        self._out = None if out is None else _out_dir(out)

    def result(self):
        """Ends the run (cancelled at the last step when not done) and returns its Result."""
        return Result(self._result(), self._out)


def _cell(text):
    try:
        number = float(text)
    except ValueError:
        return text
    return int(text) if text.lstrip("-").isdigit() else number


def sweep(path, jobs=2, set=None, out=None, keep_logs=False, allow_large=False):
    """Runs a sweep file on `jobs` C++ worker threads (`vmsim sweep PATH -j JOBS --set ...`);
    returns results.csv's rows as dicts (numbers as int / float, text as str). out: the
    directory for results.csv, report.md, sweep.json, timing.csv (None: nothing written);
    keep_logs: each run's log.csv and summary.json under out/runs/."""
    if not isinstance(jobs, int) or isinstance(jobs, bool) or not 1 <= jobs <= 4096:
        raise ConfigError(f"jobs: {jobs!r} is not a whole number in 1..4096")
    raw = _core.sweep(_path("the sweep file", path), _overrides(set), jobs, _out_dir(out), bool(keep_logs),
                      bool(allow_large))
    columns = raw["columns"]
    return [{c: _cell(v) for c, v in zip(columns, row)} for row in raw["rows"]]
