"""gdch: game-theoretic models of driving behaviour (generalized dynamic cognitive hierarchy).

The engine of the gdch CLI and studio as a Python module:

    import gdch
    s = gdch.load("scenarios/lt.json")          # or a dict, or JSON text
    s.vehicles[0].speed_mps = 9                  # edit in place (checked when used)
    t = gdch.tree(s)                             # the game tree
    r = gdch.solve(t, "l1")                      # solutions and beliefs at the reached nodes
    sim = gdch.simulate(t, "sspe")               # outcomes with their motion (numpy)
    png = gdch.render(t, format="png")           # a figure's bytes

Wrong input raises ValueError with the CLI's message ("FILE: /json/pointer: message");
a tree over its memory budget raises gdch.ResourceError. Calls release the GIL; tree, sweep,
match and extract stop on Ctrl-C (a KeyboardInterrupt follows; a sweep given `out` writes the
rows it finished first); solve, simulate and render finish their call first.
docs/python.md documents every call.
"""
import csv as _csv
import io as _io
import json as _json
import os as _os

from ._gdch import (  # noqa: F401  (the extension's names, re-exported)
    Belief,
    EstimateResult,
    GameSettings,
    MatchResult,
    Node,
    Outcome,
    ResourceError,
    Scenario,
    Simulation,
    Solution,
    SolveResult,
    SweepResult,
    Tree,
    Vehicle,
    VehicleList,
    __version__,
    assets_dir,
    load_games,
    load_scenario,
    models,
    parse_scenario,
    settable_game_fields,
    settable_vehicle_fields,
    simulate,
    solve,
    tree,
    version_info,
)
from . import _gdch

__all__ = [
    "Belief", "EstimateResult", "GameSettings", "MatchResult", "Node", "Outcome", "ResourceError", "Scenario",
    "Simulation", "Solution", "SolveResult", "SweepResult", "Tree", "Vehicle", "VehicleList",
    "__version__", "assets_dir", "estimate", "extract", "load", "load_games", "match", "merge", "models",
    "read_table", "render", "settable_game_fields", "settable_vehicle_fields", "simulate", "solve",
    "sweep", "to_dict", "tree", "validate", "version_info",
]


def load(source):
    """A checked Scenario from a file path, a dict (the file's JSON as Python objects) or JSON text.

    ValueError names the file (or "<dict>", "<string>") and the JSON pointer of what is wrong.
    """
    if isinstance(source, Scenario):
        return source.copy()
    if isinstance(source, dict):
        return parse_scenario(_json.dumps(source), "<dict>")
    if isinstance(source, (str, _os.PathLike)):
        text = _os.fspath(source)
        if text.lstrip().startswith("{"):
            return parse_scenario(text, "<string>")
        return load_scenario(text)
    raise TypeError("gdch.load: expected a path, a dict or JSON text, got " + type(source).__name__)


def validate(source):
    """Checks a scenario (a Scenario, path, dict or JSON text) as gdch validate does.

    Returns None when it can be played; raises ValueError with the CLI's message otherwise.
    """
    if isinstance(source, Scenario):
        source.validate()
    else:
        load(source)


def to_dict(scenario):
    """The scenario as the dict its file's JSON reads as."""
    return _json.loads(scenario.to_json())


def _scenario_list(scenarios):
    # [(name, Scenario)]: paths named by their file (as gdch sweep names them), Scenarios by name
    if isinstance(scenarios, (str, _os.PathLike, Scenario, dict)):
        scenarios = [scenarios]
    out = []
    for s in scenarios:
        if isinstance(s, tuple):
            out.append((str(s[0]), load(s[1])))
        elif isinstance(s, (str, _os.PathLike)) and not _os.fspath(s).lstrip().startswith("{"):
            base = _os.path.basename(_os.fspath(s))
            out.append((base[:-5] if base.endswith(".json") else base, load(s)))
        else:
            sc = load(s)
            out.append((sc.name, sc))
    return out


def sweep(scenarios, models=None, types=None, population="homogeneous", speeds=None, threads=1,
          seed=1, mode="enumerate", samples=200, max_outcomes=20000, play="uniform", shard=None,
          out=None, trajectories=False):
    """Every initial state of the scenarios' sweep axes x type combination x model (gdch sweep).

    scenarios: paths, Scenarios or (name, scenario) pairs. models: names or specs
    ("qlk:lambda=0.5"; default l1, sspe, mspe, qlk, robust; "all"). types: None for every
    combination, else one type per vehicle. population: homogeneous, mixed or both.
    speeds: (lo, hi, n) replaces every speed axis. shard: (k, n), this run's share.
    out: a folder to write the six files into. trajectories: keep each rollout's most probable
    outcome's motion (trajectories_csv(), and trajectories.csv in out). Returns a SweepResult
    (read_table(r.runs_csv()) gives a DataFrame).
    """
    named = _scenario_list(scenarios)
    if models == "all" or models == ["all"]:
        models = list(_gdch.models())
    result = _gdch._sweep(named, list(models or []), list(types or []), population,
                          list(speeds or []), int(threads), int(seed), mode, int(samples),
                          int(max_outcomes), play, list(shard or []), bool(trajectories))
    if out is not None:
        result.write(_os.fspath(out))
    if result.interrupted:
        raise KeyboardInterrupt("gdch.sweep interrupted; %d finished rows%s" %
                                (len(result), " written to " + _os.fspath(out) if out is not None else ""))
    return result


def merge(folders, out=None):
    """The rows of sweep shards' folders as one sweep (gdch merge); written to out when given."""
    result = _gdch._merge([_os.fspath(f) for f in folders])
    if out is not None:
        result.write(_os.fspath(out))
    return result


def extract(path, format, threads=0, approach_m=40.0):
    """The turn games of every recording under path (format: ind, interaction, ngsim or commonroad), as Scenarios."""
    return _gdch._extract(_os.fspath(path), format, int(threads), float(approach_m))


def match(games, models=None, counting="game", ambiguous="lenient", nearest="rms", threads=0,
          one_game_per_vehicle=False):
    """How often each model's solution holds the observed maneuvers (gdch match).

    games: a folder of gdch extract (or a game file), or a list of game Scenarios.
    Returns a MatchResult (read_table(r.table_csv()) gives the rates as a DataFrame).
    """
    if isinstance(games, (str, _os.PathLike)):
        games = load_games(_os.fspath(games))
    games = list(games)
    if one_game_per_vehicle:  # each turner's first game, as gdch match --one-game-per-vehicle
        games = [games[k] for k in _gdch._one_game_per_turner(games)]
    if models == "all" or models == ["all"]:
        models = list(_gdch.models())
    result = _gdch._match(games, list(models or []), counting, ambiguous, nearest, int(threads))
    if result.interrupted:
        raise KeyboardInterrupt("gdch.match interrupted; %d games finished" % len(result))
    return result


def estimate(games, models=None, roles="shared", tremble="fit", bootstrap=200, seed=1, ambiguous="lenient",
             threads=0):
    """The mixture of (model, type) cells that best explains the games (gdch estimate).

    games: a folder of gdch extract (or a game file), or a list of game Scenarios. models:
    default every model (a bare "impatient" is one model per patience). roles: "shared" or
    "separate" (the turner's and the other's mixtures). tremble: "fit" or a probability.
    Returns an EstimateResult (read_table(r.weights_csv()) gives the weights as a DataFrame).
    """
    if isinstance(games, (str, _os.PathLike)):
        games = load_games(_os.fspath(games))
    if models == "all" or models == ["all"]:
        models = None
    result = _gdch._estimate(list(games), list(models or []), roles, str(tremble), int(bootstrap), int(seed),
                             ambiguous, int(threads))
    if result.interrupted:
        raise KeyboardInterrupt("gdch.estimate interrupted; %d games finished" % len(result))
    return result


def render(scenario_or_tree, format="png", width=1200, height=900, level=0, node=0, model="",
           types=None, fit="vehicles", publication=False, width_cm=8.5, palette=None):
    """A node's scene as the bytes of a PNG (off-screen OpenGL through EGL) or SVG file.

    The same bytes gdch render --view scene writes for the same arguments. model: "" each
    vehicle's own. fit: vehicles or road. publication: white, width_cm wide at 300 dpi.
    palette: a palette file (default: the assets' palette.txt).
    """
    t = scenario_or_tree if isinstance(scenario_or_tree, Tree) else tree(load(scenario_or_tree))
    return _gdch._render(t, format, int(width), int(height), int(level), int(node), model or "",
                         list(types or []), fit, bool(publication), float(width_cm),
                         _os.fspath(palette) if palette is not None else "")


def read_table(csv_text):
    """A CSV table gdch writes, as a pandas DataFrame (or, without pandas, a dict of columns)."""
    try:
        import pandas
    except ImportError:
        rows = list(_csv.reader(_io.StringIO(csv_text)))
        return {name: [r[k] for r in rows[1:]] for k, name in enumerate(rows[0])} if rows else {}
    return pandas.read_csv(_io.StringIO(csv_text))


# the tables as DataFrames, beside their CSV text (read_table: a dict of columns without pandas)
SweepResult.runs = property(lambda self: read_table(self.runs_csv()), doc="runs.csv as a table")
SweepResult.vehicles = property(lambda self: read_table(self.vehicles_csv()), doc="runs_vehicles.csv as a table")
SweepResult.state_values = property(lambda self: read_table(self.state_values_csv()), doc="state_values.csv as a table")
SweepResult.summary = property(lambda self: read_table(self.summary_csv()), doc="summary.csv as a table")
SweepResult.states = property(lambda self: read_table(self.states_csv()), doc="states.csv as a table")
SweepResult.trajectories = property(lambda self: read_table(self.trajectories_csv()), doc="trajectories.csv as a table")
MatchResult.table = property(lambda self: read_table(self.table_csv()), doc="match.csv as a table")
MatchResult.games = property(lambda self: read_table(self.games_csv()), doc="games.csv as a table")
EstimateResult.weights = property(lambda self: read_table(self.weights_csv()), doc="weights.csv as a table")
EstimateResult.model_weights = property(lambda self: read_table(self.model_weights_csv()),
                                        doc="model_weights.csv as a table")
EstimateResult.posterior = property(lambda self: read_table(self.posterior_csv()), doc="posterior.csv as a table")
EstimateResult.fits = property(lambda self: read_table(self.fits_csv()), doc="fits.csv as a table")
