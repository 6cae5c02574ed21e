"""rmpcatch from Python: fly scenarios, step flights, write pilots (docs/PYTHON.md).

A thin layer over the C++ core (the extension ``rmpcatch._core``): scenarios are
loaded, range-checked, flown and summarised by the same code as ``rmpcatch run``.
"""

import os

from . import _core
from ._core import Carrier, ConfigError, Detection, Estimate, ModelError, SimulationError
from ._sets import set_args

for _cls in (Carrier, ConfigError, Detection, Estimate, ModelError, SimulationError):
    _cls.__module__ = __name__  # rmpcatch.ConfigError in messages, not rmpcatch._core.ConfigError

__all__ = ["run", "Flight", "load_results", "ConfigError", "ModelError", "SimulationError", "Carrier", "Detection", "Estimate"]


def _path(p):
    return None if p is None else os.fspath(p)


def _table(columns):
    """log columns as a pandas DataFrame when pandas is importable, else the dict of arrays."""
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


def run(scenario=None, seed=None, overrides=None, out=None):
    """Fly one scenario as ``rmpcatch run SCENARIO --seed SEED --set K=V ... [--out OUT]``.

    scenario: a scenario YAML path, or None for the embedded default (the demo).
    seed: the flight seed (None: scenario.seed). overrides: {dotted key: value},
    the keys of ``--set`` (docs/CONFIG.md). out: a folder to write summary.json and
    log.csv into, as ``--out`` does (an existing flight there is never replaced:
    RuntimeError); None writes nothing.

    Returns summary.json's content as a dict, plus "log": log.csv's columns as
    {name: float64 array} (a pandas DataFrame when pandas is importable).
    Raises ConfigError (a ValueError) with the CLI's one-line message naming
    file and key for bad input.
    """
    summary, log = _core.run(_path(scenario), set_args(overrides, seed), _path(out))
    summary["log"] = _table(log)
    return summary


class Flight(_core.Flight):
    """One flight to step: ``reset(seed)``, ``step()``, ``run()``, state read-outs.

    scenario, seed, overrides: as for run(). pilot: None for the scenario's
    pilot.kind, or an object with ``plan(t, carrier, detection, estimate)``
    returning None (keep the trajectory), an acceleration set point [ax, ay, az]
    (world frame, m/s^2) or a trajectory (dict or object with t, pos, vel and
    optionally acc, yaw). Optional: ``uses_camera`` (default True) and
    ``reset(setup)``. docs/PYTHON.md has the details.
    """

    def __init__(self, scenario=None, seed=None, overrides=None, pilot=None):
        super().__init__(_path(scenario), set_args(overrides, seed), pilot)


def load_results(folder, file="results.csv"):
    """A campaign folder's results.csv (or ``file="series.csv"``) as columns.

    Read by the campaigns' own CSV reader (a truncated last line, from an
    interrupted write, is dropped). Columns are numpy arrays: the counts
    index, seed, success, physics_steps, mode as int64 (seeds as uint64),
    bool for true/false, float64 for other numbers (empty and "nan" as NaN),
    str otherwise.
    A pandas DataFrame when pandas is importable.
    """
    path = os.path.join(os.fspath(folder), file)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such campaign file")
    return _table(_core.read_table(path))
