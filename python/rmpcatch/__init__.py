"""rmpcatch from Python: fly scenarios, step flights, write pilots, fly campaigns (docs/PYTHON.md).

``rmpcatch.env`` holds the Gymnasium-style environments CatchEnv and VecCatchEnv.

A thin layer over the C++ core (the extension ``rmpcatch._core``): scenarios are
loaded, range-checked, flown and summarised by the same code as ``rmpcatch run``.
"""

import os

from . import _core
from ._core import BusyError, Carrier, ConfigError, Detection, Estimate, LearnedPolicy, ModelError, SimulationError
from ._sets import set_args


class CampaignError(RuntimeError):
    """Flights of a campaign ended in error; ``result`` is campaign()'s dict."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


for _cls in (BusyError, Carrier, ConfigError, Detection, Estimate, LearnedPolicy, ModelError, SimulationError):
    _cls.__module__ = __name__  # rmpcatch.ConfigError in messages, not rmpcatch._core.ConfigError

__all__ = ["run", "Flight", "load_results", "load_summary", "campaign", "report", "replay", "env", "ConfigError", "ModelError", "SimulationError",
           "BusyError", "CampaignError", "Carrier", "Detection", "Estimate", "LearnedPolicy"]


def _path(p):
    return None if p is None else os.fspath(p)


def run(scenario=None, seed=None, overrides=None, out=None, pilot=None):
    """Fly one scenario as ``rmpcatch run SCENARIO --seed SEED --set K=V ... [--out OUT]``.

    scenario: a scenario YAML path, or None for the embedded default (the demo).
    seed: the flight seed, an integer in [0, 2^64 - 1] (None: scenario.seed). overrides: {dotted key: value},
    the keys of ``--set`` (docs/CONFIG.md). out: a folder to write summary.json and
    log.csv into, as ``--out`` does (an existing flight there is never replaced:
    RuntimeError); None writes nothing. pilot: None for the scenario's
    pilot.kind, or a Python pilot as for Flight (its flight's summary says
    pilot kind "python"), flown and written as any other.

    Returns summary.json's content as a dict, plus "log": log.csv's columns as
    {name: float64 array}, whether or not pandas is installed
    (``pandas.DataFrame(r["log"])`` makes a frame of them).
    Raises ConfigError (a ValueError) with the CLI's one-line message naming
    file and key for bad input.
    """
    summary, log = _core.run(_path(scenario), set_args(overrides, seed, "rmpcatch.run"), _path(out), pilot)
    summary["log"] = log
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
        super().__init__(_path(scenario), set_args(overrides, seed, "Flight"), pilot)


def load_results(folder, file="results.csv"):
    """A campaign folder's results.csv (or ``file="series.csv"``) as columns.

    Read by the campaigns' own CSV reader (a truncated last line, from an
    interrupted write, is dropped). Columns are numpy arrays: the counts
    index, success, physics_steps, mode as int64, seed as uint64 (never float),
    bool for true/false, float64 for other numbers (empty and "nan" as NaN),
    str otherwise. Always this dict, whether or not pandas is installed
    (``pandas.DataFrame(load_results(folder))`` makes a frame of it).
    """
    path = os.path.join(os.fspath(folder), file)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such campaign file")
    return _core.read_table(path)


def load_summary(folder):
    """A flight folder's summary.json, or a campaign folder's campaign.json, as a dict.

    The JSON as written (``null`` for non-finite numbers comes back as None, as
    run() returns it). A flight folder is one written by ``rmpcatch run --out``
    or run(out=...); a campaign folder one written by ``rmpcatch campaign``
    or campaign(). A folder with neither file is FileNotFoundError.
    """
    import json
    folder = os.fspath(folder)
    for name in ("summary.json", "campaign.json"):
        path = os.path.join(folder, name)
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                return json.load(f)
    raise FileNotFoundError(f"{folder}: no summary.json (flight) or campaign.json (campaign)")


def campaign(file, out=None, jobs=None, overrides=None, resume=False, progress=None, plots=True,
             progress_period_s=0.5):
    """Fly a campaign as ``rmpcatch campaign FILE --out OUT --jobs N [--resume] [--set K=V ...]``.

    file: the campaign YAML. out: the results folder (None: renders/campaign-<name>).
    jobs: worker processes (None: 1, the CLI's default). overrides: {dotted key:
    value} applied to every cell (``--set``). resume: continue a folder.
    progress: None or a callable ``progress(p, final)`` with p a dict (total,
    done, successes, failed, already_done, elapsed_s), called about every
    progress_period_s on this thread with the GIL held, and once with
    final=True; an exception it raises cancels the campaign (flights in the
    air finish and are recorded) and is re-raised here. plots: run
    scripts/plots.py at the end (``--no-plots`` when False).

    Returns the run's counts as a dict. Raises ConfigError for bad input,
    RuntimeError for a folder it may not write, CampaignError (with .result)
    when flights ended in error. The workers are forked from this process:
    docs/PYTHON.md says when that is safe.
    """
    if jobs is None:
        jobs = 1
    if isinstance(jobs, bool) or not isinstance(jobs, int) or not 1 <= jobs <= 256:
        raise ConfigError(f"--jobs: must be in [1, 256], got {jobs!r}")
    if progress is not None and not callable(progress):
        raise TypeError(f"progress: expected a callable progress(p, final) or None, got {progress!r}")
    path = os.fspath(file)
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: no such campaign file")
    # Anything else that is not a regular file (a directory, a FIFO) is the
    # loader's ConfigError "FILE: not a file (a directory)", as for run().
    r = _core.campaign(path, _path(out), jobs, set_args(overrides), bool(resume), progress, bool(plots),
                       float(progress_period_s))
    if r["failed"]:
        n = r["failed"]
        raise CampaignError(f"{n} {'flight ended' if n == 1 else 'flights ended'} in error, recorded with outcome "
                            f"error (first: {r['first_error']}); resume=True flies {'it' if n == 1 else 'them'} again",
                            r)
    return r


def report(dirs, out=None, notes=None):
    """The thesis-vs-ours results page of campaign folders, as ``rmpcatch report DIRS [--out OUT] [--notes NOTES]``.

    dirs: campaign results folders. out: the markdown file to write (None:
    nothing written). notes: a markdown file appended verbatim. Returns the
    markdown text.
    """
    if isinstance(dirs, (str, os.PathLike)):
        dirs = [dirs]
    dirs = [os.fspath(d) for d in dirs]
    if not dirs:
        raise ValueError("dirs: at least one campaign results folder is needed")
    for d in dirs:
        if not os.path.isdir(d):
            raise FileNotFoundError(f"{d}: no such campaign results folder")
    if notes is not None and not os.path.isfile(os.fspath(notes)):
        raise FileNotFoundError(f"{os.fspath(notes)}: no such notes file")
    if out is not None and not os.fspath(out):
        raise ConfigError("out: an empty path ('') is not a file or folder (None writes nothing)")
    return _core.report(dirs, _path(out), _path(notes))


def replay(dir, flight, out=None, force=False):
    """Flies one campaign flight again, alone, for its 3D replay, as ``rmpcatch replay DIR --flight FLIGHT``.

    dir: the campaign results folder. flight: "CELL.INDEX" (as the HTML
    report's flight table names it). out: the flight folder (None:
    DIR/replays/CELL.INDEX). The re-flown flight must reproduce its results.csv
    row bit for bit (else RuntimeError, one line, nothing written). Returns a
    dict: dir, flight, outcome, columns_compared, reused (the folder held this
    replay already), hash_differs.
    """
    d = os.fspath(dir)
    if not os.path.isdir(d):
        raise FileNotFoundError(f"{d}: no such campaign results folder")
    if out is not None and not os.fspath(out):
        raise ConfigError("out: an empty path ('') is not a folder (None: DIR/replays/CELL.INDEX)")
    return _core.replay(d, str(flight), _path(out), bool(force))


from . import env  # noqa: E402  (rmpcatch.env needs the package above)
