"""vfsim from Python: load a scenario, run it, read its ticks as NumPy arrays
(or a pandas DataFrame when pandas is installed), sweep, and write a law in
Python.

    import vfsim
    s = vfsim.load("scenarios/paper/translational.yaml", name="autonomous", set={"seed": 2})
    run = vfsim.run(s)
    run.summary["metrics"]["err_pos_mm"]["mean"]
    run.ticks["err_pos_mm"]          # one NumPy array per ticks.csv column
    run.dataframe()                  # the same as a pandas DataFrame

A law in Python subclasses vfsim.Controller and defines tick(inp) -> TickOutput;
run(s, law=MyLaw(s)) runs it in the 200 Hz loop (python/README.md).
"""
import json
import os

# A wheel (`pip install ./python`) carries the models inside the package: the
# native part finds them through $VFSIM_MODELS unless the user set it.
_MODELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "models")
if os.path.isdir(_MODELS):
    os.environ.setdefault("VFSIM_MODELS", _MODELS)

from ._vfsim import (  # noqa: E402,F401  (the package's interface)
    ActiveLaw,
    Controller,
    DeviationError,
    InputError,
    Scenario,
    TickInput,
    TickOutput,
    __version__,
    git_commit,
    paper_law,
    tick_columns,
)
from . import _vfsim  # noqa: E402

__all__ = ["load", "run", "sweep", "render", "load_plugin", "read_ticks", "Run", "Controller", "TickInput", "TickOutput", "DeviationError",
           "ActiveLaw", "InputError", "Scenario", "paper_law", "tick_columns", "__version__", "git_commit"]


def _assignments(set):
    """--set overrides from a dict {key: value} or a list of "key=value"."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={_text(v)}" for k, v in set.items()]
    return list(set)


def _text(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_text(x) for x in v) + "]"
    return repr(v) if isinstance(v, float) else str(v)


def load(file, name="", set=None):
    """A scenario, checked as `vfsim run` checks it; bad input raises vfsim.InputError
    (a ValueError) with the file:line: key message."""
    return _vfsim.load(str(file), name, _assignments(set))


class Run:
    """A finished run: summary (dict, as summary.json), ticks (dict of NumPy
    arrays, one per ticks.csv column; mode as its ActiveLaw value), wall_time_s."""

    def __init__(self, summary_json, ticks, wall_time_s, columns):
        self.summary = json.loads(summary_json)
        self.array = ticks
        self.columns = list(columns)  # tick_columns(the arm's joint names): one q_<joint> per joint
        self.ticks = {c: ticks[:, i] for i, c in enumerate(self.columns)}
        self.wall_time_s = wall_time_s

    @property
    def status(self):
        return self.summary["status"]

    @property
    def cost_per_tick_us(self):
        """Wall time per 200 Hz tick (physics, servo, sensor, hand and law), microseconds."""
        return 1e6 * self.wall_time_s / max(1, len(self.array))

    def dataframe(self):
        """The ticks as a pandas DataFrame, indexed by time (needs pandas)."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Run.dataframe() needs pandas (Debian: apt-get install python3-pandas); "
                              "Run.ticks has the same columns as NumPy arrays") from e
        return pandas.DataFrame(self.array, columns=self.columns).set_index("t")


def run(scenario, law=None, out=None, force=False):
    """Runs a scenario (from load()); law: a Controller (a Python subclass, or
    paper_law(s)) in place of the scenario's own, named in the summary by its
    `name` attribute or its class. out: also write the run folder `vfsim run
    -o` writes (scenario.yaml, ticks.csv, summary.json), new or empty, or
    replaced with force=True if vfsim wrote it; `vfsim plot` draws it."""
    return Run(*_vfsim.run(scenario, law, "" if out is None else str(out), force))


# ActiveLaw's values by name, as ticks.npy writes the mode column (the names from the C++ table).
_MODES = {name: float(int(law)) for name, law in ActiveLaw.__members__.items()}


def read_ticks(run_dir):
    """A run folder's ticks as {column: NumPy array}, whichever record.format
    wrote them: ticks.npy (np.load, the names from ticks.npy.json) or
    ticks.csv (mode as its ActiveLaw value, as in ticks.npy). The same
    doubles either way."""
    import numpy as np

    npy = os.path.join(str(run_dir), "ticks.npy")
    if os.path.exists(npy):
        with open(npy + ".json") as f:
            columns = json.load(f)["columns"]
        a = np.load(npy)
    else:
        path = os.path.join(str(run_dir), "ticks.csv")
        with open(path) as f:
            columns = f.readline().strip().split(",")
            mode = columns.index("mode")
            a = np.loadtxt(f, delimiter=",", ndmin=2,
                           converters={mode: lambda s: _MODES.get(s if isinstance(s, str) else s.decode(), float("nan"))})
    return {c: a[:, i] for i, c in enumerate(columns)}


def read_study(study_dir):
    """A study folder's trials (vfsim study run) as a pandas DataFrame, one row
    per trial: participant, condition, task, trial, block, position, practice,
    status and each metric, from its trials.csv (`vfsim study analyze` writes
    it afresh from the trials' summaries)."""
    import pandas as pd

    return pd.read_csv(os.path.join(str(study_dir), "trials.csv"))


def render(scenario, law=None, video=None, still=None, at=-1, size="1280x720", fps=30, camera="workspace"):
    """`vfsim render`, with a Python law if given: video= an .mp4 of the run,
    still= a .png at run time at (s; -1: the end), or both. Returns the run's
    status."""
    return _vfsim.render(scenario, law, "" if video is None else str(video), "" if still is None else str(still),
                         at, size, fps, camera)


def load_plugin(path):
    """Loads a C++ law plugin (tools/scenario/law_plugin.h) and allows scenario
    files to name it in control.plugin, as `vfsim --plugin PATH` does."""
    _vfsim.load_plugin(str(path))


def sweep(file, out, vary, name="", set=None, trials=1, jobs=0, resume=False, force=False, law=None, law_name=None):
    """`vfsim sweep` into the folder `out`: vary is {key: [values]} or a list of
    "key=values" (ranges as on the command line). Returns sweep.csv's rows as a
    pandas DataFrame when pandas is there, else as a list of dicts. jobs=0: the
    cores this process may use.

    law: a factory, called with each point's Scenario, that returns a new
    Controller for it (a Controller class taking the scenario works); named in
    the summaries law_name, else the factory's `name` or `__name__`. The points
    run in jobs threads: their physics in parallel, their Python ticks one at a
    time under the GIL, so a Python law's sweep gains from jobs only as far as
    the physics dominates (python/README.md)."""
    import csv
    import os

    if isinstance(vary, dict):
        vary = [f"{k}=" + ",".join(_text(v) for v in vs) for k, vs in vary.items()]
    jobs = jobs or len(os.sched_getaffinity(0))  # the cores this process may use, as the program's -j
    if law is not None and law_name is None:
        law_name = getattr(law, "name", getattr(law, "__name__", type(law).__name__))
    _vfsim.sweep(str(file), name, _assignments(set), list(vary), trials, jobs, str(out), resume, force, law,
                 law_name or "")
    path = os.path.join(str(out), "sweep.csv")
    try:
        import pandas
        return pandas.read_csv(path, comment="#")
    except ImportError:
        with open(path) as f:
            return list(csv.DictReader(line for line in f if not line.startswith("#")))
